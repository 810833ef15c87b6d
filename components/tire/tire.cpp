#include "components/tire/tire.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <sstream>

namespace mowersim::tire {

namespace {
void require_positive(const char* name, double value, const char* unit) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream s;
    s.precision(17);
    s << name << " must be positive and finite, got " << value << " " << unit;
    throw core::InvalidParameter(s.str());
  }
}
// Output layout of the hub port (VariableTable::port): x y z rx ry rz vx vy vz wx wy wz.
constexpr int kOutX = 0, kOutZ = 2, kOutRx = 3, kOutRy = 4, kOutVx = 6, kOutVz = 8, kOutWx = 9,
              kOutWy = 10;
// Input layout: fx fy fz mx my mz.
constexpr int kInFx = 0, kInFz = 2, kInMx = 3, kInMy = 4;
}  // namespace

Tire::Tire() { hub_.name = "hub"; }

void Tire::declare(core::VariableTable& table) {
  table.parameter("wheel_mass", wheel_mass_, "kg", "Mass of wheel and tire");
  table.parameter("spin_inertia", spin_inertia_, "kg.m2", "Moment of inertia about the spin axis (y)");
  table.parameter("tilt_inertia", tilt_inertia_, "kg.m2",
                  "Moment of inertia about the longitudinal axis (x) through the hub");
  table.parameter("radial_stiffness", radial_stiffness_, "N/m", "Radial (vertical) tire stiffness");
  table.parameter("damping_ratio", damping_ratio_, "1",
                  "Radial damping as a fraction of the critical damping 2 sqrt(k m_wheel)");
  table.parameter("gravity", gravity_, "Apply gravity (9.80665 m/s2 along -z) to the wheel");
  table.parameter("hub_x", hub_xyz_[0], "m", "Reference position of the wheel centre, x");
  table.parameter("hub_y", hub_xyz_[1], "m", "Reference position of the wheel centre, y");
  table.parameter("hub_z", hub_xyz_[2], "m", "Reference position of the wheel centre, z");
  table.calculated("static_deflection", static_deflection_, "m",
                   "Tire compression under the wheel's own weight, m g / k (0 without gravity)");
  table.calculated("damping_constant", damping_, "N.s/m", "Radial damping constant c");
  table.state("x", "m", "m/s", "Longitudinal displacement of the wheel centre");
  table.state("z", "m", "m/s", "Vertical displacement of the wheel centre from the undeformed tire");
  table.state("rx", "rad", "rad/s", "Tilt rotation of the wheel about x");
  table.state("ry", "rad", "rad/s", "Spin rotation of the wheel about y");
  table.state("vx", "m/s", "m/s2", "Longitudinal velocity of the wheel centre");
  table.state("vz", "m/s", "m/s2", "Vertical velocity of the wheel centre");
  table.state("wx", "rad/s", "rad/s2", "Tilt angular velocity");
  table.state("wy", "rad/s", "rad/s2", "Spin angular velocity");
  table.port(hub_, "the wheel centre");
  contact_force_output_ =
      table.output("contact_force", "N", "Vertical ground contact force, compression positive");
}

void Tire::setup(const core::ModelContext&) {
  require_positive("wheel_mass", wheel_mass_, "kg");
  require_positive("spin_inertia", spin_inertia_, "kg m^2");
  require_positive("tilt_inertia", tilt_inertia_, "kg m^2");
  require_positive("radial_stiffness", radial_stiffness_, "N/m");
  if (!std::isfinite(damping_ratio_) || damping_ratio_ < 0.0) {
    std::ostringstream s;
    s << "damping_ratio must be non-negative and finite, got " << damping_ratio_;
    throw core::InvalidParameter(s.str());
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(hub_xyz_[i])) {
      throw core::InvalidParameter(std::string("hub_") + "xyz"[i] + " must be finite");
    }
  }
  hub_.position = Eigen::Vector3d(hub_xyz_[0], hub_xyz_[1], hub_xyz_[2]);
  damping_ = 2.0 * damping_ratio_ * std::sqrt(radial_stiffness_ * wheel_mass_);
  static_deflection_ = gravity_ ? wheel_mass_ * kStandardGravity / radial_stiffness_ : 0.0;
}

