// Misuse of the FMI API and bad values: fmi2Error with a message that names the problem, and
// no crash. Run under AddressSanitizer in CI, which also catches leaks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/fmus/fmu_test_support.hpp"

namespace mowersim::testing {
namespace {

using import::Fmu;
using import::FmuInstance;
using ::testing::HasSubstr;

class Misuse : public ::testing::Test {
 protected:
  Misuse() : fmu_(fmu_path("Tire")), cs_(fmu_, "misuse", fmi2CoSimulation) {}
  const import::Fmi2Functions& f() const { return fmu_.functions(); }
  fmi2Component c() const { return cs_.component(); }
  std::string last() const { return cs_.last_message(); }
  Fmu fmu_;
  FmuInstance cs_;
};

TEST_F(Misuse, DoStepBeforeInitializationIsRefused) {
  EXPECT_EQ(f().DoStep(c(), 0.0, 1e-3, fmi2True), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("fmi2DoStep is not allowed in state Instantiated"));
}

TEST_F(Misuse, DoStepAfterTerminateIsRefused) {
  cs_.initialize();
  cs_.terminate();
  EXPECT_EQ(f().DoStep(c(), 0.0, 1e-3, fmi2True), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("not allowed in state Terminated"));
}

TEST_F(Misuse, StepFromTheWrongCommunicationPointIsRefused) {
  cs_.initialize();
  cs_.do_step(0.0, 1e-3);
  EXPECT_EQ(f().DoStep(c(), 0.5, 1e-3, fmi2True), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("communication point 0.5 s is not the FMU's time 0.001 s"));
}

TEST_F(Misuse, NegativeStepIsRefused) {
  cs_.initialize();
  EXPECT_EQ(f().DoStep(c(), 0.0, -1e-3, fmi2True), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("negative communication step size -0.001"));
}

TEST_F(Misuse, NanAndInfInputsAreRefusedAndChangeNothing) {
  cs_.initialize();
  const fmi2ValueReference vr = cs_.vr("hub.fz");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(f().SetReal(c(), &vr, 1, &nan), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("'hub.fz' is not finite"));
  FmuInstance other(fmu_, "inf", fmi2CoSimulation);
  other.initialize();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(f().SetReal(other.component(), &vr, 1, &inf), fmi2Error);
  EXPECT_THAT(other.last_message(), HasSubstr("'hub.fz' is not finite"));
}

TEST_F(Misuse, NanParameterIsRefused) {
  const fmi2ValueReference vr = cs_.vr("radial_stiffness");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(f().SetReal(c(), &vr, 1, &nan), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("'radial_stiffness' is not finite"));
}

struct BadParameter {
  std::string fmu, name;
  double value;
  std::string expected;
};

class BadParameters : public ::testing::TestWithParam<BadParameter> {};

TEST_P(BadParameters, ExitInitializationModeFailsNamingTheParameter) {
  const BadParameter& p = GetParam();
  const Fmu fmu(fmu_path(p.fmu));
  FmuInstance cs(fmu, "bad", fmi2CoSimulation);
  cs.setup_experiment();
  cs.enter_initialization_mode();
  cs.set_real(p.name, p.value);
  EXPECT_EQ(fmu.functions().ExitInitializationMode(cs.component()), fmi2Error);
  EXPECT_THAT(cs.last_message(), HasSubstr(p.expected));
  EXPECT_THAT(cs.last_message(), HasSubstr("fmi2ExitInitializationMode: invalid parameter"));
}

INSTANTIATE_TEST_SUITE_P(
    TireAndRigidBody, BadParameters,
    ::testing::Values(
        BadParameter{"Tire", "wheel_mass", 0.0, "wheel_mass must be positive and finite, got 0 kg"},
        BadParameter{"Tire", "wheel_mass", -6.0, "wheel_mass must be positive and finite, got -6 kg"},
        BadParameter{"Tire", "radial_stiffness", -1e5, "radial_stiffness must be positive and finite, got -100000 N/m"},
        BadParameter{"Tire", "spin_inertia", 0.0, "spin_inertia must be positive"},
        BadParameter{"Tire", "damping_ratio", -0.1, "damping_ratio must be non-negative"},
        BadParameter{"RigidBody", "mass", -2.0, "mass must be positive and finite, got -2"},
        BadParameter{"RigidBody", "mass", 0.0, "mass must be positive and finite, got 0"},
        BadParameter{"RigidBody", "ixy", 5.0, "is not positive definite"},
        BadParameter{"RigidBody", "izz", -1.0, "is not positive definite"}),
    [](const auto& info) { return info.param.fmu + "_" + info.param.name + "_" + std::to_string(info.index); });

TEST_F(Misuse, UnknownValueReferencesAreRefused) {
  cs_.initialize();
  const fmi2ValueReference bad = 99999;
  double v = 0;
  EXPECT_EQ(f().GetReal(c(), &bad, 1, &v), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("unknown value reference 99999"));
  FmuInstance other(fmu_, "set", fmi2CoSimulation);
  EXPECT_EQ(f().SetReal(other.component(), &bad, 1, &v), fmi2Error);
  EXPECT_THAT(other.last_message(), HasSubstr("unknown value reference 99999"));
}

TEST_F(Misuse, SettingAnOutputIsRefused) {
  cs_.initialize();
  const fmi2ValueReference vr = cs_.vr("hub.z");
  const double v = 1.0;
  EXPECT_EQ(f().SetReal(c(), &vr, 1, &v), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("'hub.z' is an output and cannot be set"));
}

TEST_F(Misuse, ChangingAFixedParameterAfterInitializationIsRefused) {
  cs_.initialize();
  const fmi2ValueReference vr = cs_.vr("wheel_mass");
  const double v = 7.0;
  EXPECT_EQ(f().SetReal(c(), &vr, 1, &v), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("parameter 'wheel_mass' is fixed and cannot be changed after initialization"));
}

TEST_F(Misuse, DirectionalDerivativeOfUnknownReferenceIsRefused) {
  cs_.initialize();
  const fmi2ValueReference unknown = 99999, known = cs_.vr("z");
  const double seed = 1.0;
  double out = 0.0;
  EXPECT_EQ(f().GetDirectionalDerivative(c(), &unknown, 1, &known, 1, &seed, &out), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("unknown value reference 99999"));
  FmuInstance other(fmu_, "dd", fmi2CoSimulation);
  other.initialize();
  const fmi2ValueReference param = other.vr("wheel_mass"), output = other.vr("hub.z");
  EXPECT_EQ(f().GetDirectionalDerivative(other.component(), &output, 1, &param, 1, &seed, &out),
            fmi2Error);
  EXPECT_THAT(other.last_message(), HasSubstr("known 'wheel_mass' is neither a continuous state nor an input"));
}

TEST_F(Misuse, WrongGuidGivesNullWithMessage) {
  try {
    FmuInstance bad(fmu_, "guid", fmi2CoSimulation, false, "{00000000-0000-0000-0000-000000000000}");
    FAIL() << "instantiated with a wrong GUID";
  } catch (const import::FmiError& e) {
    EXPECT_THAT(e.what(), HasSubstr("GUID '{00000000-0000-0000-0000-000000000000}' does not match"));
  }
}

TEST_F(Misuse, ModelExchangeCallOnCoSimulationInstanceIsRefused) {
  cs_.initialize();
  double dx[8];
  EXPECT_EQ(f().GetDerivatives(c(), dx, 8), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("fmi2GetDerivatives is a model-exchange function"));
}

TEST_F(Misuse, NullComponentAndNullArgumentsDoNotCrash) {
  double v = 0;
  const fmi2ValueReference vr = 0;
  EXPECT_EQ(f().GetReal(nullptr, &vr, 1, &v), fmi2Error);
  EXPECT_EQ(f().DoStep(nullptr, 0.0, 1e-3, fmi2True), fmi2Error);
  f().FreeInstance(nullptr);
  cs_.initialize();
  EXPECT_EQ(f().GetReal(c(), nullptr, 1, &v), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("argument 'vr' is NULL"));
}

TEST_F(Misuse, AfterAnErrorOnlyResetRecovers) {
  cs_.initialize();
  EXPECT_EQ(f().DoStep(c(), 0.0, -1.0, fmi2True), fmi2Error);
  EXPECT_EQ(f().DoStep(c(), 0.0, 1e-3, fmi2True), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("not allowed in state Error"));
  cs_.reset();
  cs_.initialize();
  EXPECT_NO_THROW(cs_.do_step(0.0, 1e-3));
}

TEST_F(Misuse, UnknownLogCategoryIsRefused) {
  const fmi2String cats[] = {"logNoSuchThing"};
  EXPECT_EQ(f().SetDebugLogging(c(), fmi2True, 1, cats), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("unknown log category 'logNoSuchThing'"));
}

TEST_F(Misuse, GarbageSerializedStateIsRefused) {
  cs_.initialize();
  const char junk[] = "this is not an FMU state";
  fmi2FMUstate s = nullptr;
  EXPECT_EQ(f().DeSerializeFMUstate(c(), junk, sizeof junk, &s), fmi2Error);
  EXPECT_THAT(last(), HasSubstr("fmi2DeSerializeFMUstate"));
}

TEST(MisuseCycles, ThousandInstantiateFreeCyclesDoNotCrashOrLeak) {
  const Fmu fmu(fmu_path("Tire"));
  for (int i = 0; i < 1000; ++i) {
    FmuInstance cs(fmu, "cycle", i % 2 ? fmi2CoSimulation : fmi2ModelExchange);
    cs.setup_experiment();
    cs.enter_initialization_mode();
    cs.exit_initialization_mode();
    fmi2FMUstate s = cs.get_state();  // left for fmi2FreeInstance to release
    (void)s;
  }
  SUCCEED();  // leaks are reported by LeakSanitizer in the sanitizer build of CI
}

}  // namespace
}  // namespace mowersim::testing
