// Shaker::advance_exact_at (the Shaker FMU's co-simulation step) against an independent
// integration of its own equations: classical RK4 at 1 us on derivatives(), the port force
// ramping, in the middle of a sweep, over several steps.
#include <gtest/gtest.h>

#include <cmath>

#include "components/core/variables.hpp"
#include "components/shaker/shaker.hpp"

namespace mowersim::shaker {
namespace {

void set(core::VariableTable& t, const std::string& name, double value) { *t.find(name).real = value; }

TEST(ShakerStep, ExactStepFollowsTheArmatureEquationThroughASweep) {
  Shaker shaker;
  core::VariableTable table;
  shaker.declare(table);
  set(table, "armature_mass", 0.2);
  set(table, "suspension_stiffness", 1000.0);
  set(table, "suspension_damping", 2.0);
  set(table, "start_frequency", 1.0);
  set(table, "stop_frequency", 50.0);
  set(table, "duration", 20.0);
  set(table, "amplitude", 10.0);
  shaker.setup(core::ModelContext{});
  const int nu = 6;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nu), du = Eigen::VectorXd::Zero(nu);
  u[2] = 3.0;     // the structure pulls the armature along z (the direction) with 3 N ...
  du[2] = -400.0;  // ... falling at 400 N/s
  const double t0 = 19.0, h = 5e-4;  // near 47.5 Hz, the sweep's fastest part
  Eigen::VectorXd x(2);
  x << 1e-4, -2e-3;
  Eigen::VectorXd ref = x;
  double scale = 0.0, worst = 0.0;
  for (int step = 0; step < 20; ++step) {
    const double t = t0 + step * h;
    const Eigen::VectorXd u_step = u + du * (step * h);
    ASSERT_TRUE(shaker.advance_exact_at(t, h, u_step, du, x));
    const int n = 500;  // RK4 at 1 us
    const double dt = h / n;
    Eigen::VectorXd k1(2), k2(2), k3(2), k4(2);
    for (int i = 0; i < n; ++i) {
      const double s = i * dt;
      const auto f = [&](double si, const Eigen::VectorXd& xi, Eigen::VectorXd& k) {
        shaker.derivatives(t + si, xi, u_step + du * si, k);
      };
      f(s, ref, k1);
      f(s + dt / 2, ref + dt / 2 * k1, k2);
      f(s + dt / 2, ref + dt / 2 * k2, k3);
      f(s + dt, ref + dt * k3, k4);
      ref += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    scale = std::max(scale, ref.cwiseAbs().maxCoeff());
    worst = std::max(worst, (x - ref).cwiseAbs().maxCoeff());
  }
  // The coil force is linear between 33 points per step: (w h / 32)^2 / 8 = 2.8e-6 of it at
  // 47.5 Hz; RK4's own error at 1 us is far below.
  EXPECT_LE(worst, 1e-5 * scale);
  // With one linear piece per step instead the same run is 1.5e-3 off (measured; (w h)^2 / 8 =
  // 2.8e-3 of the force): the bound tells the two apart.
}

}  // namespace
}  // namespace mowersim::shaker
