// FMU state: get/set and serialize/deserialize restore the run exactly; instances are
// independent; fmi2Reset returns to the start values.
#include <gtest/gtest.h>

#include "tests/fmus/fmu_test_support.hpp"

namespace mowersim::testing {
namespace {

using import::Fmu;
using import::FmuInstance;

class FmuState : public ::testing::TestWithParam<std::string> {};

std::vector<double> run(FmuInstance& cs, double t0, int steps, double h) {
  for (int i = 0; i < steps; ++i) cs.do_step(t0 + i * h, h);
  return cs.get_reals(roles_of(cs.fmu().description()).outputs);
}

TEST_P(FmuState, RestoredAndDeserializedStatesRepeatTheRunExactly) {
  const Fmu fmu(fmu_path(GetParam()));
  FmuInstance cs(fmu, "state", fmi2CoSimulation);
  cs.setup_experiment();
  cs.enter_initialization_mode();
  set_operating_point(cs, 5);
  cs.exit_initialization_mode();
  const double h = 1e-3;
  run(cs, 0.0, 20, h);
  fmi2FMUstate saved = cs.get_state();
  const std::vector<char> bytes = cs.serialize(saved);
  const std::vector<double> first = run(cs, 0.02, 20, h);
  cs.set_state(saved);
  EXPECT_EQ(run(cs, 0.02, 20, h), first);
  fmi2FMUstate copy = cs.deserialize(bytes);
  cs.set_state(copy);
  EXPECT_EQ(run(cs, 0.02, 20, h), first);
  // A second instance restored from the bytes continues identically too.
  FmuInstance other(fmu, "other", fmi2CoSimulation);
  other.initialize();
  fmi2FMUstate in_other = other.deserialize(bytes);
  other.set_state(in_other);
  EXPECT_EQ(run(other, 0.02, 20, h), first);
  cs.free_state(saved);
  cs.free_state(copy);
  other.free_state(in_other);
}

TEST_P(FmuState, InstancesAreIndependent) {
  const Fmu fmu(fmu_path(GetParam()));
  FmuInstance a(fmu, "a", fmi2CoSimulation), b(fmu, "b", fmi2CoSimulation);
  FmuInstance alone(fmu, "alone", fmi2CoSimulation);
  for (FmuInstance* f : {&a, &b, &alone}) {
    f->setup_experiment();
    f->enter_initialization_mode();
    set_operating_point(*f, 9);
    f->exit_initialization_mode();
  }
  const Roles r = roles_of(fmu.description());
  b.set_reals(r.inputs, std::vector<double>(r.inputs.size(), 0.0));
  const std::vector<double> ya = [&] {
    // Interleave a and b steps: a must not see b.
    for (int i = 0; i < 10; ++i) {
      a.do_step(i * 1e-3, 1e-3);
      b.do_step(i * 1e-3, 2e-3 / 2);
    }
    return a.get_reals(r.outputs);
  }();
  EXPECT_EQ(ya, run(alone, 0.0, 10, 1e-3));
}

TEST_P(FmuState, ResetReturnsToStartValues) {
  const Fmu fmu(fmu_path(GetParam()));
  FmuInstance cs(fmu, "reset", fmi2CoSimulation);
  FmuInstance fresh(fmu, "fresh", fmi2CoSimulation);
  cs.setup_experiment();
  cs.enter_initialization_mode();
  set_operating_point(cs, 1);
  cs.exit_initialization_mode();
  run(cs, 0.0, 5, 1e-3);
  cs.reset();
  cs.initialize();
  fresh.initialize();
  EXPECT_EQ(run(cs, 0.0, 5, 1e-3), run(fresh, 0.0, 5, 1e-3));
}

INSTANTIATE_TEST_SUITE_P(BuiltFmus, FmuState, ::testing::ValuesIn(all_fmus()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace mowersim::testing
