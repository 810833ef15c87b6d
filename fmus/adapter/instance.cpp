#include "fmus/adapter/instance.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "fmus/adapter/binding.hpp"

namespace mowersim::fmu {

using core::Causality;
using core::Role;
using core::Type;
using core::Variability;
using core::Variable;

namespace {
constexpr unsigned kAnyState = kInstantiated | kInitializationMode | kEventMode |
                               kContinuousTimeMode | kStepComplete | kTerminated | kError;
constexpr const char* kCatError = "logStatusError";
constexpr const char* kCatWarning = "logStatusWarning";
constexpr const char* kCatEvents = "logEvents";

std::string state_name(unsigned s) {
  switch (s) {
    case kInstantiated: return "Instantiated";
    case kInitializationMode: return "InitializationMode";
    case kEventMode: return "EventMode";
    case kContinuousTimeMode: return "ContinuousTimeMode";
    case kStepComplete: return "StepComplete";
    case kTerminated: return "Terminated";
    case kError: return "Error";
  }
  return "unknown";
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

const char* type_name(Type t) {
  switch (t) {
    case Type::real: return "Real";
    case Type::boolean: return "Boolean";
    case Type::string: return "String";
  }
  return "?";
}
}  // namespace

struct Instance::Snapshot {
  unsigned state = 0;
  double time = 0.0;
  Eigen::VectorXd x, u, du, event_signs;
  std::vector<double> reals;
  std::vector<char> bools;
  std::vector<std::string> strings;
};

Instance::Instance(std::string name, fmi2Type type, std::string resource_dir,
                   const fmi2CallbackFunctions& callbacks, bool logging_on)
    : name_(std::move(name)),
      type_(type),
      resource_dir_(std::move(resource_dir)),
      callbacks_(callbacks),
      logging_on_(logging_on),
      log_events_(logging_on),
      log_warnings_(logging_on) {
  model_ = kBinding.create(core::ModelContext{resource_dir_});
  model_->declare(table_);
  x_ = Eigen::VectorXd::Zero(table_.num_states());
  u_ = Eigen::VectorXd::Zero(table_.num_inputs());
  du_ = u_;
  y_ = Eigen::VectorXd::Zero(table_.num_outputs());
  dx_ = Eigen::VectorXd::Zero(table_.num_states());
  z_ = Eigen::VectorXd::Zero(model_->num_event_indicators());
  event_signs_ = z_;
  for (const Variable& v : table_.variables()) {
    if (v.causality != Causality::parameter) continue;
    if (v.type == Type::real) default_reals_.push_back(v.start);
    if (v.type == Type::boolean) default_bools_.push_back(v.boolean_start);
    if (v.type == Type::string) default_strings_.push_back(v.string_start);
  }
}

Instance::~Instance() {
  for (Snapshot* s : snapshots_) delete s;
}

void Instance::log(fmi2Status status, const char* category, const std::string& message) const {
  if (status >= fmi2Error) last_error_ = message;
  bool enabled = status >= fmi2Error;
  if (!enabled && logging_on_) {
    enabled = (category == kCatEvents && log_events_) || (category == kCatWarning && log_warnings_);
  }
  if (!enabled || callbacks_.logger == nullptr) return;
  // The logger treats the message as a printf format: keep '%' literal.
  std::string text;
  for (char c : message) {
    text += c;
    if (c == '%') text += '%';
  }
  callbacks_.logger(callbacks_.componentEnvironment, name_.c_str(), status, category,
                    text.c_str());
}

fmi2Status Instance::fail(const std::string& message) {
  log(fmi2Error, kCatError, message);
  state_ = kError;
  return fmi2Error;
}

bool Instance::allowed(unsigned mask, const char* function) {
  if (state_ & mask) return true;
  fail(std::string(function) + " is not allowed in state " + state_name(state_));
  return false;
}

fmi2Status Instance::check_pointer(const void* p, const char* what, const char* function) {
  if (p != nullptr) return fmi2OK;
  return fail(std::string(function) + ": argument '" + what + "' is NULL");
}

const Variable* Instance::variable(fmi2ValueReference vr, const char* function) {
  const auto& vars = table_.variables();
  if (vr >= vars.size()) {
    fail(std::string(function) + ": unknown value reference " + std::to_string(vr) +
         " (this FMU has " + std::to_string(vars.size()) + " variables)");
    return nullptr;
  }
  return &vars[vr];
}

bool Instance::ensure_setup(const char* function) {
  if (setup_done_) return true;
  try {
    model_->setup(core::ModelContext{resource_dir_});
  } catch (const core::InvalidParameter& e) {
    fail(std::string(function) + ": invalid parameter: " + e.what());
    return false;
  } catch (const std::exception& e) {
    fail(std::string(function) + ": model setup failed: " + e.what());
    return false;
  }
  setup_done_ = true;
  outputs_valid_ = derivatives_valid_ = jacobian_valid_ = false;
  stepper_.reset();
  return true;
}

void Instance::compute_outputs() {
  if (outputs_valid_) return;
  model_->outputs(time_, x_, u_, y_);
  outputs_valid_ = true;
}

void Instance::compute_derivatives() {
  if (derivatives_valid_) return;
  model_->derivatives(time_, x_, u_, dx_);
  derivatives_valid_ = true;
}

void Instance::record_event_signs() {
  if (z_.size() == 0) return;
  model_->event_indicators(time_, x_, u_, z_);
  event_signs_ = z_.cwiseSign();
}

void Instance::log_event_crossings() {
  if (z_.size() == 0) return;
  model_->event_indicators(time_, x_, u_, z_);
  for (int i = 0; i < z_.size(); ++i) {
    const double s = z_[i] > 0 ? 1.0 : (z_[i] < 0 ? -1.0 : 0.0);
    if (s != event_signs_[i] && s != 0.0) {
      log(fmi2OK, kCatEvents, model_->event_name(i, s > 0) + " at t = " + fmt(time_) + " s");
    }
  }
  event_signs_ = z_.cwiseSign();
}

fmi2Status Instance::set_debug_logging(bool on, size_t n, const fmi2String categories[]) {
  if (!allowed(kAnyState, "fmi2SetDebugLogging")) return fmi2Error;
  if (n > 0 && categories == nullptr) return check_pointer(categories, "categories", "fmi2SetDebugLogging");
  logging_on_ = on;
  if (n == 0) {
    log_events_ = log_warnings_ = on;
    return fmi2OK;
  }
  for (size_t i = 0; i < n; ++i) {
    const std::string c = categories[i] ? categories[i] : "";
    if (c == kCatEvents) {
      log_events_ = on;
    } else if (c == kCatWarning) {
      log_warnings_ = on;
    } else if (c != kCatError) {
      return fail("fmi2SetDebugLogging: unknown log category '" + c +
                  "' (known: logEvents, logStatusWarning, logStatusError)");
    }
  }
  if (on) logging_on_ = true;
  return fmi2OK;
}

fmi2Status Instance::setup_experiment(bool tolerance_defined, double tolerance, double start) {
  if (!allowed(kInstantiated, "fmi2SetupExperiment")) return fmi2Error;
  if (!std::isfinite(start)) return fail("fmi2SetupExperiment: start time " + fmt(start) + " is not finite");
  if (tolerance_defined) {
    if (!std::isfinite(tolerance) || tolerance <= 0.0) {
      return fail("fmi2SetupExperiment: tolerance " + fmt(tolerance) + " must be positive");
    }
    tolerance_ = tolerance;
  }
  time_ = start;
  return fmi2OK;
}

fmi2Status Instance::enter_initialization_mode() {
  if (!allowed(kInstantiated, "fmi2EnterInitializationMode")) return fmi2Error;
  state_ = kInitializationMode;
  return fmi2OK;
}

fmi2Status Instance::exit_initialization_mode() {
  if (!allowed(kInitializationMode, "fmi2ExitInitializationMode")) return fmi2Error;
  if (!ensure_setup("fmi2ExitInitializationMode")) return fmi2Error;
  record_event_signs();
  state_ = is_me() ? kEventMode : kStepComplete;
  return fmi2OK;
}

fmi2Status Instance::terminate() {
  const unsigned mask = is_me() ? (kEventMode | kContinuousTimeMode) : kStepComplete;
  if (!allowed(mask, "fmi2Terminate")) return fmi2Error;
  state_ = kTerminated;
  return fmi2OK;
}

fmi2Status Instance::reset() {
  if (!allowed(kAnyState, "fmi2Reset")) return fmi2Error;
  std::size_t ir = 0, ib = 0, is = 0;
  for (const Variable& v : table_.variables()) {
    if (v.causality != Causality::parameter) continue;
    if (v.type == Type::real) *v.real = default_reals_[ir++];
    if (v.type == Type::boolean) *v.boolean = default_bools_[ib++];
    if (v.type == Type::string) *v.string = default_strings_[is++];
  }
  x_.setZero();
  u_.setZero();
  du_.setZero();
  time_ = 0.0;
  tolerance_ = 1e-8;
  setup_done_ = false;
  outputs_valid_ = derivatives_valid_ = jacobian_valid_ = false;
  stepper_.reset();
  state_ = kInstantiated;
  return fmi2OK;
}

// ---- values ---------------------------------------------------------------------------------

fmi2Status Instance::get_real(const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
  const unsigned mask = kInitializationMode | kEventMode | kContinuousTimeMode | kStepComplete |
                        kTerminated | kError;
  if (!allowed(mask, "fmi2GetReal")) return fmi2Error;
  if (n == 0) return fmi2OK;
  if (check_pointer(vr, "vr", "fmi2GetReal") != fmi2OK) return fmi2Error;
  if (check_pointer(value, "value", "fmi2GetReal") != fmi2OK) return fmi2Error;
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = variable(vr[i], "fmi2GetReal");
    if (!v) return fmi2Error;
    if (v->type != Type::real) {
      return fail("fmi2GetReal: value reference " + std::to_string(vr[i]) + " is '" + v->name +
                  "' of type " + type_name(v->type));
    }
    const bool needs_model = v->causality == Causality::calculated_parameter ||
                             v->role == Role::output || v->role == Role::derivative;
    if (needs_model && !ensure_setup("fmi2GetReal")) return fmi2Error;
    switch (v->role) {
      case Role::parameter: value[i] = *v->real; break;
      case Role::state: value[i] = x_[v->index]; break;
      case Role::input: value[i] = u_[v->index]; break;
      case Role::derivative:
        compute_derivatives();
        value[i] = dx_[v->index];
        break;
      case Role::output:
        compute_outputs();
        value[i] = y_[v->index];
        break;
    }
  }
  return fmi2OK;
}

fmi2Status Instance::get_integer(const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
  const unsigned mask = kInitializationMode | kEventMode | kContinuousTimeMode | kStepComplete |
                        kTerminated | kError;
  if (!allowed(mask, "fmi2GetInteger")) return fmi2Error;
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = variable(vr[i], "fmi2GetInteger");
    if (!v) return fmi2Error;
    return fail("fmi2GetInteger: value reference " + std::to_string(vr[i]) + " is '" + v->name +
                "' of type " + type_name(v->type) + "; this FMU has no Integer variables");
  }
  return fmi2OK;
}

