#include "components/beam/builder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "components/beam/section.hpp"
#include "tests/beam/modal_support.hpp"

namespace mowersim::beam {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The element stiffness is exact for end loads, so a cantilever under tip loads is reproduced
// up to the rounding of the assembled solve (condition number of K about 1e9 at 48 elements,
// errors observed ~1e-12): 1e-9 relative, as required.
constexpr double kStaticTolerance = 1e-9;

BeamProperties longeron(double length = 1.584) {
  BeamProperties p;
  p.start = {0.0, 0.0, 0.0};
  p.direction = {1.0, 0.0, 0.0};
  p.length = length;
  p.material = {210e9, 0.29, 7850.0};
  p.section = RectangularTube(0.040, 0.060, 0.003).properties(0.29);
  return p;
}

TEST(BuildBeam, NodesAndDofNamesFollowTheAxis) {
  BeamProperties p = longeron(1.5);
  p.start = {0.1, 0.2, 0.3};
  p.direction = {0.0, 2.0, 0.0};  // not unit: normalized by the builder
  p.orientation = {0.0, 0.0, 1.0};
  const core::StructuralModel model = build_beam(p, 3);
  ASSERT_EQ(model.nodes.size(), 4u);
  ASSERT_EQ(model.num_dofs(), 24);
  ASSERT_EQ(model.dof_names.size(), 24u);
  EXPECT_LT((model.nodes[3] - Eigen::Vector3d(0.1, 1.7, 0.3)).norm(), 1e-15);
  EXPECT_LT((model.nodes[1] - Eigen::Vector3d(0.1, 0.7, 0.3)).norm(), 1e-15);
  EXPECT_EQ(model.dof_names[0], "n0.ux");
  EXPECT_EQ(model.dof_names[5], "n0.rz");
  EXPECT_EQ(model.dof_names[6 * 2 + 4], "n2.ry");
  EXPECT_EQ(model.dof_names[23], "n3.rz");
  EXPECT_EQ(model.mass.rows(), 24);
  EXPECT_EQ(model.stiffness.cols(), 24);
}

TEST(BuildBeam, TotalMassIsDensityTimesVolume) {
  const BeamProperties p = longeron();
  const core::StructuralModel model = build_beam(p, 48);
  const double mass = p.material.density * p.section.area * p.length;
  for (int direction = 0; direction < 3; ++direction) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_dofs());
    for (size_t i = 0; i < model.nodes.size(); ++i) q(6 * i + direction) = 1.0;
    EXPECT_NEAR(q.dot(model.mass * q), mass, 1e-12 * mass) << "direction " << direction;
  }
}

TEST(BuildBeam, RayleighDampingCombinesMassAndStiffness) {
  BeamProperties p = longeron();
  p.rayleigh_alpha = 0.8;  // 1/s
  p.rayleigh_beta = 2e-5;  // s
  const core::StructuralModel model = build_beam(p, 12);
  const Eigen::MatrixXd expected =
      0.8 * Eigen::MatrixXd(model.mass) + 2e-5 * Eigen::MatrixXd(model.stiffness);
  const Eigen::MatrixXd damping(model.damping);
  EXPECT_LT((damping - expected).norm(), 1e-14 * expected.norm());
  const core::StructuralModel undamped = build_beam(longeron(), 12);
  EXPECT_EQ(undamped.damping.rows(), undamped.num_dofs());
  EXPECT_EQ(Eigen::MatrixXd(undamped.damping).norm(), 0.0);
}

// Clamps node 0 (all six DOF) and solves K q = f for a load on the tip node's DOF `load_dof`
// (0..5) in local = global axes. Returns the tip displacement (6 values).
Eigen::Matrix<double, 6, 1> cantilever_tip(const BeamProperties& p, int num_elements,
                                           const Eigen::Matrix<double, 6, 1>& tip_load) {
  const core::StructuralModel model = build_beam(p, num_elements);
  const int n = model.num_dofs() - 6;
  const Eigen::SparseMatrix<double> k = model.stiffness.bottomRightCorner(n, n);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  f.tail<6>() = tip_load;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(k);
  EXPECT_EQ(solver.info(), Eigen::Success);
  const Eigen::VectorXd q = solver.solve(f);
  return q.tail<6>();
}

Eigen::Matrix<double, 6, 1> unit_load(int dof, double value) {
  Eigen::Matrix<double, 6, 1> f = Eigen::Matrix<double, 6, 1>::Zero();
  f(dof) = value;
  return f;
}

void expect_relative(double actual, double expected, const char* what) {
  EXPECT_NEAR(actual, expected, kStaticTolerance * std::abs(expected)) << what;
}

class Cantilever : public ::testing::TestWithParam<int> {};

