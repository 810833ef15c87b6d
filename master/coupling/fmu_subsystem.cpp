#include "master/coupling/fmu_subsystem.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace mowersim::coupling {

namespace {
const char* kOutputs[12] = {"x", "y", "z", "rx", "ry", "rz", "vx", "vy", "vz", "wx", "wy", "wz"};
const char* kInputs[6] = {"fx", "fy", "fz", "mx", "my", "mz"};

Vector6d to6(const std::vector<double>& v, int offset) {
  Vector6d r;
  for (int i = 0; i < 6; ++i) r[i] = v[offset + i];
  return r;
}

// Groups of structurally independent columns (Curtis, Powell and Reid, "On the estimation of
// sparse Jacobian matrices", IMA J. Appl. Math. 13, 1974): no two columns of a group have a
// non-zero in the same row, so one directional derivative along the sum of their unit seeds
// returns each column's entries in its own rows. Greedy in column order: a column joins the first
// group that has none of its rows yet. column_rows[c] lists the rows (< num_rows) of column c;
// columns without rows are in no group (their entries are zero).
std::vector<std::vector<int>> independent_column_groups(
    const std::vector<std::vector<int>>& column_rows, int num_rows) {
  std::vector<std::vector<int>> groups;
  std::vector<std::vector<char>> taken;  // per group: rows already covered by its columns
  for (std::size_t c = 0; c < column_rows.size(); ++c) {
    const std::vector<int>& rows = column_rows[c];
    if (rows.empty()) continue;
    std::size_t g = 0;
    for (; g < groups.size(); ++g) {
      if (std::none_of(rows.begin(), rows.end(), [&](int r) { return taken[g][r] != 0; })) break;
    }
    if (g == groups.size()) {
      groups.emplace_back();
      taken.emplace_back(num_rows, 0);
    }
    groups[g].push_back(static_cast<int>(c));
    for (int r : rows) taken[g][r] = 1;
  }
  return groups;
}
}  // namespace