fmi2Status Instance::get_boolean(const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
  const unsigned mask = kInitializationMode | kEventMode | kContinuousTimeMode | kStepComplete |
                        kTerminated | kError;
  if (!allowed(mask, "fmi2GetBoolean")) return fmi2Error;
  if (n > 0 && (check_pointer(vr, "vr", "fmi2GetBoolean") != fmi2OK ||
                check_pointer(value, "value", "fmi2GetBoolean") != fmi2OK))
    return fmi2Error;
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = variable(vr[i], "fmi2GetBoolean");
    if (!v) return fmi2Error;
    if (v->type != Type::boolean) {
      return fail("fmi2GetBoolean: value reference " + std::to_string(vr[i]) + " is '" + v->name +
                  "' of type " + type_name(v->type));
    }
    value[i] = *v->boolean ? fmi2True : fmi2False;
  }
  return fmi2OK;
}

fmi2Status Instance::get_string(const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
  const unsigned mask = kInitializationMode | kEventMode | kContinuousTimeMode | kStepComplete |
                        kTerminated | kError;
  if (!allowed(mask, "fmi2GetString")) return fmi2Error;
  if (n > 0 && (check_pointer(vr, "vr", "fmi2GetString") != fmi2OK ||
                check_pointer(value, "value", "fmi2GetString") != fmi2OK))
    return fmi2Error;
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = variable(vr[i], "fmi2GetString");
    if (!v) return fmi2Error;
    if (v->type != Type::string) {
      return fail("fmi2GetString: value reference " + std::to_string(vr[i]) + " is '" + v->name +
                  "' of type " + type_name(v->type));
    }
    value[i] = v->string->c_str();
  }
  return fmi2OK;
}