TEST_P(Cantilever, TipForceGivesBendingPlusShearDeflection) {
  const BeamProperties p = longeron();
  const double e = p.material.youngs_modulus, g = p.material.shear_modulus();
  const double l = p.length, a = p.section.area, force = 1000.0;  // N
  // x-z plane (vertical): w = P L^3 / (3 E Iy) + P L / (kappa_z G A); ry = -dw/dx = -P L^2/(2 E Iy)
  const auto tip_z = cantilever_tip(p, GetParam(), unit_load(2, force));
  expect_relative(tip_z(2),
                  force * l * l * l / (3 * e * p.section.iy) +
                      force * l / (p.section.shear_coefficient_z * g * a),
                  "uz under Fz");
  expect_relative(tip_z(4), -force * l * l / (2 * e * p.section.iy), "ry under Fz");
  // x-y plane (lateral): v = P L^3 / (3 E Iz) + P L / (kappa_y G A); rz = +P L^2 / (2 E Iz)
  const auto tip_y = cantilever_tip(p, GetParam(), unit_load(1, force));
  expect_relative(tip_y(1),
                  force * l * l * l / (3 * e * p.section.iz) +
                      force * l / (p.section.shear_coefficient_y * g * a),
                  "uy under Fy");
  expect_relative(tip_y(5), force * l * l / (2 * e * p.section.iz), "rz under Fy");
  // No coupling between planes, axial or torsion.
  EXPECT_LT(std::abs(tip_z(1)) + std::abs(tip_z(0)) + std::abs(tip_z(3)), 1e-12 * tip_z(2));
}

TEST_P(Cantilever, TipMomentGivesPureBending) {
  const BeamProperties p = longeron();
  const double e = p.material.youngs_modulus, l = p.length, moment = 200.0;  // N m
  // My: ry = M L / (E Iy), uz = -M L^2 / (2 E Iy) (positive ry bends the tip downwards).
  const auto tip_y = cantilever_tip(p, GetParam(), unit_load(4, moment));
  expect_relative(tip_y(4), moment * l / (e * p.section.iy), "ry under My");
  expect_relative(tip_y(2), -moment * l * l / (2 * e * p.section.iy), "uz under My");
  // Mz: rz = M L / (E Iz), uy = +M L^2 / (2 E Iz).
  const auto tip_z = cantilever_tip(p, GetParam(), unit_load(5, moment));
  expect_relative(tip_z(5), moment * l / (e * p.section.iz), "rz under Mz");
  expect_relative(tip_z(1), moment * l * l / (2 * e * p.section.iz), "uy under Mz");
}

TEST_P(Cantilever, AxialForceAndTorqueStretchAndTwist) {
  const BeamProperties p = longeron();
  const double l = p.length;
  const auto axial = cantilever_tip(p, GetParam(), unit_load(0, 5e4));  // N
  expect_relative(axial(0), 5e4 * l / (p.material.youngs_modulus * p.section.area), "ux");
  const auto twist = cantilever_tip(p, GetParam(), unit_load(3, 300.0));  // N m
  expect_relative(twist(3), 300.0 * l / (p.material.shear_modulus() * p.section.torsion_constant),
                  "rx");
}

TEST_P(Cantilever, SkewedBeamGivesTheSameLocalResponse) {
  // Same beam along an arbitrary axis: loads given in local axes and rotated to global must
  // produce the rotated local response (checks the transformation and the assembly).
  BeamProperties p = longeron();
  p.direction = Eigen::Vector3d(0.6, -0.3, 0.2);
  p.orientation = Eigen::Vector3d(0.1, 0.2, 1.0);
  const Eigen::Matrix3d r = local_axes(p.direction, p.orientation);
  const BeamProperties aligned = longeron();
  for (int dof = 0; dof < 6; ++dof) {
    const Eigen::Matrix<double, 6, 1> local_load = unit_load(dof, 100.0);
    Eigen::Matrix<double, 6, 1> global_load;
    global_load << r.transpose() * local_load.head<3>(), r.transpose() * local_load.tail<3>();
    const auto global_tip = cantilever_tip(p, GetParam(), global_load);
    Eigen::Matrix<double, 6, 1> local_tip;
    local_tip << r * global_tip.head<3>(), r * global_tip.tail<3>();
    const auto reference = cantilever_tip(aligned, GetParam(), local_load);
    EXPECT_LT((local_tip - reference).norm(), 1e-9 * reference.norm()) << "load dof " << dof;
  }
}

INSTANTIATE_TEST_SUITE_P(ElementCounts, Cantilever, ::testing::Values(1, 48));

void expect_rejected(const BeamProperties& p, int num_elements, const char* fragment) {
  EXPECT_THAT([&] { build_beam(p, num_elements); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(fragment)));
}

TEST(BuildBeam, RejectsInvalidInputsNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BeamProperties p = longeron();
  expect_rejected(p, 0, "num_elements = 0");
  p.length = 0.0;
  expect_rejected(p, 4, "length = 0");
  p = longeron();
  p.length = nan;
  expect_rejected(p, 4, "length = nan");
  p = longeron();
  p.material.youngs_modulus = -2e11;
  expect_rejected(p, 4, "youngs_modulus = -2");
  p = longeron();
  p.material.poisson_ratio = 0.5;
  expect_rejected(p, 4, "poisson_ratio = 0.5");
  p.material.poisson_ratio = -0.1;
  expect_rejected(p, 4, "poisson_ratio = -0.1");
  p = longeron();
  p.material.density = 0.0;
  expect_rejected(p, 4, "density = 0");
  p = longeron();
  p.direction = Eigen::Vector3d::Zero();
  expect_rejected(p, 4, "direction");
  p = longeron();
  p.direction = Eigen::Vector3d::UnitZ();  // parallel to the default orientation
  expect_rejected(p, 4, "orientation");
  p = longeron();
  p.rayleigh_beta = -1e-5;
  expect_rejected(p, 4, "rayleigh_beta = -1");
  p = longeron();
  p.section.area = 0.0;
  expect_rejected(p, 4, "area = 0");
}

}  // namespace
}  // namespace mowersim::beam
