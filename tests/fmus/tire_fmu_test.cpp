// Tire FMU as a black box: free decay and Jacobian against the closed-form single-DOF
// oscillator, static preload, lift-off.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "master/analysis/free_decay.hpp"
#include "tests/fmus/fmu_test_support.hpp"

namespace mowersim::testing {
namespace {

using import::Fmu;
using import::FmuInstance;

constexpr double kG = 9.80665;  // m/s^2, the FMU's standard gravity
// The acceptance tolerance for frequency and damping: 0.1 %.
constexpr double kModalTolerance = 1e-3;

// A rear tire of the MTR 122: 10.5 kg, 2.5e5 N/m, 10 % damping.
struct RearTire {
  double m = 10.5, k = 2.5e5, zeta = 0.10;
  double fn() const { return std::sqrt(k / m) / (2 * M_PI); }
};

void set_tire(FmuInstance& f, const RearTire& t) {
  f.set_real("wheel_mass", t.m);
  f.set_real("radial_stiffness", t.k);
  f.set_real("damping_ratio", t.zeta);
}

TEST(TireFmu, CoSimulationFreeDecayMatchesClosedForm) {
  const Fmu fmu(fmu_path("Tire"));
  FmuInstance cs(fmu, "decay", fmi2CoSimulation);
  const RearTire t;
  cs.setup_experiment(0.0, 1e-10);
  cs.enter_initialization_mode();
  set_tire(cs, t);
  cs.set_real("z", -t.m * kG / t.k + 3e-4);  // 0.3 mm above the static position: stays in contact
  cs.exit_initialization_mode();
  const double h = 1e-3;
  std::vector<double> z;
  for (int i = 0; i <= 400; ++i) {
    z.push_back(cs.get_real("hub.z"));
    cs.do_step(i * h, h);
  }
  const auto e = analysis::identify_free_decay(z, h);
  EXPECT_NEAR(e.natural_frequency_hz, t.fn(), kModalTolerance * t.fn());
  EXPECT_NEAR(e.damping_ratio, t.zeta, kModalTolerance * t.zeta);
  EXPECT_NEAR(-e.offset, t.m * kG / t.k, 1e-6 * t.m * kG / t.k);
}

TEST(TireFmu, ModelExchangeJacobianEigenvaluesMatchClosedForm) {
  const Fmu fmu(fmu_path("Tire"));
  FmuInstance me(fmu, "jac", fmi2ModelExchange);
  const RearTire t;
  me.setup_experiment();
  me.enter_initialization_mode();
  set_tire(me, t);
  me.set_real("z", -t.m * kG / t.k);
  me.exit_initialization_mode();
  me.enter_continuous_time_mode();
  const Roles r = roles_of(fmu.description());
  const Eigen::MatrixXd j = jacobian_from_fmu(me, r);
  const int n = static_cast<int>(r.states.size());
  const Eigen::VectorXcd ev = j.topLeftCorner(n, n).eigenvalues();
  // Exactly one pair of non-zero eigenvalues (the radial mode); x, tilt and spin are free.
  std::vector<std::complex<double>> nonzero;
  for (const auto& l : ev)
    if (std::abs(l) > 1e-9) nonzero.push_back(l);
  ASSERT_EQ(nonzero.size(), 2u);
  const double wn = std::abs(nonzero[0]);
  EXPECT_NEAR(wn / (2 * M_PI), t.fn(), kModalTolerance * t.fn());
  EXPECT_NEAR(-nonzero[0].real() / wn, t.zeta, kModalTolerance * t.zeta);
  EXPECT_NEAR(me.get_real("damping_constant"), 2 * t.zeta * std::sqrt(t.k * t.m), 1e-9 * t.k);
}

TEST(TireFmu, SettlesToStaticPreloadUnderGravity) {
  const Fmu fmu(fmu_path("Tire"));
  FmuInstance cs(fmu, "preload", fmi2CoSimulation);
  const RearTire t;
  cs.setup_experiment();
  cs.enter_initialization_mode();
  set_tire(cs, t);
  cs.exit_initialization_mode();  // released at rest on the undeformed tire
  EXPECT_NEAR(cs.get_real("static_deflection"), t.m * kG / t.k, 1e-12);
  const double h = 1e-2;
  for (int i = 0; i < 400; ++i) cs.do_step(i * h, h);  // 4 s, about 140 damping time constants
  EXPECT_NEAR(cs.get_real("hub.z"), -t.m * kG / t.k, 1e-9);
  EXPECT_NEAR(cs.get_real("contact_force"), t.m * kG, 1e-6 * t.m * kG);
}

TEST(TireFmu, LiftOffKeepsContactForceCompressiveAndIsLogged) {
  const Fmu fmu(fmu_path("Tire"));
  FmuInstance cs(fmu, "drop", fmi2CoSimulation, /*logging=*/true);
  const double drop = 0.02;  // m above the undeformed tire, default 10 % damping
  cs.setup_experiment(0.0, 1e-10);
  cs.enter_initialization_mode();
  cs.set_real("z", drop);
  cs.exit_initialization_mode();
  const double h = 1e-3;
  double min_force = 0.0, force_in_air = 0.0;
  for (int i = 0; i < 400; ++i) {
    cs.do_step(i * h, h);
    const double f = cs.get_real("contact_force");
    min_force = std::min(min_force, f);
    if (cs.get_real("hub.z") > 0.0) force_in_air = std::max(force_in_air, std::abs(f));
  }
  EXPECT_GE(min_force, 0.0);
  EXPECT_EQ(force_in_air, 0.0);  // no force before the wheel reaches the ground, damper or not
  std::vector<std::string> events;
  for (const auto& m : cs.messages())
    if (m.category == "logEvents") events.push_back(m.text);
  ASSERT_GE(events.size(), 2u);
  EXPECT_THAT(events[0], ::testing::HasSubstr("touchdown (the wheel reaches the ground)"));
  bool lift_off = false;
  for (std::size_t i = 1; i < events.size(); ++i) lift_off |= events[i].find("lift-off") != std::string::npos;
  EXPECT_TRUE(lift_off);
  // First touchdown of a free fall from rest: t = sqrt(2 drop / g).
  const double t_touch = std::stod(events[0].substr(events[0].find("t = ") + 4));
  EXPECT_NEAR(t_touch, std::sqrt(2 * drop / kG), 1e-6);
}

TEST(TireFmu, GroundHoldsLateralAndYawAndSpinIsFree) {
  const Fmu fmu(fmu_path("Tire"));
  FmuInstance cs(fmu, "spin", fmi2CoSimulation);
  cs.setup_experiment();
  cs.enter_initialization_mode();
  cs.set_boolean("gravity", false);
  cs.exit_initialization_mode();
  cs.set_real("hub.fy", 100.0);
  cs.set_real("hub.mz", 10.0);
  cs.set_real("hub.my", 2.0);
  for (int i = 0; i < 100; ++i) cs.do_step(i * 1e-2, 1e-2);
  EXPECT_EQ(cs.get_real("hub.y"), 0.0);
  EXPECT_EQ(cs.get_real("hub.rz"), 0.0);
  // Free spin: w = M t / I_spin with the default spin inertia 0.08 kg m^2.
  EXPECT_NEAR(cs.get_real("hub.wy"), 2.0 * 1.0 / 0.08, 1e-9);
}

}  // namespace
}  // namespace mowersim::testing
