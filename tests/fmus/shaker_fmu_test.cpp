// Shaker FMU as a black box: the armature on its suspension against the closed-form steady
// state, the force cell, the massless force source, CS and ME agreement, bad parameters.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "tests/fmus/fmu_test_support.hpp"

namespace mowersim::testing {
namespace {

using import::Fmu;
using import::FmuInstance;
using ::testing::HasSubstr;

// A lab shaker: 0.5 kg armature, suspension at 12 Hz with 4 % damping.
struct Armature {
  double m = 0.5, fn = 12.0, zeta = 0.04;
  double k() const { return m * std::pow(2 * M_PI * fn, 2); }
  double c() const { return 2 * zeta * std::sqrt(k() * m); }
};

void set_armature(FmuInstance& f, const Armature& a) {
  f.set_real("armature_mass", a.m);
  f.set_real("suspension_stiffness", a.k());
  f.set_real("suspension_damping", a.c());
}

// Amplitude of the component at frequency f of samples x_i = x(i h), i = i0 .. i0 + n - 1,
// spanning an integer number of periods (n h f integer): the discrete sine and cosine are then
// exactly orthogonal, so a pure sinusoid's amplitude is recovered to rounding.
double amplitude_at(const std::vector<double>& x, int i0, int n, double h, double f) {
  double a = 0.0, b = 0.0;
  for (int i = i0; i < i0 + n; ++i) {
    a += x[i] * std::sin(2 * M_PI * f * i * h);
    b += x[i] * std::cos(2 * M_PI * f * i * h);
  }
  return 2.0 / n * std::hypot(a, b);
}

TEST(ShakerFmu, SteppedSineSteadyStateAmplitudeMatchesTheArmatureOnItsSuspension) {
  const Fmu fmu(fmu_path("Shaker"));
  FmuInstance cs(fmu, "stepped", fmi2CoSimulation);
  const Armature a;
  cs.setup_experiment(0.0, 1e-10);
  cs.enter_initialization_mode();
  set_armature(cs, a);
  cs.set_string("signal", "stepped_sine");
  cs.set_real("start_frequency", 8.0);
  cs.set_real("stop_frequency", 16.0);
  cs.set_real("frequency_step", 4.0);  // lines 8, 12 (resonance), 16 Hz
  cs.set_real("dwell", 4.0);
  cs.set_real("fade_in", 0.0);
  cs.set_real("fade_out", 0.0);
  cs.set_real("amplitude", 2.0);
  cs.exit_initialization_mode();
  EXPECT_DOUBLE_EQ(cs.get_real("signal_length"), 12.0);
  const double h = 1e-3;
  std::vector<double> s, force;
  for (int i = 0; i < 12000; ++i) {
    s.push_back(cs.get_real("armature.z"));
    force.push_back(cs.get_real("drive_force"));
    cs.do_step(i * h, h);
  }
  for (int line = 0; line < 3; ++line) {
    const double f = 8.0 + 4.0 * line, w = 2 * M_PI * f;
    // The last second of each 4 s line: the start transient has decayed by
    // exp(-zeta wn 3 s) = exp(-9) ~ 1e-4 of the steady amplitude.
    const int i0 = 4000 * line + 3000, n = 1000;
    const double expected = 2.0 / std::hypot(a.k() - a.m * w * w, a.c() * w);
    EXPECT_NEAR(amplitude_at(s, i0, n, h, f), expected, 3e-4 * expected) << f << " Hz";
    EXPECT_NEAR(amplitude_at(force, i0, n, h, f), 2.0, 1e-9) << f << " Hz";
  }
}

TEST(ShakerFmu, EquationsAndForceCellFollowNewtonWithTheJointReaction) {
  const Fmu fmu(fmu_path("Shaker"));
  FmuInstance me(fmu, "me", fmi2ModelExchange);
  const Armature a;
  const Eigen::Vector3d e = Eigen::Vector3d(1.0, -2.0, 2.0) / 3.0;
  me.setup_experiment();
  me.enter_initialization_mode();
  set_armature(me, a);
  me.set_real("direction_x", 1.0);
  me.set_real("direction_y", -2.0);
  me.set_real("direction_z", 2.0);
  me.set_real("armature_z", -0.1);
  me.exit_initialization_mode();
  me.enter_continuous_time_mode();
  const double t = 7.3, s = 1.5e-3, v = -0.02;
  const Eigen::Vector3d f(3.0, 4.0, -5.0);
  me.set_time(t);
  me.set_states({s, v});
  me.set_real("armature.fx", f.x());
  me.set_real("armature.fy", f.y());
  me.set_real("armature.fz", f.z());
  // Default signal: linear sweep 1 -> 50 Hz over 20 s, 10 N, 0.5 s fades; t is on the plateau.
  const double drive = 10.0 * std::sin(2 * M_PI * (1.0 * t + 49.0 * t * t / 40.0));
  EXPECT_NEAR(me.get_real("drive_force"), drive, 1e-9);
  EXPECT_NEAR(me.get_real("frequency"), 1.0 + 49.0 * t / 20.0, 1e-12);
  const std::vector<double> dx = me.derivatives();
  EXPECT_DOUBLE_EQ(dx[0], v);
  EXPECT_NEAR(dx[1], (drive - a.k() * s - a.c() * v + e.dot(f)) / a.m, 1e-9);
  EXPECT_NEAR(me.get_real("force"), -e.dot(f), 1e-12);
  EXPECT_NEAR(me.get_real("force_y"), -e.dot(f) * e.y(), 1e-12);
  EXPECT_NEAR(me.get_real("armature.x"), s * e.x(), 1e-15);
  EXPECT_NEAR(me.get_real("armature.vz"), v * e.z(), 1e-15);
  EXPECT_EQ(me.get_real("armature.rx"), 0.0);
  EXPECT_DOUBLE_EQ(me.get_real("armature.z0"), -0.1);
}

TEST(ShakerFmu, MasslessShakerIsAPureForceSourceThatDoesNotMove) {
  const Fmu fmu(fmu_path("Shaker"));
  FmuInstance cs(fmu, "source", fmi2CoSimulation);
  cs.setup_experiment();
  cs.enter_initialization_mode();
  cs.set_string("signal", "log_sweep");
  cs.set_real("start_frequency", 2.0);
  cs.set_real("stop_frequency", 32.0);
  cs.set_real("duration", 4.0);
  cs.set_real("fade_in", 0.1);
  cs.set_real("fade_out", 0.1);
  cs.exit_initialization_mode();
  cs.set_real("armature.fz", 100.0);  // ignored: nothing moves
  const double h = 1e-3;
  for (int i = 0; i < 2000; ++i) {
    cs.do_step(i * h, h);
    const double t = (i + 1) * h;
    if (t < 0.1 || t > 3.9) continue;
    // log sweep phase 2 pi f0 T (r^(t/T) - 1) / ln r, r = 16.
    const double phase = 2 * M_PI * 2.0 * 4.0 * (std::pow(16.0, t / 4.0) - 1.0) / std::log(16.0);
    ASSERT_NEAR(cs.get_real("force"), 10.0 * std::sin(phase), 1e-9) << t;
    ASSERT_NEAR(cs.get_real("force_z"), 10.0 * std::sin(phase), 1e-9) << t;
  }
  EXPECT_EQ(cs.get_real("armature.z"), 0.0);
  EXPECT_EQ(cs.get_real("armature.vz"), 0.0);
}

TEST(ShakerFmu, CoSimulationAndModelExchangeAgreeDuringASweepWithAPortForce) {
  const Fmu fmu(fmu_path("Shaker"));
  const Roles r = roles_of(fmu.description());
  FmuInstance cs(fmu, "cs", fmi2CoSimulation);
  FmuInstance me(fmu, "me", fmi2ModelExchange);
  const Armature a;
  for (FmuInstance* f : {&cs, &me}) {
    f->setup_experiment(0.0, 1e-10);
    f->enter_initialization_mode();
    set_armature(*f, a);
    f->set_real("duration", 2.0);
    f->set_real("fade_in", 0.2);
    f->set_real("fade_out", 0.2);
    f->exit_initialization_mode();
    f->set_real("armature.fz", -1.5);
  }
  me.enter_continuous_time_mode();
  const double h = 1e-3;
  for (int i = 0; i < 1000; ++i) cs.do_step(i * h, h);
  const std::vector<double> x_me = integrate_me(me, 0.0, 1.0, 1e-10);
  const std::vector<double> x_cs = cs.get_reals(r.states);
  // Both integrate to ~1e-10 relative; 1e-6 of the state leaves room for either.
  EXPECT_NEAR(x_cs[0], x_me[0], 1e-6 * std::abs(x_me[0]));
  EXPECT_NEAR(x_cs[1], x_me[1], 1e-6 * std::abs(x_me[1]));
  EXPECT_GT(std::abs(x_me[0]), 1e-4);  // the armature did move (force / k ~ mm)
}

struct BadShaker {
  std::string name, text;  // text: a String parameter value when name is "signal"
  double value;
  std::string expected;
};

class BadShakerParameters : public ::testing::TestWithParam<BadShaker> {};

TEST_P(BadShakerParameters, ExitInitializationModeFailsNamingTheParameter) {
  const BadShaker& p = GetParam();
  const Fmu fmu(fmu_path("Shaker"));
  FmuInstance cs(fmu, "bad", fmi2CoSimulation);
  cs.setup_experiment();
  cs.enter_initialization_mode();
  if (p.name == "signal") {
    cs.set_string("signal", p.text);
  } else {
    cs.set_real(p.name, p.value);
  }
  EXPECT_EQ(fmu.functions().ExitInitializationMode(cs.component()), fmi2Error);
  EXPECT_THAT(cs.last_message(), HasSubstr(p.expected));
  EXPECT_THAT(cs.last_message(), HasSubstr("fmi2ExitInitializationMode: invalid parameter"));
}

INSTANTIATE_TEST_SUITE_P(
    Shaker, BadShakerParameters,
    ::testing::Values(
        BadShaker{"signal", "white_noise", 0.0,
                  "signal must be one of linear_sweep, log_sweep, "
                  "stepped_sine, got 'white_noise'"},
        BadShaker{"suspension_stiffness", "", 1e4,
                  "armature_mass = 0 (a pure force source) needs "
                  "suspension_stiffness = 0"},
        BadShaker{"armature_mass", "", -0.25,
                  "armature_mass must be non-negative and finite, got "
                  "-0.25 kg"},
        BadShaker{"direction_z", "", 0.0, "direction_x/direction_y/direction_z is the zero vector"},
        BadShaker{"stop_frequency", "", 0.5, "stop_frequency must not be below start_frequency"},
        BadShaker{"fade_out", "", 19.75, "fade_in + fade_out (0.5 + 19.75 s) must not exceed"}),
    [](const auto& info) { return info.param.name + "_" + std::to_string(info.index); });

}  // namespace
}  // namespace mowersim::testing
