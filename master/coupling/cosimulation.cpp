#include "master/coupling/cosimulation.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace mowersim::coupling {

CoSimulation::CoSimulation(Assembly& assembly, CoSimulationOptions options)
    : assembly_(assembly), options_(options) {
  if (!(options_.step > 0.0)) throw std::runtime_error("co-simulation: macro step must be > 0");
  const int multiple = options_.max_step_multiple;
  if (multiple < 1 || (multiple & (multiple - 1)) != 0 || multiple > (1 << 20)) {
    throw std::runtime_error("co-simulation: the largest macro step must be a power of two times "
                             "the step, got " + std::to_string(multiple));
  }
  while ((1 << max_level_) < multiple) ++max_level_;
  if (max_level_ > 0 && options_.scheme != InterfaceScheme::ramp) {
    throw std::runtime_error("co-simulation: a variable macro step needs the ramp interface scheme");
  }
  const auto& subs = assembly_.subsystems();
  for (std::size_t s = 0; s < subs.size(); ++s) all_.push_back(static_cast<int>(s));
  // Which subsystems each multiplier's reaction G^T e_j reaches.
  const SparseMatrix gt = assembly_.g().transpose();
  touched_.resize(assembly_.num_multipliers());
  for (int j = 0; j < gt.outerSize(); ++j) {
    std::set<int> set;
    for (SparseMatrix::InnerIterator it(gt, j); it; ++it) {
      const int port = static_cast<int>(it.row()) / 6;
      for (std::size_t s = 0; s < subs.size(); ++s) {
        const int p0 = assembly_.port_offset(static_cast<int>(s));
        if (port >= p0 && port < p0 + static_cast<int>(subs[s]->ports().size())) {
          set.insert(static_cast<int>(s));
        }
      }
    }
    touched_[j].assign(set.begin(), set.end());
  }
  if (options_.scheme == InterfaceScheme::ramp) {
    for (const auto& t : touched_) {
      for (int sub : t) {
        if (!subs[sub]->cs_interpolates_inputs()) {
          throw std::runtime_error("co-simulation: component '" + subs[sub]->name() +
                                   "' cannot interpolate its inputs (canInterpolateInputs is not "
                                   "true); the ramp interface scheme needs it, use the held scheme");
        }
      }
    }
  }
}

int CoSimulation::unknowns_per_multiplier() const {
  return options_.scheme == InterfaceScheme::ramp ? 2 : 1;
}

Eigen::VectorXd CoSimulation::unknowns() const {
  if (options_.scheme == InterfaceScheme::held) return lambda_;
  Eigen::VectorXd p(2 * lambda_.size());
  p << lambda_a_, lambda_;
  return p;
}

void CoSimulation::set_unknowns(const Eigen::VectorXd& p) {
  const auto m = lambda_.size();
  if (options_.scheme == InterfaceScheme::held) {
    lambda_ = p;
  } else {
    lambda_a_ = p.head(m);
    lambda_ = p.tail(m);
  }
}

void CoSimulation::initialize(double t0, const Eigen::VectorXd& x0_in,
                              const Eigen::VectorXd& lambda0) {
  const Eigen::VectorXd x0 = assembly_.project(x0_in);
  lambda_ = lambda0.size() == assembly_.num_multipliers()
                ? lambda0
                : assembly_.consistent_multipliers(t0, x0);
  lambda_a_ = lambda_;
  const auto& subs = assembly_.subsystems();
  for (std::size_t s = 0; s < subs.size(); ++s) {
    subs[s]->cs_initialize(t0, x0.segment(assembly_.state_offset(static_cast<int>(s)),
                                          subs[s]->num_states()));
  }
  t0_ = t0;
  tick_ = 0;
  y_ = Eigen::VectorXd::Zero(6 * assembly_.num_ports());
  yv_ = y_;
  gather(all_);
  jacobian_lu_.clear();
  level_ = calm_ = 0;
  last_step_ = 0.0;
  t_start_ = t0;
  y_before_ = y_;
  yv_before_ = yv_;
  violation_ = assembly_.constraint_violation(y_);
}

