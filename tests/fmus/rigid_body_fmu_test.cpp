// RigidBody FMU as a black box against Newton-Euler closed forms (small motion: the rotation
// is the integral of I^-1 times the moment, the port moves as u + theta x r).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "tests/fmus/fmu_test_support.hpp"

namespace mowersim::testing {
namespace {

using import::Fmu;
using import::FmuInstance;

TEST(RigidBodyFmu, FreeFlightUnderConstantPortWrenchMatchesNewtonEuler) {
  const Fmu fmu(fmu_path("RigidBody"));
  FmuInstance cs(fmu, "body", fmi2CoSimulation);
  const double m = 29.5;
  const Eigen::Vector3d cog(0.1, -0.05, 0.4);
  Eigen::Matrix3d inertia;
  inertia << 0.9, -0.05, 0.02, -0.05, 1.1, 0.03, 0.02, 0.03, 0.7;
  const Eigen::Vector3d port(0.35, 0.2, 0.3);
  const Eigen::Vector3d force(12.0, -7.0, 30.0), moment(1.5, -0.5, 2.0);
  cs.setup_experiment();
  cs.enter_initialization_mode();
  cs.set_boolean("gravity", false);
  cs.set_real("mass", m);
  cs.set_real("cog_x", cog.x());
  cs.set_real("cog_y", cog.y());
  cs.set_real("cog_z", cog.z());
  cs.set_real("ixx", inertia(0, 0));
  cs.set_real("iyy", inertia(1, 1));
  cs.set_real("izz", inertia(2, 2));
  cs.set_real("ixy", inertia(0, 1));
  cs.set_real("ixz", inertia(0, 2));
  cs.set_real("iyz", inertia(1, 2));
  cs.set_real("p3_x", port.x());
  cs.set_real("p3_y", port.y());
  cs.set_real("p3_z", port.z());
  cs.exit_initialization_mode();
  const char* f[] = {"p3.fx", "p3.fy", "p3.fz", "p3.mx", "p3.my", "p3.mz"};
  for (int i = 0; i < 3; ++i) {
    cs.set_real(f[i], force[i]);
    cs.set_real(f[3 + i], moment[i]);
  }
  const double h = 0.01, t_end = 1.0;
  for (int i = 0; i < 100; ++i) cs.do_step(i * h, h);
  const Eigen::Vector3d r = port - cog;
  const Eigen::Vector3d a = force / m;
  const Eigen::Vector3d alpha = inertia.ldlt().solve(r.cross(force) + moment);
  const Eigen::Vector3d u = 0.5 * a * t_end * t_end, theta = 0.5 * alpha * t_end * t_end;
  const Eigen::Vector3d u_port = u + theta.cross(r);
  const Eigen::Vector3d v_port = a * t_end + (alpha * t_end).cross(r);
  // Tolerance: rounding of the exact modal step over 100 steps.
  const double tol = 1e-10;
  const char* cog_names[] = {"q.cog.ux", "q.cog.uy", "q.cog.uz", "q.cog.rx", "q.cog.ry", "q.cog.rz"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(cs.get_real(cog_names[i]), u[i], tol * u.norm()) << cog_names[i];
    EXPECT_NEAR(cs.get_real(cog_names[3 + i]), theta[i], tol * theta.norm()) << cog_names[3 + i];
  }
  const char* pos[] = {"p3.x", "p3.y", "p3.z", "p3.rx", "p3.ry", "p3.rz"};
  const char* vel[] = {"p3.vx", "p3.vy", "p3.vz", "p3.wx", "p3.wy", "p3.wz"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(cs.get_real(pos[i]), u_port[i], tol * u_port.norm()) << pos[i];
    EXPECT_NEAR(cs.get_real(pos[3 + i]), theta[i], tol * theta.norm()) << pos[3 + i];
    EXPECT_NEAR(cs.get_real(vel[i]), v_port[i], tol * v_port.norm()) << vel[i];
    EXPECT_NEAR(cs.get_real(vel[3 + i]), alpha[i] * t_end, tol * alpha.norm()) << vel[3 + i];
  }
  EXPECT_DOUBLE_EQ(cs.get_real("p3.x0"), port.x());
}

TEST(RigidBodyFmu, FallsFreelyUnderGravity) {
  const Fmu fmu(fmu_path("RigidBody"));
  FmuInstance cs(fmu, "fall", fmi2CoSimulation);
  cs.initialize();
  EXPECT_TRUE(cs.get_boolean("gravity"));
  cs.do_step(0.0, 0.5);
  EXPECT_NEAR(cs.get_real("q.cog.uz"), -0.5 * 9.80665 * 0.25, 1e-12);
  EXPECT_NEAR(cs.get_real("q.cog.ux"), 0.0, 1e-15);
}

}  // namespace
}  // namespace mowersim::testing

namespace mowersim::testing {
namespace {

// First-order hold of inputs (fmi2SetRealInputDerivatives, order 1): a force F0 + F' t gives
// z = (F0 t^2 / 2 + F' t^3 / 6) / m exactly.
TEST(RigidBodyFmu, LinearlyInterpolatedInputGivesTheCubicClosedForm) {
  const import::Fmu fmu(fmu_path("RigidBody"));
  import::FmuInstance cs(fmu, "ramp", fmi2CoSimulation);
  cs.setup_experiment();
  cs.enter_initialization_mode();
  cs.set_boolean("gravity", false);
  cs.set_real("mass", 2.0);
  cs.exit_initialization_mode();
  const double f0 = 3.0, rate = 40.0, h = 0.25;  // N, N/s, s
  cs.set_real("p1.fz", f0);
  cs.set_real_input_derivatives({cs.vr("p1.fz")}, {rate});
  cs.do_step(0.0, h);
  EXPECT_NEAR(cs.get_real("q.cog.uz"), (f0 * h * h / 2 + rate * h * h * h / 6) / 2.0, 1e-14);
  EXPECT_NEAR(cs.get_real("p1.fz"), f0 + rate * h, 1e-12);  // the input reached its end value
  cs.do_step(h, h);  // the rate applied to one step only: the force is now held
  const double v1 = (f0 * h + rate * h * h / 2) / 2.0;
  const double z1 = (f0 * h * h / 2 + rate * h * h * h / 6) / 2.0;
  EXPECT_NEAR(cs.get_real("q.cog.uz"), z1 + v1 * h + (f0 + rate * h) * h * h / 4.0, 1e-14);
}

TEST(RigidBodyFmu, SecondOrderInputDerivativeIsRefused) {
  const import::Fmu fmu(fmu_path("RigidBody"));
  import::FmuInstance cs(fmu, "order", fmi2CoSimulation);
  cs.initialize();
  const fmi2ValueReference vr = cs.vr("p1.fz");
  const fmi2Integer order = 2;
  const double v = 1.0;
  EXPECT_EQ(fmu.functions().SetRealInputDerivatives(cs.component(), &vr, 1, &order, &v), fmi2Error);
  EXPECT_NE(cs.last_message().find("order 2 for 'p1.fz'"), std::string::npos) << cs.last_message();
}

}  // namespace
}  // namespace mowersim::testing
