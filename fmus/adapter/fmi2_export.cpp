// The exported FMI 2.0 functions: each checks its component pointer, forwards to Instance and
// turns any escaping exception into fmi2Error. The shared object exports these symbols only
// (fmus/fmi2.map).
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "fmus/adapter/binding.hpp"
#include "fmus/adapter/instance.hpp"
#include "fmus/fmi2/fmi2_functions.h"

using mowersim::fmu::Instance;

namespace {

Instance* as_instance(fmi2Component c) { return static_cast<Instance*>(c); }

// file:///a/b%20c/resources -> /a/b c/resources (RFC 8089 forms file:/, file://host/, file:///).
std::string uri_to_path(const char* uri) {
  if (uri == nullptr) return {};
  std::string s = uri;
  if (s.rfind("file://", 0) == 0) {
    s = s.substr(7);
    if (!s.empty() && s[0] != '/') s = s.substr(s.find('/') == std::string::npos ? s.size() : s.find('/'));
  } else if (s.rfind("file:", 0) == 0) {
    s = s.substr(5);
  }
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(s[i + 1]) && std::isxdigit(s[i + 2])) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

void log_without_instance(const fmi2CallbackFunctions* f, fmi2String name, const std::string& msg) {
  if (f == nullptr || f->logger == nullptr) return;
  std::string text;
  for (char c : msg) {
    text += c;
    if (c == '%') text += '%';
  }
  f->logger(f->componentEnvironment, name ? name : "", fmi2Error, "logStatusError", text.c_str());
}

template <typename F>
fmi2Status guarded(fmi2Component c, F&& f) {
  if (c == nullptr) return fmi2Error;
  Instance* inst = as_instance(c);
  try {
    return f(*inst);
  } catch (const std::exception& e) {
    inst->log(fmi2Error, "logStatusError", std::string("internal error: ") + e.what());
    return fmi2Error;
  } catch (...) {
    inst->log(fmi2Error, "logStatusError", "internal error");
    return fmi2Error;
  }
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn) {
  (void)visible;
  if (functions == nullptr) return nullptr;
  if (instanceName == nullptr || instanceName[0] == '\0') {
    log_without_instance(functions, instanceName, "fmi2Instantiate: missing instance name");
    return nullptr;
  }
  if (fmuType != fmi2ModelExchange && fmuType != fmi2CoSimulation) {
    log_without_instance(functions, instanceName, "fmi2Instantiate: unknown fmuType " +
                                                      std::to_string(static_cast<int>(fmuType)));
    return nullptr;
  }
  if (fmuGUID == nullptr || std::strcmp(fmuGUID, mowersim::fmu::kGuid) != 0) {
    log_without_instance(functions, instanceName,
                         std::string("fmi2Instantiate: GUID '") + (fmuGUID ? fmuGUID : "(null)") +
                             "' does not match this " + mowersim::fmu::kBinding.identifier +
                             " FMU's GUID '" + mowersim::fmu::kGuid + "'");
    return nullptr;
  }
  try {
    return new Instance(instanceName, fmuType, uri_to_path(fmuResourceLocation), *functions,
                        loggingOn != fmi2False);
  } catch (const std::exception& e) {
    log_without_instance(functions, instanceName, std::string("fmi2Instantiate: ") + e.what());
    return nullptr;
  }
}

void fmi2FreeInstance(fmi2Component c) { delete as_instance(c); }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) {
  return guarded(c, [&](Instance& i) { return i.set_debug_logging(on != fmi2False, n, cat); });
}
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolerance_defined, fmi2Real tolerance,
                               fmi2Real start, fmi2Boolean, fmi2Real) {
  return guarded(c, [&](Instance& i) {
    return i.setup_experiment(tolerance_defined != fmi2False, tolerance, start);
  });
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, [](Instance& i) { return i.enter_initialization_mode(); });
}
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, [](Instance& i) { return i.exit_initialization_mode(); });
}
fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, [](Instance& i) { return i.terminate(); });
}
fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, [](Instance& i) { return i.reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
  return guarded(c, [&](Instance& i) { return i.get_real(vr, n, v); });
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          fmi2Integer v[]) {
  return guarded(c, [&](Instance& i) { return i.get_integer(vr, n, v); });
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          fmi2Boolean v[]) {
  return guarded(c, [&](Instance& i) { return i.get_boolean(vr, n, v); });
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
  return guarded(c, [&](Instance& i) { return i.get_string(vr, n, v); });
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       const fmi2Real v[]) {
  return guarded(c, [&](Instance& i) { return i.set_real(vr, n, v); });
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Integer v[]) {
  return guarded(c, [&](Instance& i) { return i.set_integer(vr, n, v); });
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Boolean v[]) {
  return guarded(c, [&](Instance& i) { return i.set_boolean(vr, n, v); });
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                         const fmi2String v[]) {
  return guarded(c, [&](Instance& i) { return i.set_string(vr, n, v); });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s) {
  return guarded(c, [&](Instance& i) { return i.get_fmu_state(s); });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
  return guarded(c, [&](Instance& i) { return i.set_fmu_state(s); });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) {
  return guarded(c, [&](Instance& i) { return i.free_fmu_state(s); });
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t* size) {
  return guarded(c, [&](Instance& i) { return i.serialized_size(s, size); });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t size) {
  return guarded(c, [&](Instance& i) { return i.serialize(s, b, size); });
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t size,
                                   fmi2FMUstate* s) {
  return guarded(c, [&](Instance& i) { return i.deserialize(b, size, s); });
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference unknown[],
                                        size_t n_unknown, const fmi2ValueReference known[],
                                        size_t n_known, const fmi2Real dv_known[],
                                        fmi2Real dv_unknown[]) {
  return guarded(c, [&](Instance& i) {
    return i.directional_derivative(unknown, n_unknown, known, n_known, dv_known, dv_unknown);
  });
}