namespace {
// Whether a variable may be set in the given state (FMI 2.0 section 2.2.7, the "causality x
// variability x initial" rules, restricted to the kinds of variables mowersim declares).
std::string settable(const Variable& v, unsigned state, bool me) {
  if (v.causality == Causality::calculated_parameter || v.role == Role::output ||
      v.role == Role::derivative) {
    return "'" + v.name + "' is " +
           (v.role == Role::output ? "an output" : v.role == Role::derivative
                                                        ? "a state derivative"
                                                        : "a calculated parameter") +
           " and cannot be set";
  }
  const bool before_end_of_init = state & (kInstantiated | kInitializationMode);
  if (v.role == Role::state && !before_end_of_init) {
    return "state '" + v.name +
           "' can be set only before initialization ends (then use fmi2SetContinuousStates)";
  }
  if (v.causality == Causality::parameter && !before_end_of_init) {
    if (v.variability == Variability::fixed) {
      return "parameter '" + v.name + "' is fixed and cannot be changed after initialization";
    }
    if (!(state & (me ? kEventMode : kStepComplete))) {
      return "tunable parameter '" + v.name + "' can be changed only in " +
             (me ? "event mode" : "step complete state");
    }
  }
  return {};
}
}  // namespace

fmi2Status Instance::set_real(const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
  const unsigned mask = kInstantiated | kInitializationMode | kEventMode | kContinuousTimeMode |
                        kStepComplete;
  if (!allowed(mask, "fmi2SetReal")) return fmi2Error;
  if (n == 0) return fmi2OK;
  if (check_pointer(vr, "vr", "fmi2SetReal") != fmi2OK) return fmi2Error;
  if (check_pointer(value, "value", "fmi2SetReal") != fmi2OK) return fmi2Error;
  // Check everything first: a refused call changes nothing.
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = variable(vr[i], "fmi2SetReal");
    if (!v) return fmi2Error;
    if (v->type != Type::real) {
      return fail("fmi2SetReal: value reference " + std::to_string(vr[i]) + " is '" + v->name +
                  "' of type " + type_name(v->type));
    }
    const std::string why = settable(*v, state_, is_me());
    if (!why.empty()) return fail("fmi2SetReal: " + why);
    if (!std::isfinite(value[i])) {
      return fail("fmi2SetReal: value " + fmt(value[i]) + " for '" + v->name + "' is not finite");
    }
    if (v->causality == Causality::parameter && (value[i] < v->min || value[i] > v->max)) {
      return fail("fmi2SetReal: value " + fmt(value[i]) + " for '" + v->name +
                  "' is outside its range [" + fmt(v->min) + ", " + fmt(v->max) + "]");
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = table_.variables()[vr[i]];
    switch (v.role) {
      case Role::parameter:
        if (*v.real != value[i]) setup_done_ = false;
        *v.real = value[i];
        break;
      case Role::state: x_[v.index] = value[i]; break;
      case Role::input: u_[v.index] = value[i]; break;
      default: break;
    }
  }
  outputs_valid_ = derivatives_valid_ = false;
  if (!model_->linear()) jacobian_valid_ = false;
  return fmi2OK;
}

fmi2Status Instance::set_integer(const fmi2ValueReference vr[], size_t n, const fmi2Integer[]) {
  const unsigned mask = kInstantiated | kInitializationMode | kEventMode | kContinuousTimeMode |
                        kStepComplete;
  if (!allowed(mask, "fmi2SetInteger")) return fmi2Error;
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = variable(vr[i], "fmi2SetInteger");
    if (!v) return fmi2Error;
    return fail("fmi2SetInteger: value reference " + std::to_string(vr[i]) + " is '" + v->name +
                "' of type " + type_name(v->type) + "; this FMU has no Integer variables");
  }
  return fmi2OK;
}

