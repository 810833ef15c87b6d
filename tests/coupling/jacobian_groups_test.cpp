// FmuSubsystem::jacobian with column groups (one fmi2GetDirectionalDerivative call per group of
// structurally independent columns) against the reference of one call per column, on every
// component of the bundled systems, at a point away from the start (states and port wrenches
// perturbed, so that the tires' contact and the bodies' rotations enter the Jacobian).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "master/coupling/fmu_subsystem.hpp"
#include "master/system/ssd_reader.hpp"

namespace mowersim::coupling::testing {
namespace {

// Each entry of a grouped column is the FMU's value of that entry plus exact zeros from the other
// columns of the group (they have no non-zero in that row), so the two Jacobians may differ only
// where the FMU's product rounds differently for a seed with several ones: 1e-12 of the block's
// largest entry.
constexpr double kRelativeTolerance = 1e-12;

// Largest |a - b| over the largest |b| (or the absolute difference for an all-zero b).
double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.size() == 0 && b.size() == 0) return 0.0;
  const double scale = b.cwiseAbs().maxCoeff();
  const double diff = (a - b).cwiseAbs().maxCoeff();
  return scale > 0.0 ? diff / scale : diff;
}

// Sets the same point on both: start states + a few per mille, wrenches of tens of N.
void set_point(FmuSubsystem& s) {
  Eigen::VectorXd x = s.start_states();
  for (int i = 0; i < x.size(); ++i) x[i] += 1e-3 * std::sin(1.0 + i);
  s.set_time(0.0);
  s.set_states(x);
  for (int p = 0; p < static_cast<int>(s.ports().size()); ++p) {
    Vector6d w;
    for (int i = 0; i < 6; ++i) w[i] = 20.0 * std::cos(0.5 + p + 0.3 * i);
    s.set_port_wrench(p, w);
  }
}

void expect_grouped_equals_per_column(const std::string& ssd) {
  const system::SystemSpec spec =
      system::read_ssd(std::filesystem::path(MOWERSIM_SOURCE_DIR) / "vehicles" / ssd);
  ASSERT_FALSE(spec.components.empty());
  for (const auto& c : spec.components) {
    SCOPED_TRACE(ssd + ": " + c.name);
    FmuSubsystem grouped(c, spec.gravity);
    FmuSubsystem per_column(c, spec.gravity, FmuSubsystemOptions{.group_columns = false});
    set_point(grouped);
    set_point(per_column);
    const LocalJacobian g = grouped.jacobian(), r = per_column.jacobian();
    EXPECT_LE(relative_difference(Eigen::MatrixXd(g.dfdx), Eigen::MatrixXd(r.dfdx)), kRelativeTolerance);
    EXPECT_LE(relative_difference(Eigen::MatrixXd(g.dfdw), Eigen::MatrixXd(r.dfdw)), kRelativeTolerance);
    EXPECT_LE(relative_difference(Eigen::MatrixXd(g.dydx), Eigen::MatrixXd(r.dydx)), kRelativeTolerance);
    EXPECT_LE(relative_difference(Eigen::MatrixXd(g.dydw), Eigen::MatrixXd(r.dydw)), kRelativeTolerance);
    EXPECT_LE(grouped.num_jacobian_calls(), per_column.num_jacobian_calls());
    std::printf("  %s: %d directional-derivative calls per Jacobian (%d without groups)\n",
                c.name.c_str(), grouped.num_jacobian_calls(), per_column.num_jacobian_calls());
  }
}

TEST(JacobianColumnGroups, GroupedJacobianEqualsPerColumnOnRigidBodyOnTires) {
  expect_grouped_equals_per_column("example/rigid_body_on_tires.ssd");
}

TEST(JacobianColumnGroups, GroupedJacobianEqualsPerColumnOnBeamOnTires) {
  expect_grouped_equals_per_column("example/beam_on_tires.ssd");
}

TEST(JacobianColumnGroups, GroupedJacobianEqualsPerColumnOnMtr122) {
  expect_grouped_equals_per_column("mtr122/mtr122.ssd");
}

// A group holds at most one of the columns a row depends on, so no grouping needs fewer calls
// than the largest number of declared dependencies of one unknown. The greedy grouping reaches
// that bound on every component of the vehicle: 3 for a tire (of 12 columns), the 48 port-wrench
// inputs of a rigid body's acceleration rows (of 60), and every column of the structures, whose
// accelerations depend on all their states and inputs (consistent mass: M^-1 K is dense).
TEST(JacobianColumnGroups, GroupCountMeetsTheRowLowerBoundOnMtr122) {
  const system::SystemSpec spec = system::read_ssd(std::filesystem::path(MOWERSIM_SOURCE_DIR) /
                                                   "vehicles" / "mtr122" / "mtr122.ssd");
  for (const auto& c : spec.components) {
    SCOPED_TRACE(c.name);
    FmuSubsystem s(c, spec.gravity);
    const LocalPattern& p = s.pattern();
    int bound = 0;
    for (int r = 0; r < p.dfdx.rows(); ++r) {
      bound = std::max(bound, static_cast<int>(p.dfdx.row(r).count() + p.dfdw.row(r).count()));
    }
    for (int r = 0; r < p.dydx.rows(); ++r) {
      bound = std::max(bound, static_cast<int>(p.dydx.row(r).count() + p.dydw.row(r).count()));
    }
    EXPECT_EQ(s.num_jacobian_calls(), bound);
  }
}

}  // namespace
}  // namespace mowersim::coupling::testing