double Tire::contact_force(const Eigen::VectorXd& x) const {
  // No force above the ground, even when the wheel moves down fast: the damper acts only while
  // the tire is compressed.
  if (x[kZ] >= 0.0) return 0.0;
  return std::max(0.0, -radial_stiffness_ * x[kZ] - damping_ * x[kVz]);
}

void Tire::derivatives(double, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                       Eigen::Ref<Eigen::VectorXd> dx) const {
  const int i = hub_.input_offset;
  const double g = gravity_ ? kStandardGravity : 0.0;
  dx[kX] = x[kVx];
  dx[kZ] = x[kVz];
  dx[kRx] = x[kWx];
  dx[kRy] = x[kWy];
  dx[kVx] = u[i + kInFx] / wheel_mass_;
  dx[kVz] = (contact_force(x) + u[i + kInFz]) / wheel_mass_ - g;
  dx[kWx] = u[i + kInMx] / tilt_inertia_;
  dx[kWy] = u[i + kInMy] / spin_inertia_;
}

void Tire::outputs(double, const Eigen::VectorXd& x, const Eigen::VectorXd&,
                   Eigen::Ref<Eigen::VectorXd> y) const {
  const int o = hub_.output_offset;
  y.segment(o, core::kPortOutputs).setZero();
  y[o + kOutX] = x[kX];
  y[o + kOutZ] = x[kZ];
  y[o + kOutRx] = x[kRx];
  y[o + kOutRy] = x[kRy];
  y[o + kOutVx] = x[kVx];
  y[o + kOutVz] = x[kVz];
  y[o + kOutWx] = x[kWx];
  y[o + kOutWy] = x[kWy];
  y[contact_force_output_] = contact_force(x);
}

Eigen::SparseMatrix<double> Tire::jacobian(double, const Eigen::VectorXd& x,
                                           const Eigen::VectorXd&) const {
  // Rows [x'; y], columns [x; u]. In contact dF/dz = -k, dF/dvz = -c; lifted off both are 0
  // (kept as explicit zeros: the pattern does not change). On the kink itself (z = 0, or a
  // spring-damper force of exactly 0) F is not differentiable; the derivative is the one-sided
  // one towards compression, the contact branch, whenever the spring-damper force is not
  // tensile (z <= 0 and -k z - c z' >= 0). A tire resting on the undeformed tire (the reference
  // pose) is so seen to carry load: the master's static Newton step from there is the contact
  // step, not a step without stiffness. Off the kink the branches are those of F itself; the
  // exact co-simulation step never reads the Jacobian on the kink (its event indicator is 0
  // there and CVODE takes the step).
  const int nx = kNumStates;
  const bool contact = x[kZ] <= 0.0 && -radial_stiffness_ * x[kZ] - damping_ * x[kVz] >= 0.0;
  const double dfdz = contact ? -radial_stiffness_ : 0.0;
  const double dfdv = contact ? -damping_ : 0.0;
  const int ny = hub_.output_offset + core::kPortOutputs + 1;
  std::vector<Eigen::Triplet<double>> t;
  for (int s = 0; s < 4; ++s) t.emplace_back(s, 4 + s, 1.0);
  const int in = nx + hub_.input_offset;
  t.emplace_back(kVx, in + kInFx, 1.0 / wheel_mass_);
  t.emplace_back(kVz, kZ, dfdz / wheel_mass_);
  t.emplace_back(kVz, kVz, dfdv / wheel_mass_);
  t.emplace_back(kVz, in + kInFz, 1.0 / wheel_mass_);
  t.emplace_back(kWx, in + kInMx, 1.0 / tilt_inertia_);
  t.emplace_back(kWy, in + kInMy, 1.0 / spin_inertia_);
  const int o = nx + hub_.output_offset;
  const int out_state[][2] = {{kOutX, kX},   {kOutZ, kZ},   {kOutRx, kRx}, {kOutRy, kRy},
                              {kOutVx, kVx}, {kOutVz, kVz}, {kOutWx, kWx}, {kOutWy, kWy}};
  for (const auto& p : out_state) t.emplace_back(o + p[0], p[1], 1.0);
  t.emplace_back(nx + contact_force_output_, kZ, dfdz);
  t.emplace_back(nx + contact_force_output_, kVz, dfdv);
  Eigen::SparseMatrix<double> j(nx + ny, nx + hub_.input_offset + core::kPortInputs);
  j.setFromTriplets(t.begin(), t.end());
  return j;
}