fmi2Status Instance::set_boolean(const fmi2ValueReference vr[], size_t n,
                                 const fmi2Boolean value[]) {
  const unsigned mask = kInstantiated | kInitializationMode | kEventMode | kContinuousTimeMode |
                        kStepComplete;
  if (!allowed(mask, "fmi2SetBoolean")) return fmi2Error;
  if (n > 0 && (check_pointer(vr, "vr", "fmi2SetBoolean") != fmi2OK ||
                check_pointer(value, "value", "fmi2SetBoolean") != fmi2OK))
    return fmi2Error;
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = variable(vr[i], "fmi2SetBoolean");
    if (!v) return fmi2Error;
    if (v->type != Type::boolean) {
      return fail("fmi2SetBoolean: value reference " + std::to_string(vr[i]) + " is '" + v->name +
                  "' of type " + type_name(v->type));
    }
    const std::string why = settable(*v, state_, is_me());
    if (!why.empty()) return fail("fmi2SetBoolean: " + why);
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = table_.variables()[vr[i]];
    const bool b = value[i] != fmi2False;
    if (*v.boolean != b) setup_done_ = false;
    *v.boolean = b;
  }
  outputs_valid_ = derivatives_valid_ = false;
  return fmi2OK;
}

fmi2Status Instance::set_string(const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
  const unsigned mask = kInstantiated | kInitializationMode | kEventMode | kContinuousTimeMode |
                        kStepComplete;
  if (!allowed(mask, "fmi2SetString")) return fmi2Error;
  if (n > 0 && (check_pointer(vr, "vr", "fmi2SetString") != fmi2OK ||
                check_pointer(value, "value", "fmi2SetString") != fmi2OK))
    return fmi2Error;
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = variable(vr[i], "fmi2SetString");
    if (!v) return fmi2Error;
    if (v->type != Type::string) {
      return fail("fmi2SetString: value reference " + std::to_string(vr[i]) + " is '" + v->name +
                  "' of type " + type_name(v->type));
    }
    if (value[i] == nullptr) return fail("fmi2SetString: NULL string for '" + v->name + "'");
    const std::string why = settable(*v, state_, is_me());
    if (!why.empty()) return fail("fmi2SetString: " + why);
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = table_.variables()[vr[i]];
    if (*v.string != value[i]) setup_done_ = false;
    *v.string = value[i];
  }
  outputs_valid_ = derivatives_valid_ = false;
  return fmi2OK;
}

// ---- FMU state ------------------------------------------------------------------------------

void Instance::capture(Snapshot& s) const {
  s.state = state_;
  s.time = time_;
  s.x = x_;
  s.u = u_;
  s.du = du_;
  s.event_signs = event_signs_;
  s.reals.clear();
  s.bools.clear();
  s.strings.clear();
  for (const Variable& v : table_.variables()) {
    if (v.causality != Causality::parameter) continue;
    if (v.type == Type::real) s.reals.push_back(*v.real);
    if (v.type == Type::boolean) s.bools.push_back(*v.boolean ? 1 : 0);
    if (v.type == Type::string) s.strings.push_back(*v.string);
  }
}

void Instance::restore(const Snapshot& s) {
  std::size_t ir = 0, ib = 0, is = 0;
  for (const Variable& v : table_.variables()) {
    if (v.causality != Causality::parameter) continue;
    if (v.type == Type::real) {
      if (*v.real != s.reals[ir]) setup_done_ = false;
      *v.real = s.reals[ir++];
    }
    if (v.type == Type::boolean) {
      if (*v.boolean != (s.bools[ib] != 0)) setup_done_ = false;
      *v.boolean = s.bools[ib++] != 0;
    }
    if (v.type == Type::string) {
      if (*v.string != s.strings[is]) setup_done_ = false;
      *v.string = s.strings[is++];
    }
  }
  state_ = s.state;
  time_ = s.time;
  x_ = s.x;
  u_ = s.u;
  du_ = s.du;
  event_signs_ = s.event_signs;
  outputs_valid_ = derivatives_valid_ = false;
  if (!setup_done_) jacobian_valid_ = false;
  if (!model_->linear()) jacobian_valid_ = false;
  if (state_ & ~(kInstantiated | kInitializationMode)) ensure_setup("fmi2SetFMUstate");
}

fmi2Status Instance::get_fmu_state(fmi2FMUstate* state) {
  if (!allowed(kAnyState, "fmi2GetFMUstate")) return fmi2Error;
  if (check_pointer(state, "FMUstate", "fmi2GetFMUstate") != fmi2OK) return fmi2Error;
  Snapshot* s = nullptr;
  if (*state != nullptr && snapshots_.count(static_cast<Snapshot*>(*state))) {
    s = static_cast<Snapshot*>(*state);  // reuse the importer's earlier state (FMI 2.0 2.1.8)
  } else {
    s = new Snapshot;
    snapshots_.insert(s);
  }
  capture(*s);
  *state = s;
  return fmi2OK;
}

fmi2Status Instance::set_fmu_state(fmi2FMUstate state) {
  if (!allowed(kAnyState, "fmi2SetFMUstate")) return fmi2Error;
  auto* s = static_cast<Snapshot*>(state);
  if (!snapshots_.count(s)) return fail("fmi2SetFMUstate: unknown FMU state (not made by this instance)");
  restore(*s);
  return state_ == kError ? fmi2Error : fmi2OK;
}

fmi2Status Instance::free_fmu_state(fmi2FMUstate* state) {
  if (!allowed(kAnyState, "fmi2FreeFMUstate")) return fmi2Error;
  if (state == nullptr || *state == nullptr) return fmi2OK;
  auto* s = static_cast<Snapshot*>(*state);
  if (!snapshots_.erase(s)) return fail("fmi2FreeFMUstate: unknown FMU state (not made by this instance)");
  delete s;
  *state = nullptr;
  return fmi2OK;
}