FmuSubsystem::FmuSubsystem(const system::ComponentSpec& spec, bool gravity,
                           FmuSubsystemOptions options)
    : name_(spec.name), spec_(spec), gravity_(gravity), options_(options) {
  fmu_ = import::shared_fmu(spec.fmu);  // one load per FMU file, one instance per component
  const import::ModelDescription& md = fmu_->description();
  if (md.me_identifier.empty() || md.cs_identifier.empty()) {
    throw std::runtime_error("component '" + name_ + "': " + spec.fmu.string() +
                             " must provide both ModelExchange and CoSimulation");
  }
  if (!md.provides_directional_derivative || !md.can_get_and_set_fmu_state) {
    throw std::runtime_error("component '" + name_ + "': " + spec.fmu.string() +
                             " must provide directional derivatives and FMU state get/set");
  }
  // States in <Derivatives> order.
  for (const auto& d : md.derivatives) {
    const auto& dv = md.variables[d.index - 1];
    derivative_vr_.push_back(dv.value_reference);
    const auto& sv = md.variables[dv.derivative_of - 1];
    state_vr_.push_back(sv.value_reference);
    state_names_.push_back(sv.name);
  }
  // Ports: calculated parameters "<p>.x0".
  for (const auto& v : md.variables) {
    const std::string& n = v.name;
    if (v.causality != "calculatedParameter" || n.size() < 4 ||
        n.compare(n.size() - 3, 3, ".x0") != 0) {
      continue;
    }
    const std::string p = n.substr(0, n.size() - 3);
    std::vector<fmi2ValueReference> out, in;
    try {
      for (const char* s : kOutputs) out.push_back(md.variable(p + "." + s).value_reference);
      for (const char* s : kInputs) in.push_back(md.variable(p + "." + s).value_reference);
    } catch (const std::out_of_range& e) {
      throw std::runtime_error("component '" + name_ + "': port '" + p +
                               "' lacks a port variable: " + e.what());
    }
    ports_.push_back(PortInfo{p, Eigen::Vector3d::Zero()});
    out_vr_.push_back(out);
    in_vr_.push_back(in);
    all_out_vr_.insert(all_out_vr_.end(), out.begin(), out.end());
  }
  me_ = std::make_unique<import::FmuInstance>(*fmu_, name_ + ".me", fmi2ModelExchange);
  me_->setup_experiment(0.0, options_.tolerance);
  me_->enter_initialization_mode();
  configure(*me_);
  me_->exit_initialization_mode();
  me_->enter_continuous_time_mode();
  for (std::size_t k = 0; k < ports_.size(); ++k) {
    const std::string& p = ports_[k].name;
    ports_[k].position = {me_->get_real(p + ".x0"), me_->get_real(p + ".y0"),
                          me_->get_real(p + ".z0")};
  }
  const auto x0 = me_->get_reals(state_vr_);
  x_start_ = Eigen::Map<const Eigen::VectorXd>(x0.data(), x0.size());

  // Pattern from <ModelStructure>: 1-based variable index -> column of [x; w].
  const int nx = num_states(), np = static_cast<int>(ports_.size());
  std::map<int, std::pair<bool, int>> known;  // index -> (is state, column)
  std::map<fmi2ValueReference, int> vr_index;
  for (std::size_t i = 0; i < md.variables.size(); ++i) {
    vr_index[md.variables[i].value_reference] = static_cast<int>(i) + 1;
  }
  for (int s = 0; s < nx; ++s) known[vr_index.at(state_vr_[s])] = {true, s};
  for (int k = 0; k < np; ++k) {
    for (int i = 0; i < 6; ++i) known[vr_index.at(in_vr_[k][i])] = {false, 6 * k + i};
  }
  pattern_.dfdx = BoolMatrix::Constant(nx, nx, false);
  pattern_.dfdw = BoolMatrix::Constant(nx, 6 * np, false);
  pattern_.dydx = BoolMatrix::Constant(12 * np, nx, false);
  pattern_.dydw = BoolMatrix::Constant(12 * np, 6 * np, false);
  auto fill = [&](const import::Unknown& u, BoolMatrix& fx, BoolMatrix& fw, int row) {
    if (!u.has_dependencies) {  // depends on every known (FMI 2.0 section 2.2.8)
      fx.row(row) = true;
      fw.row(row) = true;
      return;
    }
    for (int d : u.dependencies) {
      const auto it = known.find(d);
      if (it == known.end()) continue;  // a parameter or an input not on a port
      if (it->second.first) fx(row, it->second.second) = true;
      else fw(row, it->second.second) = true;
    }
  };
  std::map<int, int> derivative_row, output_row;
  for (int s = 0; s < nx; ++s) derivative_row[vr_index.at(derivative_vr_[s])] = s;
  for (std::size_t r = 0; r < all_out_vr_.size(); ++r) {
    output_row[vr_index.at(all_out_vr_[r])] = static_cast<int>(r);
  }
  for (const auto& u : md.derivatives) fill(u, pattern_.dfdx, pattern_.dfdw, derivative_row.at(u.index));
  for (const auto& u : md.outputs) {
    const auto it = output_row.find(u.index);
    if (it != output_row.end()) fill(u, pattern_.dydx, pattern_.dydw, it->second);
  }

  // Directional derivatives: unknowns [x'; y], knowns [x; w]; the rows each known may touch.
  unknown_vr_ = derivative_vr_;
  unknown_vr_.insert(unknown_vr_.end(), all_out_vr_.begin(), all_out_vr_.end());
  known_vr_ = state_vr_;
  for (const auto& in : in_vr_) known_vr_.insert(known_vr_.end(), in.begin(), in.end());
  const int ny = 12 * np, rows = nx + ny;
  column_rows_.assign(known_vr_.size(), {});
  for (int c = 0; c < static_cast<int>(known_vr_.size()); ++c) {
    const bool state = c < nx;
    const int k = state ? c : c - nx;
    const BoolMatrix& f = state ? pattern_.dfdx : pattern_.dfdw;
    const BoolMatrix& y = state ? pattern_.dydx : pattern_.dydw;
    std::vector<int> touched;
    for (int r = 0; r < nx; ++r) {
      if (f(r, k)) touched.push_back(r);
    }
    for (int r = 0; r < ny; ++r) {
      if (y(r, k)) touched.push_back(nx + r);
    }
    if (!options_.group_columns && !touched.empty()) {
      // The reference: every row of the column, as the FMU returns it.
      touched.resize(rows);
      for (int r = 0; r < rows; ++r) touched[r] = r;
    }
    column_rows_[c] = std::move(touched);
  }
  if (options_.group_columns) {
    column_groups_ = independent_column_groups(column_rows_, rows);
  } else {
    for (int c = 0; c < static_cast<int>(known_vr_.size()); ++c) {
      if (!column_rows_[c].empty()) column_groups_.push_back({c});
    }
  }
}