void Tire::event_indicators(double, const Eigen::VectorXd& x, const Eigen::VectorXd&,
                            Eigen::Ref<Eigen::VectorXd> z) const {
  // Contact needs compression (-k z > 0) and a compressive spring-damper force: the first
  // term crosses zero at touchdown, the second at lift-off.
  const double spring = -radial_stiffness_ * x[kZ];
  z[0] = std::min(spring, spring - damping_ * x[kVz]);
}

bool Tire::advance_exact(double h, const Eigen::VectorXd& u, const Eigen::VectorXd& du,
                         Eigen::VectorXd& x) const {
  Eigen::VectorXd z(1);
  event_indicators(0.0, x, u, z);
  if (z[0] == 0.0) return false;
  const bool contact = z[0] > 0.0;
  // Within one contact mode x' = A x + B u(s) + b exactly (A, B from the Jacobian of that
  // mode). Augmented with w = [x; 1; s]: w' = M w, M = [A, B u + b, B du; 0, 0, 0; 0, 1, 0].
  const int nx = kNumStates, nu = static_cast<int>(u.size());
  const Eigen::MatrixXd j = Eigen::MatrixXd(jacobian(0.0, x, u));
  const Eigen::MatrixXd a = j.topLeftCorner(nx, nx), b = j.block(0, nx, nx, nu);
  Eigen::VectorXd f(nx);
  derivatives(0.0, x, u, f);
  const Eigen::VectorXd c0 = f - a * x;  // B u + b
  const Eigen::VectorXd c1 = b * du;
  Propagator& p = propagators_[contact ? 1 : 0];
  const double tau = h / kContactChecks;
  if (p.h != h || p.a.rows() != nx || p.a != a) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * nx, 3 * nx);
    m.topLeftCorner(nx, nx) = a;
    m.block(0, nx, nx, nx).setIdentity();
    m.block(nx, 2 * nx, nx, nx).setIdentity();
    const Eigen::MatrixXd e = (m * tau).exp();
    p.h = h;
    p.a = a;
    p.phi = e.topLeftCorner(nx, nx);
    p.g0 = e.block(0, nx, nx, nx);
    p.g1 = e.block(0, 2 * nx, nx, nx);
  }
  Eigen::VectorXd w = x;
  for (int i = 1; i <= kContactChecks; ++i) {
    // Sub-step from s = (i - 1) tau: the load there is c0 + c1 (i - 1) tau.
    w = p.phi * w + p.g0 * (c0 + c1 * ((i - 1) * tau)) + p.g1 * c1;
    event_indicators(0.0, w, u + du * (h * i / kContactChecks), z);
    if (contact ? !(z[0] > 0.0) : !(z[0] < 0.0)) return false;  // the mode changes in the step
  }
  x = w;
  return true;
}

std::string Tire::event_name(int, bool rising) const {
  return rising ? "tire touchdown (the wheel reaches the ground)"
                : "tire lift-off (the contact force reaches zero)";
}

}  // namespace mowersim::tire
