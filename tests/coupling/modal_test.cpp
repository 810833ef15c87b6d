// Sparse modes (shift-invert Arnoldi on the pencil) against the dense reference solver on the
// flexible example, MAC against its closed-form properties, and mode names on the rigid body on
// tires, whose heave and pitch frequencies have a closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

#include "master/coupling/assembly.hpp"
#include "master/coupling/fmu_subsystem.hpp"
#include "master/coupling/modal.hpp"
#include "master/coupling/statics.hpp"
#include "master/system/ssd_reader.hpp"

namespace mowersim::coupling::testing {
namespace {

Descriptor linearized(const std::string& ssd) {
  const auto spec = system::read_ssd(std::filesystem::path(MOWERSIM_SOURCE_DIR) / ssd);
  std::vector<std::unique_ptr<Subsystem>> subsystems;
  for (const auto& c : spec.components) subsystems.push_back(std::make_unique<FmuSubsystem>(c, spec.gravity));
  Assembly a(std::move(subsystems), spec.joints, spec.probes);
  const auto eq = solve_static_equilibrium(a, a.start_states());
  return linearize(a, 0.0, eq.x, eq.lambda);
}

// Both solvers work on the same matrices; the dense one on the constrained ODE (null space of
// the constraints), the sparse one on the pencil. They may differ by the accuracy of the dense
// EigenSolver on ~600 states (1e-10 relative measured) and Arnoldi's Ritz tolerance (1e-12).
constexpr double kFrequencyTolerance = 1e-6;  // relative, the acceptance
constexpr double kResidualTolerance = 1e-8;   // scaled residual of every returned pair

TEST(SparseModes, EqualTheDenseSolverOnTheFlexibleExample) {
  const Descriptor d = linearized("vehicles/example/beam_on_tires.ssd");
  SparseModalOptions o;
  o.fmax_hz = 200.0;
  const auto sparse = sparse_modes(d, o);
  const auto dense = compute_modes(d);
  std::vector<double> ds, ss;
  for (const auto& m : dense) if (!m.rigid && m.natural_frequency_hz <= o.fmax_hz) ds.push_back(m.natural_frequency_hz);
  for (const auto& m : sparse) {
    EXPECT_LT(m.residual, kResidualTolerance) << m.natural_frequency_hz << " Hz";
    if (!m.rigid) ss.push_back(m.natural_frequency_hz);
  }
  ASSERT_GE(ds.size(), 4u);
  ASSERT_EQ(ss.size(), ds.size());
  for (std::size_t i = 0; i < ds.size(); ++i) {
    EXPECT_NEAR(ss[i], ds[i], kFrequencyTolerance * ds[i]) << "mode " << i;
  }
}

TEST(Mac, IsOneForTheSameShapeScaledAndZeroForOrthogonalShapes) {
  Eigen::MatrixXcd a(4, 2), b(4, 3);
  a.col(0) << 1.0, 2.0, -1.0, 0.5;
  a.col(1) << 2.0, -1.0, 0.0, 0.0;  // orthogonal to a.col(0)
  b.col(0) = a.col(0) * std::complex<double>(-0.3, 2.0);  // the same shape, complex scale
  b.col(1) = a.col(1);
  b.col(2) << 1.0, 0.0, 0.0, 0.0;
  const Eigen::MatrixXd m = mac(a, b);
  EXPECT_NEAR(m(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(m(1, 1), 1.0, 1e-15);
  EXPECT_NEAR(m(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(m(1, 0), 0.0, 1e-15);
  // |a0 . e1|^2 / (|a0|^2 |e1|^2) = 1 / 6.25
  EXPECT_NEAR(m(0, 2), 1.0 / 6.25, 1e-15);
  EXPECT_THROW(mac(a, Eigen::MatrixXcd(3, 1)), std::invalid_argument);
}

// rigid_body_on_tires: 200 kg on four tires fixed to it (docs/cli.md: heave 7.96 Hz and pitch
// 9.39 Hz; the example's closed-form check is in rigid_body_on_tires_test.cpp). The names must
// come out as heave and pitch, clearly.
TEST(ModeNames, HeaveAndPitchOfTheRigidBodyOnTires) {
  const Descriptor d = linearized("vehicles/example/rigid_body_on_tires.ssd");
  SparseModalOptions o;
  o.fmax_hz = 20.0;
  const auto modes = sparse_modes(d, o);
  std::vector<std::pair<std::string, double>> named;
  for (const auto& m : modes) {
    if (m.rigid) continue;
    const ModeName n = name_mode(d, m, {"body"});
    named.emplace_back(n.name, m.natural_frequency_hz);
    EXPECT_GT(n.clarity, 0.9) << n.name << ": " << n.evidence;
  }
  ASSERT_EQ(named.size(), 2u);
  EXPECT_EQ(named[0].first, "heave");
  EXPECT_NEAR(named[0].second, 7.96, 0.01);
  EXPECT_EQ(named[1].first, "pitch");
  EXPECT_NEAR(named[1].second, 9.39, 0.01);
}

}  // namespace
}  // namespace mowersim::coupling::testing
