// StrongCoupling with the Newton matrix's blocks kept while IDA's point stays within its error
// weights (reuse_jacobian, the default) against the same run evaluating the subsystems' Jacobians
// at every request, on the bundled examples built from their FMUs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

#include "master/coupling/assembly.hpp"
#include "master/coupling/fmu_subsystem.hpp"
#include "master/coupling/statics.hpp"
#include "master/coupling/strong_coupling.hpp"
#include "master/system/ssd_reader.hpp"

namespace mowersim::coupling::testing {
namespace {

std::unique_ptr<Assembly> load(const std::string& ssd) {
  const system::SystemSpec spec =
      system::read_ssd(std::filesystem::path(MOWERSIM_SOURCE_DIR) / "vehicles" / ssd);
  std::vector<std::unique_ptr<Subsystem>> subs;
  for (const auto& c : spec.components)
    subs.push_back(std::make_unique<FmuSubsystem>(c, spec.gravity));
  return std::make_unique<Assembly>(std::move(subs), spec.joints, spec.probes);
}

struct StrongRun {
  Eigen::MatrixXd states;  // one row per output time
  long jacobians = 0, reuses = 0;
};

StrongRun run_strong(Assembly& a, const Eigen::VectorXd& x0, bool reuse, double t_end,
                     int outputs) {
  StrongCouplingOptions o;
  o.reuse_jacobian = reuse;
  StrongCoupling sc(a, o);
  sc.initialize(0.0, x0);
  StrongRun r;
  r.states.resize(outputs, a.num_states());
  for (int k = 0; k < outputs; ++k) {
    sc.advance_to(t_end * (k + 1) / outputs);
    r.states.row(k) = sc.states().transpose();
  }
  r.jacobians = sc.num_jacobian_evaluations();
  r.reuses = sc.num_jacobian_reuses();
  return r;
}

// The kept blocks change only the Newton matrix, not the residual, so both runs solve the same
// equations to IDA's tolerance (rtol 1e-8): 1e-6 of the largest state excursion allows for the
// different step sequences.
constexpr double kAgreement = 1e-6;

void expect_same_solution(const StrongRun& kept, const StrongRun& fresh,
                          const Eigen::VectorXd& x0) {
  const Eigen::MatrixXd excursion = fresh.states.rowwise() - x0.transpose();
  const double scale = std::max(excursion.cwiseAbs().maxCoeff(), x0.cwiseAbs().maxCoeff());
  EXPECT_LE((kept.states - fresh.states).cwiseAbs().maxCoeff(), kAgreement * scale);
}

// Released from the reference pose the rigid body drops onto its tires and rings: the point
// moves, and the kept blocks are used only where it has not.
TEST(JacobianReuse, ReleasedRigidBodyOnTiresFollowsTheSameSolution) {
  auto a = load("example/rigid_body_on_tires.ssd");
  const Eigen::VectorXd x0 = a->start_states();
  const StrongRun kept = run_strong(*a, x0, true, 0.5, 50),
                  fresh = run_strong(*a, x0, false, 0.5, 50);
  EXPECT_EQ(fresh.reuses, 0);
  expect_same_solution(kept, fresh, x0);
}

// At rest from the static equilibrium nothing moves: the steps double and IDA asks for a Newton
// matrix at nearly every step, all at the same point. One evaluation serves them all.
TEST(JacobianReuse, BeamOnTiresAtRestEvaluatesTheJacobiansOnce) {
  auto a = load("example/beam_on_tires.ssd");
  const StaticEquilibrium eq = solve_static_equilibrium(*a, a->start_states());
  const StrongRun kept = run_strong(*a, eq.x, true, 0.2, 4),
                  fresh = run_strong(*a, eq.x, false, 0.2, 4);
  expect_same_solution(kept, fresh, eq.x);
  EXPECT_GT(fresh.jacobians, 5);
  EXPECT_EQ(kept.jacobians - kept.reuses, 1)
      << kept.jacobians << " Newton matrices, " << kept.reuses << " from kept blocks";
}

}  // namespace
}  // namespace mowersim::coupling::testing