FmuSubsystem::~FmuSubsystem() {
  if (saved_ && cs_) {
    try {
      cs_->free_state(saved_);
    } catch (...) {
      // Nothing to do in a destructor; the instance is freed next.
    }
  }
}

void FmuSubsystem::configure(import::FmuInstance& f) {
  if (fmu_->description().by_name.count("gravity")) f.set_boolean("gravity", gravity_);
  for (const auto& p : spec_.parameters) {
    switch (p.kind) {
      case system::ParameterValue::Kind::real: f.set_real(p.name, p.real); break;
      case system::ParameterValue::Kind::boolean: f.set_boolean(p.name, p.boolean); break;
      case system::ParameterValue::Kind::string: f.set_string(p.name, p.string); break;
    }
  }
}

void FmuSubsystem::set_time(double t) { me_->set_time(t); }

void FmuSubsystem::set_states(const Eigen::VectorXd& x) {
  if (x.size() != num_states()) {
    throw std::runtime_error("component '" + name_ + "': " + std::to_string(x.size()) +
                             " states given, " + std::to_string(num_states()) + " expected");
  }
  me_->set_states(std::vector<double>(x.data(), x.data() + x.size()));
}

Eigen::VectorXd FmuSubsystem::states() const {
  const auto x = me_->states();
  return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
}

void FmuSubsystem::set_port_wrench(int port, const Vector6d& w) {
  me_->set_reals(in_vr_.at(port), std::vector<double>(w.data(), w.data() + 6));
}

Eigen::VectorXd FmuSubsystem::event_indicators() {
  const auto z = me_->event_indicators();
  return Eigen::Map<const Eigen::VectorXd>(z.data(), z.size());
}

void FmuSubsystem::handle_event() {
  me_->enter_event_mode();
  me_->enter_continuous_time_mode();
}

Eigen::VectorXd FmuSubsystem::derivatives() {
  const auto d = me_->derivatives();
  return Eigen::Map<const Eigen::VectorXd>(d.data(), d.size());
}

Vector6d FmuSubsystem::port_motion(int port) { return to6(me_->get_reals(out_vr_.at(port)), 0); }

Vector6d FmuSubsystem::port_velocity(int port) {
  return to6(me_->get_reals(out_vr_.at(port)), 6);
}

