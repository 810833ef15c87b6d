// StrongCoupling with the Newton matrix's blocks kept while IDA's point stays within its error
// weights (reuse_jacobian, the default) against the same run evaluating the subsystems' Jacobians
// at every request, on the bundled examples built from their FMUs.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "master/coupling/assembly.hpp"
#include "master/coupling/statics.hpp"
#include "master/coupling/strong_coupling.hpp"
#include "tests/coupling/bundled_system.hpp"

namespace mowersim::coupling::testing {
namespace {

struct StrongRun {
  Eigen::MatrixXd states;  // one row per output time
  long jacobians = 0, reuses = 0;
};

// IDA's own rule for new Newton matrices (cj moved by 25 %): on a system at rest, nearly every
// step, which is what these tests need to see the reuse (the coupling's default asks for fewer).
constexpr double kIdaCjChange = 0.25;

StrongRun run_strong(Assembly& a, const Eigen::VectorXd& x0, bool reuse, double t_end,
                     int outputs, double horizon = 0.0, double cj_change = kIdaCjChange) {
  StrongCouplingOptions o;
  o.reuse_jacobian = reuse;
  o.horizon = horizon;
  o.newton_matrix_cj_change = cj_change;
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
  auto a = load_bundled("example/rigid_body_on_tires.ssd");
  const Eigen::VectorXd x0 = a->start_states();
  const StrongRun kept = run_strong(*a, x0, true, 0.5, 50),
                  fresh = run_strong(*a, x0, false, 0.5, 50);
  EXPECT_EQ(fresh.reuses, 0);
  expect_same_solution(kept, fresh, x0);
}

// At rest from the static equilibrium nothing moves: the steps double and IDA asks for a Newton
// matrix at nearly every step, all at the same point. One evaluation serves them all.
TEST(JacobianReuse, BeamOnTiresAtRestEvaluatesTheJacobiansOnce) {
  auto a = load_bundled("example/beam_on_tires.ssd");
  const StaticEquilibrium eq = solve_static_equilibrium(*a, a->start_states());
  const StrongRun kept = run_strong(*a, eq.x, true, 0.2, 4),
                  fresh = run_strong(*a, eq.x, false, 0.2, 4);
  expect_same_solution(kept, fresh, eq.x);
  EXPECT_GT(fresh.jacobians, 5);
  // Once: the blocks evaluated at the start point (initialize) serve every Newton matrix.
  EXPECT_EQ(kept.jacobians - kept.reuses, 0)
      << kept.jacobians << " Newton matrices, " << kept.reuses << " from kept blocks";
}

// The first step over the run's horizon: at rest with outputs every 1 ms IDA's own rule starts
// at 1e-6 s and doubles its step ~20 times, a Newton matrix each; over the horizon (1 s) it
// starts at 1 ms. Released, the step is bounded by h ||x'|| <= 1/2 either way: the same
// solution to the tolerance.
TEST(FirstStep, OverTheHorizonSavesTheRampFromRestAndKeepsTheSolution) {
  auto a = load_bundled("example/beam_on_tires.ssd");
  const StaticEquilibrium eq = solve_static_equilibrium(*a, a->start_states());
  const StrongRun own = run_strong(*a, eq.x, true, 1.0, 1000),
                  horizon = run_strong(*a, eq.x, true, 1.0, 1000, 1.0);
  expect_same_solution(horizon, own, eq.x);
  EXPECT_GE(own.jacobians, 18);
  EXPECT_LE(horizon.jacobians, 12) << "with IDA's own first step: " << own.jacobians;
  // And with the coupling's default cj change (0.6) a Newton matrix lasts two doublings.
  const StrongRun fewer = run_strong(*a, eq.x, true, 1.0, 1000, 1.0,
                                     StrongCouplingOptions{}.newton_matrix_cj_change);
  expect_same_solution(fewer, own, eq.x);
  EXPECT_LE(fewer.jacobians, 6) << "with cj change 0.25: " << horizon.jacobians;
  const Eigen::VectorXd start = a->start_states();
  const StrongRun released_own = run_strong(*a, start, true, 0.05, 50),
                  released_horizon = run_strong(*a, start, true, 0.05, 50, 0.05);
  expect_same_solution(released_horizon, released_own, start);
}

}  // namespace
}  // namespace mowersim::coupling::testing
