// The co-simulation's macro-step control (CoSimulationOptions::max_step_multiple) against the
// fixed macro step on the bundled examples built from their FMUs: at rest the step grows and
// the probes stay; released, the step stays at its base while the motion rings and
// grows as it settles, and the probes (interpolated between macro steps) follow the fixed-step
// run.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "master/coupling/assembly.hpp"
#include "master/coupling/cosimulation.hpp"
#include "master/coupling/statics.hpp"
#include "tests/coupling/bundled_system.hpp"

namespace mowersim::coupling::testing {
namespace {

struct CoRun {
  Eigen::MatrixXd probes;  // one row per 1 ms output
  long component_steps = 0;
  double last_macro_step = 0.0;
};

CoRun co_run(Assembly& a, const Eigen::VectorXd& x0, int multiple, double t_end) {
  CoSimulationOptions o;
  o.max_step_multiple = multiple;
  CoSimulation cs(a, o);
  cs.initialize(0.0, x0);
  const int n = static_cast<int>(std::lround(t_end / o.step));
  CoRun r;
  r.probes.resize(n, a.num_probes());
  for (int k = 0; k < n; ++k) {
    const double t = (k + 1) * o.step;
    while (cs.time() < t - 1e-9 * o.step) cs.step();
    r.probes.row(k) = cs.probes_at(t).probe_motion.transpose();
  }
  r.component_steps = cs.num_subsystem_steps();
  r.last_macro_step = cs.macro_step();
  return r;
}

TEST(MacroStepControl, AtRestTheStepGrowsAndTheProbesStay) {
  auto a = load_bundled("example/beam_on_tires.ssd");
  const StaticEquilibrium eq = solve_static_equilibrium(*a, a->start_states());
  const CoRun fixed = co_run(*a, eq.x, 1, 1.0), grown = co_run(*a, eq.x, 64, 1.0);
  EXPECT_GE(grown.last_macro_step, 0.016);
  EXPECT_LT(grown.component_steps, fixed.component_steps / 4)
      << grown.component_steps << " against " << fixed.component_steps;
  // At rest the probes stay where the statics put them, to what the longer steps leave: the
  // components' own integrators (CVODE in the Tire and RigidBody FMUs) over 16 .. 64 ms, and
  // reactions within 1e-3 N + 1e-4 of themselves (1e-3 N on a tire of 1.2e5 N/m is 8e-9 m, 1e-4
  // of a wheel load 4e-7 m). Measured 5e-8 m; 1e-7 m is 1e-4 of the probes' static sag.
  EXPECT_LE((grown.probes - fixed.probes).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(MacroStepControl, ReleasedTheStepGrowsOnlyAsTheMotionSettles) {
  auto a = load_bundled("example/rigid_body_on_tires.ssd");
  const Eigen::VectorXd x0 = a->start_states();
  const CoRun fixed = co_run(*a, x0, 1, 4.0), grown = co_run(*a, x0, 64, 4.0);
  // The first 0.2 s ring: there every macro step is the base one, the runs identical.
  EXPECT_EQ((grown.probes.topRows(200) - fixed.probes.topRows(200)).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(grown.last_macro_step, 0.001);
  EXPECT_LT(grown.component_steps, fixed.component_steps);
  // Then the probes, interpolated inside the longer steps, follow the fixed-step run: 1e-5 of
  // the largest excursion (the reactions' tolerance is 1e-4 relative).
  const Eigen::MatrixXd excursion = fixed.probes.rowwise() - fixed.probes.row(0);
  EXPECT_LE((grown.probes - fixed.probes).cwiseAbs().maxCoeff(),
            1e-5 * excursion.cwiseAbs().maxCoeff());
}

TEST(MacroStepControl, ProbesOutsideTheLastMacroStepAreRefused) {
  auto a = load_bundled("example/rigid_body_on_tires.ssd");
  CoSimulation cs(*a, {});
  cs.initialize(0.0, a->start_states());
  cs.step();
  EXPECT_NO_THROW(cs.probes_at(0.0005));
  EXPECT_THROW(cs.probes_at(0.002), std::runtime_error);
  CoSimulationOptions bad;
  bad.max_step_multiple = 3;
  EXPECT_THROW(CoSimulation(*a, bad), std::runtime_error);
}

}  // namespace
}  // namespace mowersim::coupling::testing
