#include "components/shaker/shaker.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <sstream>

namespace mowersim::shaker {

namespace {
// Port output layout (VariableTable::port): x y z rx ry rz, then vx vy vz wx wy wz.
constexpr int kOutVelocity = 6;

void require_non_negative(const char* name, double value, const char* unit) {
  if (!std::isfinite(value) || value < 0.0) {
    std::ostringstream s;
    s.precision(17);
    s << name << " must be non-negative and finite, got " << value << " " << unit;
    throw core::InvalidParameter(s.str());
  }
}
}  // namespace

Shaker::Shaker() { armature_.name = "armature"; }

void Shaker::declare(core::VariableTable& table) {
  static const char* kAxis[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    table.parameter(
        std::string("direction_") + kAxis[i], direction_[i], "1",
        std::string("Direction of the force on the structure (normalized), ") + kAxis[i]);
  }
  for (int i = 0; i < 3; ++i) {
    table.parameter(std::string("armature_") + kAxis[i], armature_xyz_[i], "m",
                    std::string("Reference position of the armature port, ") + kAxis[i]);
  }
  table.parameter("signal", signal_text_, "Excitation: linear_sweep, log_sweep or stepped_sine");
  table.parameter("start_frequency", spec_.start_frequency_hz, "Hz", "Frequency at the start");
  table.parameter("stop_frequency", spec_.stop_frequency_hz, "Hz",
                  "Frequency at the end (stepped sine: the last line if on the step grid)");
  table.parameter("duration", spec_.duration, "s", "Length of a sweep (not used by stepped_sine)");
  table.parameter("amplitude", spec_.amplitude, "N", "Amplitude of the coil force");
  table.parameter("fade_in", spec_.fade_in, "s", "Length of the sin^2 fade-in at the start");
  table.parameter("fade_out", spec_.fade_out, "s", "Length of the sin^2 fade-out at the end");
  table.parameter("start_time", spec_.start_time, "s", "Time at which the signal starts");
  table.parameter("dwell", spec_.dwell, "s", "Stepped sine: time spent on each line");
  table.parameter("frequency_step", spec_.frequency_step_hz, "Hz",
                  "Stepped sine: spacing of the lines");
  table.parameter("armature_mass", mass_, "kg",
                  "Moving mass of the armature (0: pure force source, see docs/fmus.md)");
  table.parameter("suspension_stiffness", stiffness_, "N/m",
                  "Stiffness of the armature suspension to the ground");
  table.parameter("suspension_damping", damping_, "N.s/m",
                  "Damping of the armature suspension to the ground");
  table.calculated("signal_length", length_, "s",
                   "Length of the signal window (duration, or lines x dwell)");
  table.state("s", "m", "m/s", "Armature displacement along the direction");
  table.state("v", "m/s", "m/s2", "Armature velocity along the direction");
  table.port(armature_, "the armature (moves along the direction only)");
  force_output_ = table.output(
      "force", "N", "Force cell between armature and structure, positive pushing along +direction");
  force_xyz_output_ = table.output("force_x", "N", "Force cell reading times direction, x");
  table.output("force_y", "N", "Force cell reading times direction, y");
  table.output("force_z", "N", "Force cell reading times direction, z");
  drive_output_ = table.output("drive_force", "N", "Coil force F(t) of the signal");
  frequency_output_ = table.output("frequency", "Hz", "Instantaneous frequency of the signal");
}

void Shaker::setup(const core::ModelContext&) {
  static const char* kAxis[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(direction_[i])) {
      throw core::InvalidParameter(std::string("direction_") + kAxis[i] + " must be finite");
    }
    if (!std::isfinite(armature_xyz_[i])) {
      throw core::InvalidParameter(std::string("armature_") + kAxis[i] + " must be finite");
    }
  }
  const Eigen::Vector3d d(direction_[0], direction_[1], direction_[2]);
  if (d.norm() == 0.0) {
    throw core::InvalidParameter("direction_x/direction_y/direction_z is the zero vector");
  }
  e_ = d.normalized();
  require_non_negative("armature_mass", mass_, "kg");
  require_non_negative("suspension_stiffness", stiffness_, "N/m");
  require_non_negative("suspension_damping", damping_, "N.s/m");
  if (mass_ == 0.0 && (stiffness_ != 0.0 || damping_ != 0.0)) {
    std::ostringstream s;
    s.precision(17);
    s << "armature_mass = 0 (a pure force source) needs suspension_stiffness = 0 and "
         "suspension_damping = 0, got "
      << stiffness_ << " N/m and " << damping_ << " N.s/m";
    throw core::InvalidParameter(s.str());
  }
  spec_.kind = signal_kind(signal_text_);
  signal_ = SweepSignal(spec_);
  length_ = signal_.length();
  armature_.position = Eigen::Vector3d(armature_xyz_[0], armature_xyz_[1], armature_xyz_[2]);
  propagator_h_ = -1.0;  // the mass, stiffness or damping may have changed
}