void CoSimulation::apply(const Eigen::VectorXd& p, const std::vector<int>& which) {
  // Bushings act with the motion at the start of the step (explicit, held over the step).
  const auto m = lambda_.size();
  const bool ramp = options_.scheme == InterfaceScheme::ramp;
  const Eigen::VectorXd w = assembly_.wrenches(ramp ? p.head(m) : p, y_start_, yv_start_);
  Eigen::VectorXd rate;
  if (ramp) rate = assembly_.g().transpose() * ((p.tail(m) - p.head(m)) / macro_step());
  const auto& subs = assembly_.subsystems();
  for (int s : which) {
    const int p0 = assembly_.port_offset(s);
    for (std::size_t k = 0; k < subs[s]->ports().size(); ++k) {
      subs[s]->cs_set_port_wrench(static_cast<int>(k), w.segment<6>(6 * (p0 + k)));
      if (ramp) subs[s]->cs_set_port_wrench_rate(static_cast<int>(k), rate.segment<6>(6 * (p0 + k)));
    }
  }
}

void CoSimulation::step_all(const std::vector<int>& which) {
  const auto& subs = assembly_.subsystems();
  for (int s : which) {
    subs[s]->cs_do_step(time(), macro_step());
    ++subsystem_steps_;
  }
}

void CoSimulation::gather(const std::vector<int>& which) {
  const auto& subs = assembly_.subsystems();
  for (int s : which) {
    const int p0 = assembly_.port_offset(s);
    for (std::size_t k = 0; k < subs[s]->ports().size(); ++k) {
      y_.segment<6>(6 * (p0 + k)) = subs[s]->cs_port_motion(static_cast<int>(k));
      yv_.segment<6>(6 * (p0 + k)) = subs[s]->cs_port_velocity(static_cast<int>(k));
    }
  }
}

Eigen::VectorXd CoSimulation::interface_residual() const {
  // Position level: G Y(t+h) / h (m/s). The combination G Y' + (2/h) G Y, deadbeat for a rigid
  // mass, makes the error grow by about -1.7 per step at the stiff ports of a flexible
  // component (tests/coupling/flexible_case_test.cpp); the position-level residual keeps every
  // case bounded (velocity errors are not damped by the scheme, only by the components).
  if (options_.scheme == InterfaceScheme::held) return assembly_.g() * y_ / macro_step();
  const auto m = lambda_.size();
  Eigen::VectorXd r(2 * m);
  r.head(m) = assembly_.g() * y_ / macro_step();
  r.tail(m) = assembly_.g() * yv_;
  return r;
}

void CoSimulation::build_interface_jacobian(const Eigen::VectorXd& r0) {
  const int m = assembly_.num_multipliers();
  const int n = unknowns_per_multiplier() * m;
  const auto& subs = assembly_.subsystems();
  Eigen::MatrixXd j(n, n);
  const Eigen::VectorXd y_base = y_, yv_base = yv_, p0 = unknowns();
  for (int c = 0; c < n; ++c) {
    const std::vector<int>& touched = touched_[c % m];
    const double delta = options_.perturbation * std::max(1.0, 1e-3 * std::abs(p0[c]));
    Eigen::VectorXd pp = p0;
    pp[c] += delta;
    for (int s : touched) subs[s]->cs_restore_state();
    apply(pp, touched);
    step_all(touched);
    gather(touched);
    j.col(c) = (interface_residual() - r0) / delta;
    y_ = y_base;
    yv_ = yv_base;
  }
  Eigen::PartialPivLU<Eigen::MatrixXd>& lu = jacobian_lu_[level_];
  lu.compute(j);
  const double rcond = lu.rcond();
  if (!(rcond > 1e-14)) {
    throw std::runtime_error("co-simulation: the interface Jacobian dr/dlambda is singular "
                             "(reciprocal condition " + std::to_string(rcond) + ")");
  }
}