namespace {
constexpr char kMagic[4] = {'M', 'W', 'S', '2'};

class Writer {
 public:
  void bytes(const void* p, std::size_t n) {
    if (n == 0) return;  // an empty vector's data() may be null
    const auto* c = static_cast<const char*>(p);
    data.insert(data.end(), c, c + n);
  }
  void u64(std::uint64_t v) { bytes(&v, sizeof v); }
  void f64(double v) { bytes(&v, sizeof v); }
  void vec(const Eigen::VectorXd& v) {
    u64(v.size());
    bytes(v.data(), sizeof(double) * v.size());
  }
  std::vector<char> data;
};

class Reader {
 public:
  Reader(const char* p, std::size_t n) : p_(p), n_(n) {}
  void bytes(void* out, std::size_t n) {
    if (n == 0) return;
    if (pos_ + n > n_) throw std::runtime_error("serialized FMU state is truncated");
    std::memcpy(out, p_ + pos_, n);
    pos_ += n;
  }
  std::uint64_t u64() {
    std::uint64_t v;
    bytes(&v, sizeof v);
    return v;
  }
  double f64() {
    double v;
    bytes(&v, sizeof v);
    return v;
  }
  Eigen::VectorXd vec(std::size_t expected, const char* what) {
    const std::uint64_t n = u64();
    if (n != expected) {
      throw std::runtime_error(std::string("serialized FMU state has ") + std::to_string(n) + " " +
                               what + ", this FMU has " + std::to_string(expected));
    }
    Eigen::VectorXd v(n);
    bytes(v.data(), sizeof(double) * n);
    return v;
  }
  bool done() const { return pos_ == n_; }

 private:
  const char* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
};

std::uint64_t guid_hash() {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char* c = kGuid; *c; ++c) h = (h ^ static_cast<unsigned char>(*c)) * 0x100000001b3ULL;
  return h;
}

std::vector<char> encode(const Instance&, const auto& s) {
  Writer w;
  w.bytes(kMagic, 4);
  w.u64(guid_hash());
  w.u64(s.state);
  w.f64(s.time);
  w.vec(s.x);
  w.vec(s.u);
  w.vec(s.du);
  w.vec(s.event_signs);
  w.u64(s.reals.size());
  for (double r : s.reals) w.f64(r);
  w.u64(s.bools.size());
  for (char b : s.bools) w.bytes(&b, 1);
  w.u64(s.strings.size());
  for (const std::string& str : s.strings) {
    w.u64(str.size());
    w.bytes(str.data(), str.size());
  }
  return w.data;
}
}  // namespace

fmi2Status Instance::serialized_size(fmi2FMUstate state, size_t* size) {
  if (!allowed(kAnyState, "fmi2SerializedFMUstateSize")) return fmi2Error;
  if (check_pointer(size, "size", "fmi2SerializedFMUstateSize") != fmi2OK) return fmi2Error;
  auto* s = static_cast<Snapshot*>(state);
  if (!snapshots_.count(s)) return fail("fmi2SerializedFMUstateSize: unknown FMU state");
  *size = encode(*this, *s).size();
  return fmi2OK;
}

fmi2Status Instance::serialize(fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
  if (!allowed(kAnyState, "fmi2SerializeFMUstate")) return fmi2Error;
  if (check_pointer(bytes, "serializedState", "fmi2SerializeFMUstate") != fmi2OK) return fmi2Error;
  auto* s = static_cast<Snapshot*>(state);
  if (!snapshots_.count(s)) return fail("fmi2SerializeFMUstate: unknown FMU state");
  const std::vector<char> data = encode(*this, *s);
  if (size < data.size()) {
    return fail("fmi2SerializeFMUstate: buffer of " + std::to_string(size) + " bytes, " +
                std::to_string(data.size()) + " needed");
  }
  std::memcpy(bytes, data.data(), data.size());
  return fmi2OK;
}

fmi2Status Instance::deserialize(const fmi2Byte bytes[], size_t size, fmi2FMUstate* state) {
  if (!allowed(kAnyState, "fmi2DeSerializeFMUstate")) return fmi2Error;
  if (check_pointer(bytes, "serializedState", "fmi2DeSerializeFMUstate") != fmi2OK ||
      check_pointer(state, "FMUstate", "fmi2DeSerializeFMUstate") != fmi2OK)
    return fmi2Error;
  auto s = std::make_unique<Snapshot>();
  try {
    Reader r(bytes, size);
    char magic[4];
    r.bytes(magic, 4);
    if (std::memcmp(magic, kMagic, 4) != 0) throw std::runtime_error("not a mowersim FMU state");
    if (r.u64() != guid_hash()) throw std::runtime_error("FMU state of another FMU (GUID differs)");
    s->state = static_cast<unsigned>(r.u64());
    if (s->state == 0 || (s->state & ~kAnyState) || (s->state & (s->state - 1))) {
      throw std::runtime_error("invalid FMI state in serialized FMU state");
    }
    s->time = r.f64();
    s->x = r.vec(x_.size(), "states");
    s->u = r.vec(u_.size(), "inputs");
    s->du = r.vec(u_.size(), "input derivatives");
    s->event_signs = r.vec(z_.size(), "event indicators");
    const std::uint64_t nr = r.u64();
    if (nr != default_reals_.size()) throw std::runtime_error("wrong number of Real parameters");
    for (std::uint64_t i = 0; i < nr; ++i) s->reals.push_back(r.f64());
    const std::uint64_t nb = r.u64();
    if (nb != default_bools_.size()) throw std::runtime_error("wrong number of Boolean parameters");
    for (std::uint64_t i = 0; i < nb; ++i) {
      char b;
      r.bytes(&b, 1);
      s->bools.push_back(b);
    }
    const std::uint64_t ns = r.u64();
    if (ns != default_strings_.size()) throw std::runtime_error("wrong number of String parameters");
    for (std::uint64_t i = 0; i < ns; ++i) {
      const std::uint64_t len = r.u64();
      if (len > size) throw std::runtime_error("serialized FMU state is truncated");
      std::string str(len, '\0');
      r.bytes(str.data(), len);
      s->strings.push_back(std::move(str));
    }
    if (!r.done()) throw std::runtime_error("serialized FMU state has trailing bytes");
  } catch (const std::exception& e) {
    return fail(std::string("fmi2DeSerializeFMUstate: ") + e.what());
  }
  auto* existing = static_cast<Snapshot*>(*state);
  if (existing != nullptr && snapshots_.count(existing)) {
    *existing = *s;
  } else {
    Snapshot* raw = s.release();
    snapshots_.insert(raw);
    *state = raw;
  }
  return fmi2OK;
}