double Shaker::force_cell(double t, const Eigen::VectorXd&, const Eigen::VectorXd& u) const {
  if (mass_ == 0.0) return signal_.force(t);
  return -e_.dot(u.segment<3>(armature_.input_offset));
}

void Shaker::derivatives(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                         Eigen::Ref<Eigen::VectorXd> dx) const {
  dx[kS] = x[kV];
  if (mass_ == 0.0) {
    dx[kV] = 0.0;
    return;
  }
  const double port_force = e_.dot(u.segment<3>(armature_.input_offset));
  dx[kV] = (signal_.force(t) - stiffness_ * x[kS] - damping_ * x[kV] + port_force) / mass_;
}

void Shaker::outputs(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                     Eigen::Ref<Eigen::VectorXd> y) const {
  const int o = armature_.output_offset;
  y.segment(o, core::kPortOutputs).setZero();
  y.segment<3>(o) = x[kS] * e_;
  y.segment<3>(o + kOutVelocity) = x[kV] * e_;
  const double f = force_cell(t, x, u);
  y[force_output_] = f;
  y.segment<3>(force_xyz_output_) = f * e_;
  y[drive_output_] = signal_.force(t);
  y[frequency_output_] = signal_.frequency_hz(t);
}

bool Shaker::advance_exact_at(double t, double h, const Eigen::VectorXd& u, const Eigen::VectorXd& du,
                              Eigen::VectorXd& x) const {
  if (mass_ == 0.0) {  // no dynamics: s' = v, v' = 0
    x[kS] += x[kV] * h;
    return true;
  }
  const double tau = h / kSignalPoints;
  if (h != propagator_h_) {
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    m(0, 1) = 1.0;
    m(1, 0) = -stiffness_ / mass_;
    m(1, 1) = -damping_ / mass_;
    m.block<2, 2>(0, 2).setIdentity();
    m.block<2, 2>(2, 4).setIdentity();
    const Eigen::Matrix<double, 6, 6> e = (m * tau).exp();
    phi_ = e.block<2, 2>(0, 0);
    g0_ = e.block<2, 2>(0, 2);
    g1_ = e.block<2, 2>(0, 4);
    propagator_h_ = h;
  }
  const double f0 = e_.dot(u.segment<3>(armature_.input_offset));
  const double f1 = du.size() ? e_.dot(du.segment<3>(armature_.input_offset)) : 0.0;
  Eigen::Vector2d w(x[kS], x[kV]);
  double coil = signal_.force(t);
  for (int i = 0; i < kSignalPoints; ++i) {
    const double next = signal_.force(t + (i + 1) * tau);
    const Eigen::Vector2d c0(0.0, (coil + f0 + f1 * i * tau) / mass_);
    const Eigen::Vector2d c1(0.0, ((next - coil) / tau + f1) / mass_);
    w = phi_ * w + g0_ * c0 + g1_ * c1;
    coil = next;
  }
  x[kS] = w[0];
  x[kV] = w[1];
  return true;
}

Eigen::SparseMatrix<double> Shaker::jacobian(double, const Eigen::VectorXd&,
                                             const Eigen::VectorXd&) const {
  // Rows [s', v', y], columns [s, v, u]. The pattern is that of a massive armature along any
  // direction; a massless one keeps it with explicit zeros (the pattern may not depend on
  // parameter values).
  const int nx = kNumStates;
  const bool massive = mass_ > 0.0;
  const double inv_m = massive ? 1.0 / mass_ : 0.0;
  const int in = nx + armature_.input_offset;
  std::vector<Eigen::Triplet<double>> t;
  t.emplace_back(kS, kV, 1.0);
  t.emplace_back(kV, kS, -stiffness_ * inv_m);
  t.emplace_back(kV, kV, -damping_ * inv_m);
  for (int i = 0; i < 3; ++i) t.emplace_back(kV, in + i, e_[i] * inv_m);
  const int o = nx + armature_.output_offset;
  for (int i = 0; i < 3; ++i) {
    t.emplace_back(o + i, kS, e_[i]);
    t.emplace_back(o + kOutVelocity + i, kV, e_[i]);
  }
  // force = -e . f (massive), F(t) (massless); force_xyz = force e.
  const double cell = massive ? -1.0 : 0.0;
  for (int i = 0; i < 3; ++i) t.emplace_back(nx + force_output_, in + i, cell * e_[i]);
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 3; ++i)
      t.emplace_back(nx + force_xyz_output_ + r, in + i, cell * e_[r] * e_[i]);
  const int ny = frequency_output_ + 1;
  Eigen::SparseMatrix<double> j(nx + ny, nx + armature_.input_offset + core::kPortInputs);
  j.setFromTriplets(t.begin(), t.end());
  return j;
}

}  // namespace mowersim::shaker