fmi2Status fmi2EnterEventMode(fmi2Component c) {
  return guarded(c, [](Instance& i) { return i.enter_event_mode(); });
}
fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* info) {
  return guarded(c, [&](Instance& i) { return i.new_discrete_states(info); });
}
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
  return guarded(c, [](Instance& i) { return i.enter_continuous_time_mode(); });
}
fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean, fmi2Boolean* enter,
                                       fmi2Boolean* terminate) {
  return guarded(c, [&](Instance& i) { return i.completed_integrator_step(enter, terminate); });
}
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) {
  return guarded(c, [&](Instance& i) { return i.set_time(t); });
}
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n) {
  return guarded(c, [&](Instance& i) { return i.set_continuous_states(x, n); });
}
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t n) {
  return guarded(c, [&](Instance& i) { return i.get_derivatives(dx, n); });
}
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t n) {
  return guarded(c, [&](Instance& i) { return i.get_event_indicators(z, n); });
}
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
  return guarded(c, [&](Instance& i) { return i.get_continuous_states(x, n); });
}
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
  return guarded(c, [&](Instance& i) { return i.get_nominals(x, n); });
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real v[]) {
  return guarded(c, [&](Instance& i) { return i.set_real_input_derivatives(vr, n, order, v); });
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real v[]) {
  return guarded(c, [&](Instance& i) { return i.get_real_output_derivatives(vr, n, order, v); });
}
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean) {
  return guarded(c, [&](Instance& i) { return i.do_step(t, h); });
}
fmi2Status fmi2CancelStep(fmi2Component c) {
  return guarded(c, [](Instance& i) { return i.cancel_step(); });
}
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status* v) {
  return guarded(c, [&](Instance& i) { return i.get_status(k, v); });
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real* v) {
  return guarded(c, [&](Instance& i) { return i.get_real_status(k, v); });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer* v) {
  return guarded(c, [&](Instance& i) { return i.get_integer_status(k, v); });
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean* v) {
  return guarded(c, [&](Instance& i) { return i.get_boolean_status(k, v); });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String* v) {
  return guarded(c, [&](Instance& i) { return i.get_string_status(k, v); });
}

}  // extern "C"