// ---- directional derivatives ----------------------------------------------------------------

fmi2Status Instance::directional_derivative(const fmi2ValueReference unknown[], size_t n_unknown,
                                            const fmi2ValueReference known[], size_t n_known,
                                            const fmi2Real dv_known[], fmi2Real dv_unknown[]) {
  const char* fn = "fmi2GetDirectionalDerivative";
  const unsigned mask = kInitializationMode | kEventMode | kContinuousTimeMode | kStepComplete |
                        kTerminated | kError;
  if (!allowed(mask, fn)) return fmi2Error;
  if (n_unknown == 0) return fmi2OK;
  if (check_pointer(unknown, "vUnknown_ref", fn) != fmi2OK ||
      check_pointer(dv_unknown, "dvUnknown", fn) != fmi2OK)
    return fmi2Error;
  if (n_known > 0 && (check_pointer(known, "vKnown_ref", fn) != fmi2OK ||
                      check_pointer(dv_known, "dvKnown", fn) != fmi2OK))
    return fmi2Error;
  if (!ensure_setup(fn)) return fmi2Error;
  const int nx = table_.num_states();
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(nx + table_.num_inputs());
  for (size_t j = 0; j < n_known; ++j) {
    const Variable* v = variable(known[j], fn);
    if (!v) return fmi2Error;
    if (v->role != Role::state && v->role != Role::input) {
      return fail(std::string(fn) + ": known '" + v->name +
                  "' is neither a continuous state nor an input");
    }
    if (!std::isfinite(dv_known[j])) {
      return fail(std::string(fn) + ": seed " + fmt(dv_known[j]) + " for '" + v->name +
                  "' is not finite");
    }
    seed[v->role == Role::state ? v->index : nx + v->index] += dv_known[j];
  }
  std::vector<int> rows(n_unknown);
  for (size_t i = 0; i < n_unknown; ++i) {
    const Variable* v = variable(unknown[i], fn);
    if (!v) return fmi2Error;
    if (v->role != Role::derivative && v->role != Role::output) {
      return fail(std::string(fn) + ": unknown '" + v->name +
                  "' is neither a state derivative nor an output");
    }
    rows[i] = v->role == Role::derivative ? v->index : nx + v->index;
  }
  try {
    if (!jacobian_valid_) {
      jacobian_ = model_->jacobian(time_, x_, u_);
      jacobian_valid_ = model_->linear();
    }
  } catch (const std::exception& e) {
    return fail(std::string(fn) + ": " + e.what());
  }
  // Only the seeded columns are read: the master asks one column per call, and a row-wise
  // product would touch the whole Jacobian each time (the plate's is dense).
  Eigen::VectorXd column = Eigen::VectorXd::Zero(jacobian_.rows());
  for (Eigen::Index k = 0; k < seed.size(); ++k) {
    if (seed[k] == 0.0) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(jacobian_, k); it; ++it) {
      column[it.row()] += it.value() * seed[k];
    }
  }
  for (size_t i = 0; i < n_unknown; ++i) dv_unknown[i] = column[rows[i]];
  return fmi2OK;
}

// ---- model exchange -------------------------------------------------------------------------

#define MOWERSIM_REQUIRE_ME(fn) \
  if (!is_me()) return fail(std::string(fn) + " is a model-exchange function; this instance is co-simulation")
#define MOWERSIM_REQUIRE_CS(fn) \
  if (is_me()) return fail(std::string(fn) + " is a co-simulation function; this instance is model exchange")

fmi2Status Instance::enter_event_mode() {
  MOWERSIM_REQUIRE_ME("fmi2EnterEventMode");
  if (!allowed(kEventMode | kContinuousTimeMode, "fmi2EnterEventMode")) return fmi2Error;
  log_event_crossings();
  state_ = kEventMode;
  return fmi2OK;
}

fmi2Status Instance::new_discrete_states(fmi2EventInfo* info) {
  MOWERSIM_REQUIRE_ME("fmi2NewDiscreteStates");
  if (!allowed(kEventMode, "fmi2NewDiscreteStates")) return fmi2Error;
  if (check_pointer(info, "fmi2EventInfo", "fmi2NewDiscreteStates") != fmi2OK) return fmi2Error;
  info->newDiscreteStatesNeeded = fmi2False;
  info->terminateSimulation = fmi2False;
  info->nominalsOfContinuousStatesChanged = fmi2False;
  info->valuesOfContinuousStatesChanged = fmi2False;
  info->nextEventTimeDefined = fmi2False;
  info->nextEventTime = 0.0;
  return fmi2OK;
}

fmi2Status Instance::enter_continuous_time_mode() {
  MOWERSIM_REQUIRE_ME("fmi2EnterContinuousTimeMode");
  if (!allowed(kEventMode, "fmi2EnterContinuousTimeMode")) return fmi2Error;
  state_ = kContinuousTimeMode;
  return fmi2OK;
}

