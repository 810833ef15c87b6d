#include "master/coupling/model_subsystem.hpp"

#include <cmath>
#include <stdexcept>

namespace mowersim::coupling {

namespace {
// Port output layout of core::VariableTable::port: x y z rx ry rz vx vy vz wx wy wz.
constexpr int kMotion = 0, kVelocity = 6;
}  // namespace

ModelSubsystem::ModelSubsystem(std::string name, std::unique_ptr<core::Model> model,
                               const std::vector<system::ParameterValue>& parameters,
                               std::optional<bool> gravity, double max_substep)
    : name_(std::move(name)), model_(std::move(model)), max_substep_(max_substep) {
  if (!model_) throw std::runtime_error("subsystem '" + name_ + "': no model");
  model_->declare(table_);
  auto set = [&](const system::ParameterValue& p) {
    const core::Variable* v = nullptr;
    try {
      v = &table_.find(p.name);
    } catch (const std::out_of_range&) {
      throw std::runtime_error("subsystem '" + name_ + "' has no parameter '" + p.name + "'");
    }
    if (v->causality != core::Causality::parameter) {
      throw std::runtime_error("subsystem '" + name_ + "': '" + p.name + "' is not a parameter");
    }
    if (p.kind == system::ParameterValue::Kind::real && v->real) {
      *v->real = p.real;
    } else if (p.kind == system::ParameterValue::Kind::boolean && v->boolean) {
      *v->boolean = p.boolean;
    } else if (p.kind == system::ParameterValue::Kind::string && v->string) {
      *v->string = p.string;
    } else {
      throw std::runtime_error("subsystem '" + name_ + "': parameter '" + p.name +
                               "' has another type than the value given");
    }
  };
  for (const auto& p : parameters) set(p);
  if (gravity) {
    for (const auto& v : table_.variables()) {
      if (v.name == "gravity" && v.boolean) *v.boolean = *gravity;
    }
  }
  try {
    model_->setup(core::ModelContext{});
  } catch (const std::exception& e) {
    throw std::runtime_error("subsystem '" + name_ + "': " + e.what());
  }
  const int nx = table_.num_states();
  x_start_ = Eigen::VectorXd::Zero(nx);
  state_names_.resize(nx);
  num_outputs_ = table_.num_outputs();
  u_ = Eigen::VectorXd::Zero(table_.num_inputs());
  for (const auto& v : table_.variables()) {
    if (v.role == core::Role::state) {
      x_start_[v.index] = v.start;
      state_names_[v.index] = v.name;
    }
  }
  // Ports: every calculated parameter "<p>.x0" with the outputs "<p>.x" and inputs "<p>.fx".
  for (const auto& v : table_.variables()) {
    const std::string& n = v.name;
    if (v.causality != core::Causality::calculated_parameter || n.size() < 4 ||
        n.compare(n.size() - 3, 3, ".x0") != 0) {
      continue;
    }
    const std::string p = n.substr(0, n.size() - 3);
    PortInfo info;
    info.name = p;
    info.position = {*table_.find(p + ".x0").real, *table_.find(p + ".y0").real,
                     *table_.find(p + ".z0").real};
    ports_.push_back(info);
    input_offset_.push_back(table_.find(p + ".fx").index);
    output_offset_.push_back(table_.find(p + ".x").index);
  }
  x_ = x_start_;
  // Pattern from the model's structural Jacobian (rows [f; g], columns [x; u]).
  const int np = static_cast<int>(ports_.size());
  const Eigen::SparseMatrix<double> j = model_->jacobian(0.0, x_, u_);
  pattern_.dfdx = BoolMatrix::Constant(nx, nx, false);
  pattern_.dfdw = BoolMatrix::Constant(nx, 6 * np, false);
  pattern_.dydx = BoolMatrix::Constant(12 * np, nx, false);
  pattern_.dydw = BoolMatrix::Constant(12 * np, 6 * np, false);
  std::vector<int> in_port(u_.size(), -1), out_port(num_outputs_, -1);
  for (int k = 0; k < np; ++k) {
    for (int i = 0; i < 6; ++i) in_port[input_offset_[k] + i] = 6 * k + i;
    for (int i = 0; i < 12; ++i) out_port[output_offset_[k] + i] = 12 * k + i;
  }
  for (int c = 0; c < j.outerSize(); ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(j, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      const bool col_state = c < nx;
      const int cw = col_state ? -1 : in_port[c - nx];
      if (!col_state && cw < 0) continue;
      if (r < nx) {
        if (col_state) pattern_.dfdx(r, c) = true; else pattern_.dfdw(r, cw) = true;
      } else {
        const int ry = out_port[r - nx];
        if (ry < 0) continue;
        if (col_state) pattern_.dydx(ry, c) = true; else pattern_.dydw(ry, cw) = true;
      }
    }
  }
}

void ModelSubsystem::set_states(const Eigen::VectorXd& x) {
  if (x.size() != x_.size()) {
    throw std::runtime_error("subsystem '" + name_ + "': " + std::to_string(x.size()) +
                             " states given, " + std::to_string(x_.size()) + " expected");
  }
  x_ = x;
}

void ModelSubsystem::set_port_wrench(int port, const Vector6d& w) {
  u_.segment<6>(input_offset_.at(port)) = w;
}

Eigen::VectorXd ModelSubsystem::derivatives() {
  Eigen::VectorXd dx(x_.size());
  model_->derivatives(t_, x_, u_, dx);
  return dx;
}

Eigen::VectorXd ModelSubsystem::event_indicators() {
  Eigen::VectorXd z(model_->num_event_indicators());
  model_->event_indicators(t_, x_, u_, z);
  return z;
}

Eigen::VectorXd ModelSubsystem::outputs_at(const Eigen::VectorXd& x,
                                           const Eigen::VectorXd& u) const {
  Eigen::VectorXd y(num_outputs_);
  model_->outputs(t_, x, u, y);
  return y;
}

Vector6d ModelSubsystem::port_motion(int port) {
  return outputs_at(x_, u_).segment<6>(output_offset_.at(port) + kMotion);
}

Vector6d ModelSubsystem::port_velocity(int port) {
  return outputs_at(x_, u_).segment<6>(output_offset_.at(port) + kVelocity);
}

LocalJacobian ModelSubsystem::jacobian() {
  const int nx = num_states();
  const int np = static_cast<int>(ports_.size());
  const Eigen::MatrixXd j(model_->jacobian(t_, x_, u_));
  Eigen::MatrixXd dfdw(nx, 6 * np), dydx(12 * np, nx), dydw(12 * np, 6 * np);
  for (int k = 0; k < np; ++k) {
    dfdw.middleCols(6 * k, 6) = j.block(0, nx + input_offset_[k], nx, 6);
    dydx.middleRows(12 * k, 12) = j.block(nx + output_offset_[k], 0, 12, nx);
    for (int l = 0; l < np; ++l) {
      dydw.block(12 * k, 6 * l, 12, 6) = j.block(nx + output_offset_[k], nx + input_offset_[l], 12, 6);
    }
  }
  // The declared pattern's entries, zeros included (LocalJacobian).
  const LocalPattern& lp = pattern();
  const Eigen::MatrixXd dfdx = j.topLeftCorner(nx, nx);
  return {on_pattern(lp.dfdx, &dfdx), on_pattern(lp.dfdw, &dfdw), on_pattern(lp.dydx, &dydx),
          on_pattern(lp.dydw, &dydw)};
}

void ModelSubsystem::cs_initialize(double t0, const Eigen::VectorXd& x0) {
  cs_t_ = t0;
  cs_x_ = x0;
  cs_u_ = Eigen::VectorXd::Zero(u_.size());
  cs_du_ = cs_u_;
  cs_ready_ = true;
  saved_ = false;
}

void ModelSubsystem::cs_set_port_wrench(int port, const Vector6d& w) {
  cs_u_.segment<6>(input_offset_.at(port)) = w;
}

void ModelSubsystem::cs_set_port_wrench_rate(int port, const Vector6d& rate) {
  cs_du_.segment<6>(input_offset_.at(port)) = rate;
}

void ModelSubsystem::cs_do_step(double t, double h) {
  if (!cs_ready_) throw std::runtime_error("subsystem '" + name_ + "': cs_do_step before cs_initialize");
  if (std::abs(t - cs_t_) > 1e-9 * std::max(1.0, std::abs(t))) {
    throw std::runtime_error("subsystem '" + name_ + "': step from t = " + std::to_string(t) +
                             " s but the stepper is at " + std::to_string(cs_t_) + " s");
  }
  if (!model_->advance_exact_at(t, h, cs_u_, cs_du_, cs_x_)) {
    // Classical RK4 (inputs u + du (t - t_step)), sub-steps of at most max_substep_.
    const int n = std::max(1, static_cast<int>(std::ceil(h / max_substep_ - 1e-9)));
    const double dt = h / n;
    Eigen::VectorXd k1(cs_x_.size()), k2(cs_x_.size()), k3(cs_x_.size()), k4(cs_x_.size());
    for (int i = 0; i < n; ++i) {
      const double ti = t + i * dt;
      const Eigen::VectorXd u0 = cs_u_ + cs_du_ * (i * dt), u1 = u0 + cs_du_ * (dt / 2),
                            u2 = u0 + cs_du_ * dt;
      model_->derivatives(ti, cs_x_, u0, k1);
      model_->derivatives(ti + dt / 2, cs_x_ + dt / 2 * k1, u1, k2);
      model_->derivatives(ti + dt / 2, cs_x_ + dt / 2 * k2, u1, k3);
      model_->derivatives(ti + dt, cs_x_ + dt * k3, u2, k4);
      cs_x_ += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  cs_t_ = t + h;
  cs_u_ += cs_du_ * h;  // as an FMU: the rates apply to one step
  cs_du_.setZero();
}

Vector6d ModelSubsystem::cs_port_motion(int port) {
  return outputs_at(cs_x_, cs_u_).segment<6>(output_offset_.at(port) + kMotion);
}

Vector6d ModelSubsystem::cs_port_velocity(int port) {
  return outputs_at(cs_x_, cs_u_).segment<6>(output_offset_.at(port) + kVelocity);
}

void ModelSubsystem::cs_save_state() {
  saved_x_ = cs_x_;
  saved_u_ = cs_u_;
  saved_du_ = cs_du_;
  saved_t_ = cs_t_;
  saved_ = true;
}

void ModelSubsystem::cs_restore_state() {
  if (!saved_) throw std::runtime_error("subsystem '" + name_ + "': no saved state to restore");
  cs_x_ = saved_x_;
  cs_u_ = saved_u_;
  cs_du_ = saved_du_;
  cs_t_ = saved_t_;
}

}  // namespace mowersim::coupling