LocalJacobian FmuSubsystem::jacobian() {
  // d[x'; y]/d[x; w] (FMI 2.0 section 3.2.2, fmi2GetDirectionalDerivative): one call per column
  // group, seed 1 on each of its knowns; each column takes the entries of its own rows (no other
  // column of the group has a non-zero there). Entries outside the declared pattern stay zero.
  const int nx = num_states(), np = static_cast<int>(ports_.size());
  std::vector<Eigen::Triplet<double>> fx, fw, yx, yw;
  std::vector<fmi2ValueReference> known;
  std::vector<double> seed;
  for (const auto& group : column_groups_) {
    known.clear();
    for (int c : group) known.push_back(known_vr_[c]);
    seed.assign(group.size(), 1.0);
    const auto d = me_->directional_derivative(unknown_vr_, known, seed);
    for (int c : group) {
      for (int r : column_rows_[c]) {
        if (c < nx) {
          (r < nx ? fx : yx).emplace_back(r < nx ? r : r - nx, c, d[r]);
        } else {
          (r < nx ? fw : yw).emplace_back(r < nx ? r : r - nx, c - nx, d[r]);
        }
      }
    }
  }
  const auto block = [](const std::vector<Eigen::Triplet<double>>& t, int rows, int cols) {
    Eigen::SparseMatrix<double> m(rows, cols);
    m.setFromTriplets(t.begin(), t.end());
    return m;
  };
  return {block(fx, nx, nx), block(fw, nx, 6 * np), block(yx, 12 * np, nx), block(yw, 12 * np, 6 * np)};
}

void FmuSubsystem::cs_initialize(double t0, const Eigen::VectorXd& x0) {
  if (saved_ && cs_) cs_->free_state(saved_);
  saved_ = nullptr;
  cs_ = std::make_unique<import::FmuInstance>(*fmu_, name_ + ".cs", fmi2CoSimulation);
  cs_->setup_experiment(t0, options_.tolerance);
  cs_->enter_initialization_mode();
  configure(*cs_);
  cs_->set_reals(state_vr_, std::vector<double>(x0.data(), x0.data() + x0.size()));
  cs_->exit_initialization_mode();
}

void FmuSubsystem::cs_set_port_wrench(int port, const Vector6d& w) {
  cs_->set_reals(in_vr_.at(port), std::vector<double>(w.data(), w.data() + 6));
}

void FmuSubsystem::cs_set_port_wrench_rate(int port, const Vector6d& rate) {
  cs_->set_real_input_derivatives(in_vr_.at(port), std::vector<double>(rate.data(), rate.data() + 6));
}

void FmuSubsystem::cs_do_step(double t, double h) { cs_->do_step(t, h); }

Vector6d FmuSubsystem::cs_port_motion(int port) {
  return to6(cs_->get_reals(out_vr_.at(port)), 0);
}

Vector6d FmuSubsystem::cs_port_velocity(int port) {
  return to6(cs_->get_reals(out_vr_.at(port)), 6);
}

Eigen::VectorXd FmuSubsystem::cs_states() {
  const auto x = cs_->get_reals(state_vr_);
  return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
}

void FmuSubsystem::cs_save_state() {
  if (!cs_) throw std::runtime_error("component '" + name_ + "': cs_save_state before cs_initialize");
  if (saved_) cs_->free_state(saved_);
  saved_ = nullptr;
  saved_ = cs_->get_state();
}

void FmuSubsystem::cs_restore_state() {
  if (!saved_) throw std::runtime_error("component '" + name_ + "': no saved FMU state to restore");
  cs_->set_state(saved_);
}

fmi2ValueReference FmuSubsystem::real_reference(const std::string& variable) const {
  const import::ModelDescription& md = fmu_->description();
  const auto it = md.by_name.find(variable);
  if (it == md.by_name.end() || md.variables[it->second].type != import::VariableType::real) {
    throw std::runtime_error("component '" + name_ + "' (" + spec_.fmu.filename().string() +
                             ") has no Real variable '" + variable + "'");
  }
  return md.variables[it->second].value_reference;
}

double FmuSubsystem::real_variable(const std::string& variable) {
  return me_->get_reals({real_reference(variable)}).front();
}

double FmuSubsystem::cs_real_variable(const std::string& variable) {
  if (!cs_) {
    throw std::runtime_error("component '" + name_ + "': cs_real_variable('" + variable +
                             "') before cs_initialize");
  }
  return cs_->get_reals({real_reference(variable)}).front();
}

}  // namespace mowersim::coupling