fmi2Status Instance::completed_integrator_step(fmi2Boolean* enter_event_mode,
                                               fmi2Boolean* terminate) {
  MOWERSIM_REQUIRE_ME("fmi2CompletedIntegratorStep");
  if (!allowed(kContinuousTimeMode, "fmi2CompletedIntegratorStep")) return fmi2Error;
  if (enter_event_mode) *enter_event_mode = fmi2False;
  if (terminate) *terminate = fmi2False;
  return fmi2OK;
}

fmi2Status Instance::set_time(double t) {
  MOWERSIM_REQUIRE_ME("fmi2SetTime");
  if (!allowed(kEventMode | kContinuousTimeMode, "fmi2SetTime")) return fmi2Error;
  if (!std::isfinite(t)) return fail("fmi2SetTime: time " + fmt(t) + " is not finite");
  time_ = t;
  outputs_valid_ = derivatives_valid_ = false;
  return fmi2OK;
}

fmi2Status Instance::set_continuous_states(const fmi2Real x[], size_t n) {
  MOWERSIM_REQUIRE_ME("fmi2SetContinuousStates");
  if (!allowed(kContinuousTimeMode, "fmi2SetContinuousStates")) return fmi2Error;
  if (n != static_cast<size_t>(x_.size())) {
    return fail("fmi2SetContinuousStates: nx = " + std::to_string(n) + ", this FMU has " +
                std::to_string(x_.size()) + " states");
  }
  if (n > 0 && check_pointer(x, "x", "fmi2SetContinuousStates") != fmi2OK) return fmi2Error;
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) {
      return fail("fmi2SetContinuousStates: state " + std::to_string(i) + " = " + fmt(x[i]) +
                  " is not finite");
    }
  }
  x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  outputs_valid_ = derivatives_valid_ = false;
  if (!model_->linear()) jacobian_valid_ = false;
  return fmi2OK;
}

fmi2Status Instance::get_derivatives(fmi2Real dx[], size_t n) {
  MOWERSIM_REQUIRE_ME("fmi2GetDerivatives");
  const unsigned mask = kInitializationMode | kEventMode | kContinuousTimeMode | kTerminated | kError;
  if (!allowed(mask, "fmi2GetDerivatives")) return fmi2Error;
  if (n != static_cast<size_t>(x_.size())) {
    return fail("fmi2GetDerivatives: nx = " + std::to_string(n) + ", this FMU has " +
                std::to_string(x_.size()) + " states");
  }
  if (n > 0 && check_pointer(dx, "derivatives", "fmi2GetDerivatives") != fmi2OK) return fmi2Error;
  if (!ensure_setup("fmi2GetDerivatives")) return fmi2Error;
  compute_derivatives();
  for (size_t i = 0; i < n; ++i) dx[i] = dx_[i];
  return fmi2OK;
}

fmi2Status Instance::get_event_indicators(fmi2Real z[], size_t n) {
  MOWERSIM_REQUIRE_ME("fmi2GetEventIndicators");
  const unsigned mask = kInitializationMode | kEventMode | kContinuousTimeMode | kTerminated | kError;
  if (!allowed(mask, "fmi2GetEventIndicators")) return fmi2Error;
  if (n != static_cast<size_t>(z_.size())) {
    return fail("fmi2GetEventIndicators: ni = " + std::to_string(n) + ", this FMU has " +
                std::to_string(z_.size()) + " event indicators");
  }
  if (n == 0) return fmi2OK;
  if (check_pointer(z, "eventIndicators", "fmi2GetEventIndicators") != fmi2OK) return fmi2Error;
  if (!ensure_setup("fmi2GetEventIndicators")) return fmi2Error;
  model_->event_indicators(time_, x_, u_, z_);
  for (size_t i = 0; i < n; ++i) z[i] = z_[i];
  return fmi2OK;
}

fmi2Status Instance::get_continuous_states(fmi2Real x[], size_t n) {
  MOWERSIM_REQUIRE_ME("fmi2GetContinuousStates");
  const unsigned mask = kInitializationMode | kEventMode | kContinuousTimeMode | kTerminated | kError;
  if (!allowed(mask, "fmi2GetContinuousStates")) return fmi2Error;
  if (n != static_cast<size_t>(x_.size())) {
    return fail("fmi2GetContinuousStates: nx = " + std::to_string(n) + ", this FMU has " +
                std::to_string(x_.size()) + " states");
  }
  if (n > 0 && check_pointer(x, "x", "fmi2GetContinuousStates") != fmi2OK) return fmi2Error;
  for (size_t i = 0; i < n; ++i) x[i] = x_[i];
  return fmi2OK;
}

fmi2Status Instance::get_nominals(fmi2Real x[], size_t n) {
  MOWERSIM_REQUIRE_ME("fmi2GetNominalsOfContinuousStates");
  if (!allowed(kAnyState, "fmi2GetNominalsOfContinuousStates")) return fmi2Error;
  if (n != static_cast<size_t>(x_.size())) {
    return fail("fmi2GetNominalsOfContinuousStates: nx = " + std::to_string(n) +
                ", this FMU has " + std::to_string(x_.size()) + " states");
  }
  if (n > 0 && check_pointer(x, "x_nominal", "fmi2GetNominalsOfContinuousStates") != fmi2OK)
    return fmi2Error;
  for (size_t i = 0; i < n; ++i) x[i] = 1.0;
  return fmi2OK;
}

// ---- co-simulation --------------------------------------------------------------------------