double CoSimulation::attempt_step() {
  const auto& subs = assembly_.subsystems();
  const int m = assembly_.num_multipliers();
  if (options_.scheme == InterfaceScheme::ramp) {
    // Predict: continue the last ramp over this step's length (exact for reactions linear in
    // time).
    const Eigen::VectorXd last_a = lambda_a_;
    lambda_a_ = lambda_;
    if (last_step_ > 0.0) lambda_ += (lambda_ - last_a) * (macro_step() / last_step_);
    if (max_level_ > 0) predicted_ = unknowns();
  }
  apply(unknowns(), all_);
  step_all(all_);
  gather(all_);
  last_iterations_ = 0;
  if (m == 0) return 0.0;
  Eigen::VectorXd r = interface_residual();
  // Right after the finite differences the touched subsystems hold perturbed steps: correct
  // (and so re-step everyone) at least once.
  bool must_correct = false;
  if (!jacobian_lu_.count(level_)) {
    build_interface_jacobian(r);
    must_correct = true;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd>& lu = jacobian_lu_.at(level_);
  while (must_correct || (r.cwiseAbs().maxCoeff() > options_.tolerance &&
                          last_iterations_ < options_.max_iterations)) {
    must_correct = false;
    set_unknowns(unknowns() - lu.solve(r));
    for (const auto& s : subs) s->cs_restore_state();
    apply(unknowns(), all_);
    step_all(all_);
    gather(all_);
    r = interface_residual();
    ++last_iterations_;
  }
  residual_ = r.cwiseAbs().maxCoeff();
  violation_ = assembly_.constraint_violation(y_);
  if (max_level_ == 0) return 0.0;
  const Eigen::VectorXd p = unknowns();
  return ((p - predicted_).array().abs() /
          (options_.reaction_atol + options_.reaction_rtol * p.array().abs()))
      .maxCoeff();
}

void CoSimulation::step() {
  // Steps in a row within a tenth of the tolerance before the macro step doubles: a single calm
  // step (a reaction passing through its extremum) is no sign that the motion has settled.
  constexpr int kCalmSteps = 4;
  const auto& subs = assembly_.subsystems();
  y_start_ = y_;
  yv_start_ = yv_;
  if (max_level_ > 0) {
    lambda_a_start_ = lambda_a_;
    lambda_start_ = lambda_;
  }
  for (const auto& s : subs) s->cs_save_state();
  double error = attempt_step();
  while (error > 1.0 && level_ > 0) {
    // Missed: back to the start, half the step.
    for (const auto& s : subs) s->cs_restore_state();
    lambda_a_ = lambda_a_start_;
    lambda_ = lambda_start_;
    y_ = y_start_;
    yv_ = yv_start_;
    --level_;
    calm_ = 0;
    error = attempt_step();
  }
  t_start_ = time();
  y_before_ = y_start_;
  yv_before_ = yv_start_;
  last_step_ = macro_step();
  tick_ += std::int64_t{1} << level_;
  if (max_level_ == 0) return;
  calm_ = error <= 0.1 ? calm_ + 1 : 0;
  if (calm_ >= kCalmSteps && level_ < max_level_) {
    ++level_;
    calm_ = 0;
  }
}

void CoSimulation::advance_to(double t) {
  const auto target = static_cast<std::int64_t>(std::llround((t - t0_) / options_.step));
  while (tick_ < target) step();
}

Eigen::VectorXd CoSimulation::states() {
  Eigen::VectorXd x(assembly_.num_states());
  const auto& subs = assembly_.subsystems();
  for (std::size_t s = 0; s < subs.size(); ++s) {
    x.segment(assembly_.state_offset(static_cast<int>(s)), subs[s]->num_states()) =
        subs[s]->cs_states();
  }
  return x;
}

OutputSample CoSimulation::probes_at(double t) const {
  const double end = time(), h = end - t_start_;
  const double slack = 1e-9 * options_.step;
  if (!(t >= t_start_ - slack && t <= end + slack)) {
    throw std::runtime_error("co-simulation: probes at t = " + std::to_string(t) +
                             " s, outside the last macro step [" + std::to_string(t_start_) + ", " +
                             std::to_string(end) + "] s");
  }
  OutputSample o;
  o.time = t;
  if (h <= slack || std::abs(t - end) <= slack) {  // at the step's end: its own outputs
    o.probe_motion = assembly_.probe_rows() * y_;
    o.probe_velocity = assembly_.probe_rows() * yv_;
    return o;
  }
  // Cubic Hermite on [t_start, end] from the motions and velocities at both ends.
  const double s = std::clamp((t - t_start_) / h, 0.0, 1.0), s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  const Eigen::VectorXd y = h00 * y_before_ + h10 * h * yv_before_ + h01 * y_ + h11 * h * yv_;
  // The derivative of the same cubic.
  const double d00 = (6 * s2 - 6 * s) / h, d10 = 3 * s2 - 4 * s + 1, d01 = (-6 * s2 + 6 * s) / h,
               d11 = 3 * s2 - 2 * s;
  const Eigen::VectorXd yv = d00 * y_before_ + d10 * yv_before_ + d01 * y_ + d11 * yv_;
  o.probe_motion = assembly_.probe_rows() * y;
  o.probe_velocity = assembly_.probe_rows() * yv;
  return o;
}

OutputSample CoSimulation::sample(const std::vector<NamedOutput>& outputs) {
  OutputSample o = probes_at(time());
  o.named.resize(static_cast<Eigen::Index>(outputs.size()));
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    o.named[static_cast<Eigen::Index>(k)] =
        assembly_.subsystems().at(outputs[k].subsystem)->cs_real_variable(outputs[k].variable);
  }
  return o;
}

}  // namespace mowersim::coupling
