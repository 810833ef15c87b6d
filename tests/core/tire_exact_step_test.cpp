// Tire::advance_exact (the co-simulation step of the Tire FMU) against closed forms: the damped
// radial oscillator and the free longitudinal mass under ramping hub forces; and its refusal of
// a step in which the contact changes.
#include <gtest/gtest.h>

#include <cmath>

#include "components/core/variables.hpp"
#include "components/tire/tire.hpp"

namespace mowersim::tire {
namespace {

constexpr double kG = kStandardGravity;
// Tire defaults (tire.hpp): 6 kg, 1.2e5 N/m, 10 % damping.
constexpr double kM = 6.0, kK = 1.2e5, kZeta = 0.1;

struct DefaultTire {
  Tire tire;
  core::VariableTable table;
  DefaultTire() {
    tire.declare(table);
    tire.setup(core::ModelContext{});
  }
};

// m z'' + c z' + k z = f0 + f1 s - m g from z(0) = z0, z'(0) = v0: the particular solution of a
// ramp load, z_p = (f0 - m g + f1 s) / k - c f1 / k^2, plus the damped homogeneous solution.
double radial_closed_form(double z0, double v0, double f0, double f1, double s) {
  const double c = 2 * kZeta * std::sqrt(kK * kM), w = std::sqrt(kK / kM);
  const double sigma = kZeta * w, wd = w * std::sqrt(1 - kZeta * kZeta);
  const double zp0 = (f0 - kM * kG) / kK - c * f1 / (kK * kK), vp = f1 / kK;
  const double a = z0 - zp0, b = (v0 - vp + sigma * a) / wd;
  return (f0 - kM * kG + f1 * s) / kK - c * f1 / (kK * kK) +
         std::exp(-sigma * s) * (a * std::cos(wd * s) + b * std::sin(wd * s));
}

TEST(TireExactStep, InContactMatchesTheDampedOscillatorUnderARampingLoad) {
  DefaultTire s;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(Tire::kNumStates);
  x[Tire::kZ] = -1.5e-3;  // compressed: in contact
  x[Tire::kVz] = 0.02;    // m/s
  x[Tire::kVx] = 0.3;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6), du = Eigen::VectorXd::Zero(6);
  u[2] = -400.0, du[2] = 2e4;  // hub fz: -400 N ramping at 20 kN/s (the body pushing down)
  u[0] = 12.0, du[0] = -3e3;   // hub fx
  const double h = 1e-3;
  const Eigen::VectorXd x0 = x;
  ASSERT_TRUE(s.tire.advance_exact(h, u, du, x));
  const double z = radial_closed_form(x0[Tire::kZ], x0[Tire::kVz], u[2], du[2], h);
  EXPECT_NEAR(x[Tire::kZ], z, 1e-14);
  // x'' = (fx0 + fx1 s) / m: x = x0 + v0 h + (fx0 h^2 / 2 + fx1 h^3 / 6) / m.
  const double xl =
      x0[Tire::kX] + x0[Tire::kVx] * h + (u[0] * h * h / 2 + du[0] * h * h * h / 6) / kM;
  EXPECT_NEAR(x[Tire::kX], xl, 1e-15);
  EXPECT_NEAR(x[Tire::kVx], x0[Tire::kVx] + (u[0] * h + du[0] * h * h / 2) / kM, 1e-13);
  // A second step continues the ramp from where the first ended, with the propagators the
  // first one kept (advance_exact computes them once per step length and contact mode): the
  // closed form over 2 h.
  const Eigen::VectorXd u1 = u + du * h;
  ASSERT_TRUE(s.tire.advance_exact(h, u1, du, x));
  EXPECT_NEAR(x[Tire::kZ], radial_closed_form(x0[Tire::kZ], x0[Tire::kVz], u[2], du[2], 2 * h), 1e-14);
  const double xl2 = x0[Tire::kX] + x0[Tire::kVx] * 2 * h +
                     (u[0] * 4 * h * h / 2 + du[0] * 8 * h * h * h / 6) / kM;
  EXPECT_NEAR(x[Tire::kX], xl2, 1e-15);
}

TEST(TireExactStep, ClearOfTheGroundFallsFreely) {
  DefaultTire s;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(Tire::kNumStates);
  x[Tire::kZ] = 0.01, x[Tire::kVz] = -0.5;
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(6), du = Eigen::VectorXd::Zero(6);
  const double h = 1e-3;
  ASSERT_TRUE(s.tire.advance_exact(h, u, du, x));
  EXPECT_NEAR(x[Tire::kZ], 0.01 - 0.5 * h - kG * h * h / 2, 1e-15);
  EXPECT_NEAR(x[Tire::kVz], -0.5 - kG * h, 1e-14);
}

TEST(TireExactStep, DeclinesAStepInWhichTheWheelTouchesDownOrStartsOnTheBoundary) {
  DefaultTire s;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(Tire::kNumStates);
  x[Tire::kZ] = 2e-4, x[Tire::kVz] = -0.5;  // reaches the ground after 0.4 ms
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(6), du = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd before = x;
  EXPECT_FALSE(s.tire.advance_exact(1e-3, u, du, x));
  EXPECT_EQ(x, before);  // untouched: the numerical stepper takes this step
  x.setZero();           // resting exactly on the undeformed tire: indicator 0
  EXPECT_FALSE(s.tire.advance_exact(1e-3, u, du, x));
}

}  // namespace
}  // namespace mowersim::tire