fmi2Status Instance::set_real_input_derivatives(const fmi2ValueReference vr[], size_t n,
                                                const fmi2Integer order[], const fmi2Real value[]) {
  const char* fn = "fmi2SetRealInputDerivatives";
  MOWERSIM_REQUIRE_CS(fn);
  if (!allowed(kInstantiated | kInitializationMode | kStepComplete, fn)) return fmi2Error;
  if (n == 0) return fmi2OK;
  if (check_pointer(vr, "vr", fn) != fmi2OK || check_pointer(order, "order", fn) != fmi2OK ||
      check_pointer(value, "value", fn) != fmi2OK)
    return fmi2Error;
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = variable(vr[i], fn);
    if (!v) return fmi2Error;
    if (v->role != Role::input) return fail(std::string(fn) + ": '" + v->name + "' is not an input");
    if (order[i] != 1) {
      return fail(std::string(fn) + ": order " + std::to_string(order[i]) + " for '" + v->name +
                  "'; this FMU interpolates inputs linearly (maxInputDerivativeOrder 1)");
    }
    if (!std::isfinite(value[i])) {
      return fail(std::string(fn) + ": derivative " + fmt(value[i]) + " of '" + v->name +
                  "' is not finite");
    }
  }
  for (size_t i = 0; i < n; ++i) du_[table_.variables()[vr[i]].index] = value[i];
  return fmi2OK;
}

fmi2Status Instance::get_real_output_derivatives(const fmi2ValueReference[], size_t n,
                                                 const fmi2Integer[], fmi2Real[]) {
  MOWERSIM_REQUIRE_CS("fmi2GetRealOutputDerivatives");
  if (n == 0) return fmi2OK;
  return fail("fmi2GetRealOutputDerivatives: maxOutputDerivativeOrder is 0");
}

fmi2Status Instance::do_step(double t, double h) {
  MOWERSIM_REQUIRE_CS("fmi2DoStep");
  if (!allowed(kStepComplete, "fmi2DoStep")) return fmi2Error;
  if (!std::isfinite(t) || !std::isfinite(h)) {
    return fail("fmi2DoStep: communication point " + fmt(t) + " and step " + fmt(h) +
                " must be finite");
  }
  if (h < 0.0) return fail("fmi2DoStep: negative communication step size " + fmt(h) + " s");
  if (std::abs(t - time_) > 1e-10 * std::max(1.0, std::abs(time_))) {
    return fail("fmi2DoStep: communication point " + fmt(t) + " s is not the FMU's time " +
                fmt(time_) + " s");
  }
  if (!ensure_setup("fmi2DoStep")) return fmi2Error;
  if (h == 0.0) return fmi2OK;
  try {
    if (!model_->advance_exact_at(time_, h, u_, du_, x_)) {
      if (!stepper_) stepper_ = std::make_unique<CvodeStepper>(*model_, x_.size(), tolerance_);
      stepper_->step(time_, h, u_, du_, x_, [this](int i, bool rising, double te) {
        log(fmi2OK, kCatEvents, model_->event_name(i, rising) + " at t = " + fmt(te) + " s");
      });
    }
  } catch (const std::exception& e) {
    return fail("fmi2DoStep at t = " + fmt(t) + " s: " + e.what());
  }
  time_ = t + h;
  // The inputs reached u + du h; the rates apply to one step (set them again for the next).
  u_ += du_ * h;
  du_.setZero();
  outputs_valid_ = derivatives_valid_ = false;
  if (!model_->linear()) jacobian_valid_ = false;
  record_event_signs();
  return fmi2OK;
}

fmi2Status Instance::cancel_step() {
  MOWERSIM_REQUIRE_CS("fmi2CancelStep");
  return fail("fmi2CancelStep: no asynchronous step is in progress (fmi2DoStep never returns fmi2Pending)");
}

fmi2Status Instance::get_status(fmi2StatusKind kind, fmi2Status* value) {
  MOWERSIM_REQUIRE_CS("fmi2GetStatus");
  if (check_pointer(value, "value", "fmi2GetStatus") != fmi2OK) return fmi2Error;
  if (kind == fmi2DoStepStatus) {
    *value = state_ == kError ? fmi2Error : fmi2OK;
    return fmi2OK;
  }
  return fmi2Discard;
}

fmi2Status Instance::get_real_status(fmi2StatusKind kind, fmi2Real* value) {
  MOWERSIM_REQUIRE_CS("fmi2GetRealStatus");
  if (check_pointer(value, "value", "fmi2GetRealStatus") != fmi2OK) return fmi2Error;
  if (kind == fmi2LastSuccessfulTime) {
    *value = time_;
    return fmi2OK;
  }
  return fmi2Discard;
}

fmi2Status Instance::get_integer_status(fmi2StatusKind, fmi2Integer*) {
  MOWERSIM_REQUIRE_CS("fmi2GetIntegerStatus");
  return fmi2Discard;
}

fmi2Status Instance::get_boolean_status(fmi2StatusKind kind, fmi2Boolean* value) {
  MOWERSIM_REQUIRE_CS("fmi2GetBooleanStatus");
  if (check_pointer(value, "value", "fmi2GetBooleanStatus") != fmi2OK) return fmi2Error;
  if (kind == fmi2Terminated) {
    *value = fmi2False;
    return fmi2OK;
  }
  return fmi2Discard;
}

fmi2Status Instance::get_string_status(fmi2StatusKind kind, fmi2String* value) {
  MOWERSIM_REQUIRE_CS("fmi2GetStringStatus");
  if (check_pointer(value, "value", "fmi2GetStringStatus") != fmi2OK) return fmi2Error;
  if (kind == fmi2PendingStatus) {
    *value = "";
    return fmi2OK;
  }
  return fmi2Discard;
}

}  // namespace mowersim::fmu
