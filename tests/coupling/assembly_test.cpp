// Joint rows and reactions of the assembly on mock components.
#include <gtest/gtest.h>

#include "master/coupling/assembly.hpp"
#include "tests/coupling/mock_models.hpp"

namespace mowersim::coupling::testing {
namespace {

system::JointSpec joint(const std::string& name, system::JointType type, const std::string& a,
                        const std::string& b) {
  system::JointSpec j;
  j.name = name;
  j.type = type;
  j.a = {a, a.empty() ? "" : "p"};
  j.b = {b, b.empty() ? "" : "p"};
  return j;
}

std::vector<std::unique_ptr<Subsystem>> two_masses(const Eigen::Vector3d& pb) {
  std::vector<std::unique_ptr<Subsystem>> s;
  s.push_back(spring_mass("a", 2.0, 0.5, Vector6d::Constant(100.0), Eigen::Vector3d::Zero()));
  s.push_back(spring_mass("b", 3.0, 0.2, Vector6d::Constant(50.0), pb));
  return s;
}

TEST(Assembly, FixedJointWithOffsetGivesEqualAndOppositeForcesAndOffsetMoment) {
  const Eigen::Vector3d r(0.3, -0.2, 0.5);
  Assembly a(two_masses(r), {joint("j", system::JointType::fixed, "a", "b")});
  ASSERT_EQ(a.num_multipliers(), 6);
  Eigen::VectorXd lambda(6);
  lambda << 1.0, 2.0, 3.0, 0.1, 0.2, 0.3;
  const Eigen::VectorXd w = a.g().transpose() * lambda;
  const Eigen::Vector3d f(1.0, 2.0, 3.0), mom(0.1, 0.2, 0.3);
  // b receives (f, m); a receives (-f, -m - r x f): the same wrench moved to a, opposite sign.
  EXPECT_LT((w.segment<3>(6) - f).norm(), 1e-15);
  EXPECT_LT((w.segment<3>(9) - mom).norm(), 1e-15);
  EXPECT_LT((w.segment<3>(0) + f).norm(), 1e-15);
  EXPECT_LT((w.segment<3>(3) + mom + r.cross(f)).norm(), 1e-15);
}

TEST(Assembly, RigidOffsetRowsVanishForARigidMotionOfBothPorts) {
  const Eigen::Vector3d r(0.3, -0.2, 0.5);
  Assembly a(two_masses(r), {joint("j", system::JointType::fixed, "a", "b")});
  // A small rigid motion (u, theta) of the pair: u_b = u + theta x r.
  const Eigen::Vector3d u(1e-3, -2e-3, 5e-4), th(1e-3, 2e-3, -3e-3);
  Eigen::VectorXd y(12);
  y << u, th, u + th.cross(r), th;
  EXPECT_LT((a.g() * y).cwiseAbs().maxCoeff(), 1e-18);
}

TEST(Assembly, RevoluteLeavesRotationAboutItsAxisFree) {
  system::JointSpec j = joint("hinge", system::JointType::revolute, "a", "b");
  j.axis = Eigen::Vector3d(0.0, 1.0, 1.0);
  Assembly a(two_masses(Eigen::Vector3d::Zero()), {j});
  ASSERT_EQ(a.num_multipliers(), 5);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(12);
  y.segment<3>(9) = 1e-3 * j.axis.normalized();  // b turns about the axis
  EXPECT_LT((a.g() * y).cwiseAbs().maxCoeff(), 1e-18);
  y.segment<3>(9) = Eigen::Vector3d(1e-3, 0.0, 0.0);  // about x: held
  EXPECT_GT((a.g() * y).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Assembly, RodHoldsOnlyTheDistance) {
  const Eigen::Vector3d r(0.0, 0.0, 1.0);
  Assembly a(two_masses(r), {joint("rod", system::JointType::rod, "a", "b")});
  ASSERT_EQ(a.num_multipliers(), 1);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(12);
  y[6] = 1e-3;  // b moves sideways
  EXPECT_EQ((a.g() * y).cwiseAbs().maxCoeff(), 0.0);
  y[8] = 1e-3;  // b moves along the rod
  EXPECT_NEAR((a.g() * y)[0], 1e-3, 1e-18);
}

TEST(Assembly, RedundantRowsAreDroppedAndNamed) {
  // The same fixed joint twice, and a joint to the ground on top: only 6 independent rows.
  Assembly a(two_masses(Eigen::Vector3d::Zero()),
             {joint("j1", system::JointType::fixed, "a", "b"),
              joint("j2", system::JointType::fixed, "a", "b")});
  EXPECT_EQ(a.num_multipliers(), 6);
  ASSERT_EQ(a.dropped_rows().size(), 6u);
  EXPECT_EQ(a.dropped_rows()[0], "j2.x");
}

TEST(Assembly, UnknownComponentOrPortIsNamed) {
  try {
    Assembly a(two_masses(Eigen::Vector3d::Zero()), {joint("j", system::JointType::fixed, "a", "c")});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'j': no component 'c'"), std::string::npos);
  }
  system::JointSpec j = joint("k", system::JointType::fixed, "a", "b");
  j.b.port = "q";
  try {
    Assembly a(two_masses(Eigen::Vector3d::Zero()), {j});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has no port 'q'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mowersim::coupling::testing
