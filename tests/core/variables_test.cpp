// The variable table: port convention and refusal of duplicate names.
#include <gtest/gtest.h>

#include "components/rigid_body/rigid_body.hpp"

namespace mowersim::core {
namespace {

TEST(VariableTable, PortDeclaresTheConventionWithUnits) {
  VariableTable t;
  Port p;
  p.name = "hub";
  t.port(p, "the hub");
  EXPECT_EQ(t.num_inputs(), kPortInputs);
  EXPECT_EQ(t.num_outputs(), kPortOutputs);
  EXPECT_EQ(t.find("hub.mz").unit, "N.m");
  EXPECT_EQ(t.find("hub.wy").unit, "rad/s");
  EXPECT_EQ(t.find("hub.x0").causality, Causality::calculated_parameter);
  EXPECT_EQ(p.input_offset, 0);
  EXPECT_THROW(t.find("hub.q"), std::out_of_range);
}

TEST(VariableTable, RefusesADuplicateName) {
  VariableTable t;
  double a = 0, b = 0;
  t.parameter("k", a, "N/m", "stiffness");
  EXPECT_THROW(t.parameter("k", b, "N/m", "again"), std::logic_error);
}

TEST(RigidBodyComponent, PointMapMovesAPointWithTheBody) {
  // u_p = u + theta x r for a small rotation: check against the cross product directly.
  const Eigen::Vector3d cog(0.1, 0.2, 0.3), p(1.0, -0.5, 0.7);
  const Eigen::Matrix<double, 6, 6> t = rigid_body::point_map(cog, p);
  Eigen::Matrix<double, 6, 1> q;
  q << 1e-3, 2e-3, -1e-3, 0.01, -0.02, 0.03;
  const Eigen::Matrix<double, 6, 1> up = t * q;
  const Eigen::Vector3d expected = q.head<3>() + q.tail<3>().cross(p - cog);
  EXPECT_NEAR((up.head<3>() - expected).norm(), 0.0, 1e-15);
  EXPECT_EQ(up.tail<3>(), q.tail<3>());
}

}  // namespace
}  // namespace mowersim::core
