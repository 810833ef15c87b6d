// For every built FMU: fmi2DoStep (the FMU's own exact or CVODE step) and the model-exchange
// equations integrated by an independent integrator in the test agree.
#include <gtest/gtest.h>

#include "tests/fmus/fmu_test_support.hpp"

namespace mowersim::testing {
namespace {

using import::Fmu;
using import::FmuInstance;

class CsMeAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(CsMeAgreement, CoSimulationStepsMatchModelExchangeIntegration) {
  const Fmu fmu(fmu_path(GetParam()));
  const Roles r = roles_of(fmu.description());
  FmuInstance cs(fmu, "cs", fmi2CoSimulation);
  FmuInstance me(fmu, "me", fmi2ModelExchange);
  for (FmuInstance* f : {&cs, &me}) {
    f->setup_experiment(0.0, 1e-10);
    f->enter_initialization_mode();
    // Structures (they have Rayleigh damping) start at rest under step loads, with
    // stiffness-proportional damping that overdamps the element-level modes (near 1e5 rad/s
    // for a 33 mm beam element) and leaves the lowest elastic modes near 3 %: the independent
    // BDF integrator would otherwise have to follow undamped kHz oscillations for the whole
    // run.
    const bool structure = fmu.description().by_name.count("rayleigh_beta") > 0;
    set_operating_point(*f, 3, /*states=*/!structure);
    if (structure) f->set_real("rayleigh_beta", 1e-4);
    f->exit_initialization_mode();
  }
  me.enter_continuous_time_mode();
  const double h = 1e-3, t_end = 0.1;
  const int steps = static_cast<int>(t_end / h + 0.5);
  for (int i = 0; i < steps; ++i) cs.do_step(i * h, h);
  const std::vector<double> x_me = integrate_me(me, 0.0, t_end, 1e-10);
  const std::vector<double> x_cs = cs.get_reals(r.states);
  double scale = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < x_me.size(); ++i) {
    scale = std::max(scale, std::abs(x_me[i]));
    diff = std::max(diff, std::abs(x_me[i] - x_cs[i]));
  }
  // Both integrate to ~1e-10 relative; 1e-6 of the largest state leaves room for the BDF
  // integrator's error on stiff components.
  EXPECT_LE(diff, 1e-6 * scale) << GetParam();
  const std::vector<double> y_cs = cs.get_reals(r.outputs);
  const std::vector<double> y_me = me.get_reals(r.outputs);
  double yscale = 0.0, ydiff = 0.0;
  for (std::size_t i = 0; i < y_me.size(); ++i) {
    yscale = std::max(yscale, std::abs(y_me[i]));
    ydiff = std::max(ydiff, std::abs(y_me[i] - y_cs[i]));
  }
  EXPECT_LE(ydiff, 1e-6 * yscale) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(BuiltFmus, CsMeAgreement, ::testing::ValuesIn(all_fmus()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace mowersim::testing
