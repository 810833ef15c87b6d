#include "master/import/fmu.hpp"

#include <dlfcn.h>
#include <elf.h>

#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>

namespace mowersim::import {

namespace {

std::string percent_encode_path(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

const char* status_name(fmi2Status s) {
  switch (s) {
    case fmi2OK: return "fmi2OK";
    case fmi2Warning: return "fmi2Warning";
    case fmi2Discard: return "fmi2Discard";
    case fmi2Error: return "fmi2Error";
    case fmi2Fatal: return "fmi2Fatal";
    case fmi2Pending: return "fmi2Pending";
  }
  return "unknown status";
}

// The ELF machine this program runs on; a library for another one cannot be loaded.
#if defined(__x86_64__)
constexpr std::uint16_t kHostMachine = EM_X86_64;
constexpr const char* kHostMachineName = "x86-64";
#elif defined(__aarch64__)
constexpr std::uint16_t kHostMachine = EM_AARCH64;
constexpr const char* kHostMachineName = "AArch64";
#else
#error "binaries/linux64 FMUs are loaded on x86-64 and AArch64 only"
#endif

std::string machine_name(std::uint16_t machine) {
  switch (machine) {
    case EM_386: return "i386";
    case EM_X86_64: return "x86-64";
    case EM_ARM: return "32-bit ARM";
    case EM_AARCH64: return "AArch64";
    case EM_PPC64: return "PowerPC 64";
    case EM_RISCV: return "RISC-V";
  }
  return "machine " + std::to_string(machine);
}

// Checks the ELF header of `so` (System V ABI, "ELF header") before dlopen: a 64-bit,
// little-endian shared object for this machine. dlopen would refuse most wrong files too, but
// with a message that does not say which FMU is at fault, and a file that is not a shared
// object at all should never reach the dynamic loader. Throws ImportError; `what` starts the
// message and names the file ("FMU 'x.fmu': cannot load binaries/linux64/x.so: it").
void check_shared_object(const std::filesystem::path& so, const std::string& what) {
  Elf64_Ehdr h;
  std::memset(&h, 0, sizeof h);
  std::ifstream in(so, std::ios::binary);
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  const std::streamsize got = in.gcount();
  if (got < EI_NIDENT || std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0) {
    throw ImportError(what + " is not an ELF shared library");
  }
  if (h.e_ident[EI_CLASS] != ELFCLASS64) {
    throw ImportError(what + " is a " + (h.e_ident[EI_CLASS] == ELFCLASS32 ? "32" : "unknown") +
                      "-bit ELF file; binaries/linux64 must hold a 64-bit library");
  }
  if (got < static_cast<std::streamsize>(sizeof h)) {
    throw ImportError(what + " is truncated (" + std::to_string(got) +
                      " bytes, no full ELF header)");
  }
  if (h.e_ident[EI_DATA] != ELFDATA2LSB) {
    throw ImportError(what + " is a big-endian ELF file; this platform (" + kHostMachineName +
                      ") needs a little-endian one");
  }
  if (h.e_machine != kHostMachine) {
    throw ImportError(what + " is built for " + machine_name(h.e_machine) + ", this platform is " +
                      kHostMachineName);
  }
  if (h.e_type != ET_DYN) {
    throw ImportError(what + " is an ELF file of type " + std::to_string(h.e_type) +
                      ", not a shared library (ET_DYN)");
  }
}

}  // namespace

namespace {

// "canonical path|size|write time" of a file, or empty if it cannot be read.
std::string file_version(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
  const auto size = ec ? 0 : std::filesystem::file_size(canonical, ec);
  const auto time = ec ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(canonical, ec);
  if (ec) return "";
  return canonical.string() + "|" + std::to_string(size) + "|" +
         std::to_string(time.time_since_epoch().count());
}

}  // namespace

std::shared_ptr<const Fmu> shared_fmu(const std::filesystem::path& archive) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const Fmu>> loaded;
  const std::string key = file_version(archive);
  if (key.empty()) return std::make_shared<const Fmu>(archive);  // its constructor says what is wrong
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = loaded.find(key); it != loaded.end()) {
    if (auto fmu = it->second.lock()) return fmu;
  }
  auto fmu = std::make_shared<const Fmu>(archive);
  if (!fmu->description().only_once_per_process) loaded[key] = fmu;
  for (auto it = loaded.begin(); it != loaded.end();) it = it->second.expired() ? loaded.erase(it) : std::next(it);
  return fmu;
}

std::shared_ptr<const ModelDescription> archive_model_description(const std::filesystem::path& archive) {
  constexpr std::size_t kKept = 32;
  static std::mutex mutex;
  static std::deque<std::pair<std::string, std::shared_ptr<const ModelDescription>>> kept;
  const std::string key = file_version(archive);
  if (!key.empty()) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [k, md] : kept)
      if (k == key) return md;
  }
  auto md = std::make_shared<const ModelDescription>(parse_model_description(
      read_archive_entry(archive, "modelDescription.xml"), archive.string() + ": modelDescription.xml"));
  if (!key.empty()) {
    std::lock_guard<std::mutex> lock(mutex);
    kept.emplace_back(key, md);
    if (kept.size() > kKept) kept.pop_front();
  }
  return md;
}

Fmu::Fmu(const std::filesystem::path& archive) : archive_(archive), dir_("mowersim-fmu") {
  extract_archive(archive, dir_.path());
  const std::filesystem::path md = dir_.path() / "modelDescription.xml";
  if (!std::filesystem::exists(md)) {
    throw ImportError("FMU '" + archive.string() + "' has no modelDescription.xml");
  }
  // Parsed once per archive version: the SSD reader has usually read it already
  // (archive_model_description); errors name the archive and the line, "<archive>:
  // modelDescription.xml:<line>: ...".
  description_ = *archive_model_description(archive);
  const std::string id = !description_.cs_identifier.empty() ? description_.cs_identifier
                                                             : description_.me_identifier;
  const std::filesystem::path so = dir_.path() / "binaries" / "linux64" / (id + ".so");
  if (!std::filesystem::exists(so)) {
    throw ImportError("FMU '" + archive.string() + "' has no binary binaries/linux64/" + id +
                      ".so for this platform");
  }
  check_shared_object(so, "FMU '" + archive.string() + "': cannot load binaries/linux64/" + id +
                              ".so: it");
  library_ = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library_ == nullptr) {
    throw ImportError("FMU '" + archive.string() + "': cannot load binaries/linux64/" + id +
                      ".so: " + dlerror());
  }
  auto resolve = [&](auto& slot, const char* name, bool required) {
    void* p = dlsym(library_, name);
    if (p == nullptr && required) {
      dlclose(library_);
      library_ = nullptr;
      throw ImportError("FMU '" + archive.string() + "': binaries/linux64/" + id +
                        ".so does not export " + name);
    }
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(p);
  };
  Fmi2Functions& f = functions_;
  resolve(f.GetTypesPlatform, "fmi2GetTypesPlatform", true);
  resolve(f.GetVersion, "fmi2GetVersion", true);
  resolve(f.SetDebugLogging, "fmi2SetDebugLogging", true);
  resolve(f.Instantiate, "fmi2Instantiate", true);
  resolve(f.FreeInstance, "fmi2FreeInstance", true);
  resolve(f.SetupExperiment, "fmi2SetupExperiment", true);
  resolve(f.EnterInitializationMode, "fmi2EnterInitializationMode", true);
  resolve(f.ExitInitializationMode, "fmi2ExitInitializationMode", true);
  resolve(f.Terminate, "fmi2Terminate", true);
  resolve(f.Reset, "fmi2Reset", true);
  resolve(f.GetReal, "fmi2GetReal", true);
  resolve(f.GetInteger, "fmi2GetInteger", true);
  resolve(f.GetBoolean, "fmi2GetBoolean", true);
  resolve(f.GetString, "fmi2GetString", true);
  resolve(f.SetReal, "fmi2SetReal", true);
  resolve(f.SetInteger, "fmi2SetInteger", true);
  resolve(f.SetBoolean, "fmi2SetBoolean", true);
  resolve(f.SetString, "fmi2SetString", true);
  const bool state = description_.can_get_and_set_fmu_state;
  resolve(f.GetFMUstate, "fmi2GetFMUstate", state);
  resolve(f.SetFMUstate, "fmi2SetFMUstate", state);
  resolve(f.FreeFMUstate, "fmi2FreeFMUstate", state);
  resolve(f.SerializedFMUstateSize, "fmi2SerializedFMUstateSize", false);
  resolve(f.SerializeFMUstate, "fmi2SerializeFMUstate", false);
  resolve(f.DeSerializeFMUstate, "fmi2DeSerializeFMUstate", false);
  resolve(f.GetDirectionalDerivative, "fmi2GetDirectionalDerivative",
          description_.provides_directional_derivative);
  const bool me = !description_.me_identifier.empty();
  resolve(f.EnterEventMode, "fmi2EnterEventMode", me);
  resolve(f.NewDiscreteStates, "fmi2NewDiscreteStates", me);
  resolve(f.EnterContinuousTimeMode, "fmi2EnterContinuousTimeMode", me);
  resolve(f.CompletedIntegratorStep, "fmi2CompletedIntegratorStep", me);
  resolve(f.SetTime, "fmi2SetTime", me);
  resolve(f.SetContinuousStates, "fmi2SetContinuousStates", me);
  resolve(f.GetDerivatives, "fmi2GetDerivatives", me);
  resolve(f.GetEventIndicators, "fmi2GetEventIndicators", me);
  resolve(f.GetContinuousStates, "fmi2GetContinuousStates", me);
  resolve(f.GetNominalsOfContinuousStates, "fmi2GetNominalsOfContinuousStates", me);
  const bool cs = !description_.cs_identifier.empty();
  resolve(f.SetRealInputDerivatives, "fmi2SetRealInputDerivatives", cs);
  resolve(f.GetRealOutputDerivatives, "fmi2GetRealOutputDerivatives", cs);
  resolve(f.DoStep, "fmi2DoStep", cs);
  resolve(f.CancelStep, "fmi2CancelStep", cs);
  resolve(f.GetStatus, "fmi2GetStatus", cs);
  resolve(f.GetRealStatus, "fmi2GetRealStatus", cs);
  resolve(f.GetIntegerStatus, "fmi2GetIntegerStatus", cs);
  resolve(f.GetBooleanStatus, "fmi2GetBooleanStatus", cs);
  resolve(f.GetStringStatus, "fmi2GetStringStatus", cs);
}

Fmu::~Fmu() {
  if (library_) dlclose(library_);
}

std::string Fmu::resource_uri() const {
  return "file://" + percent_encode_path(std::filesystem::absolute(resource_dir()).string());
}

void FmuInstance::logger(fmi2ComponentEnvironment env, fmi2String, fmi2Status status,
                         fmi2String category, fmi2String message, ...) {
  if (env == nullptr || message == nullptr) return;
  va_list args;
  va_start(args, message);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, message, copy);
  va_end(copy);
  std::string text(n > 0 ? n : 0, '\0');
  if (n > 0) std::vsnprintf(text.data(), n + 1, message, args);
  va_end(args);
  static_cast<Log*>(env)->messages.push_back({status, category ? category : "", text});
}

FmuInstance::FmuInstance(const Fmu& fmu, const std::string& name, fmi2Type type, bool logging,
                         const char* guid)
    : fmu_(fmu), name_(name), log_(std::make_unique<Log>()) {
  callbacks_.logger = &FmuInstance::logger;
  callbacks_.allocateMemory = std::calloc;
  callbacks_.freeMemory = std::free;
  callbacks_.componentEnvironment = log_.get();
  const ModelDescription& md = fmu.description();
  if (type == fmi2ModelExchange && md.me_identifier.empty()) {
    throw FmiError(fmu.archive().string() + " has no ModelExchange interface", fmi2Error);
  }
  if (type == fmi2CoSimulation && md.cs_identifier.empty()) {
    throw FmiError(fmu.archive().string() + " has no CoSimulation interface", fmi2Error);
  }
  const std::string uri = fmu.resource_uri();
  component_ = fmu.functions().Instantiate(name.c_str(), type, guid ? guid : md.guid.c_str(),
                                           uri.c_str(), &callbacks_, fmi2False,
                                           logging ? fmi2True : fmi2False);
  if (component_ == nullptr) {
    throw FmiError(fmu.archive().string() + ": fmi2Instantiate returned NULL: " + last_message(),
                   fmi2Error);
  }
  num_states_ = static_cast<int>(md.derivatives.size());
}

FmuInstance::~FmuInstance() {
  if (component_) fmu_.functions().FreeInstance(component_);
}

std::string FmuInstance::last_message() const {
  return log_->messages.empty() ? std::string("(no message)") : log_->messages.back().text;
}

fmi2Status FmuInstance::check(fmi2Status status, const char* function) const {
  if (status == fmi2Error || status == fmi2Fatal) {
    throw FmiError(name_ + " (" + fmu_.description().model_name + "): " + function +
                       " returned " + status_name(status) + ": " + last_message(),
                   status);
  }
  return status;
}

fmi2ValueReference FmuInstance::vr(const std::string& name) const {
  return fmu_.description().variable(name).value_reference;
}

void FmuInstance::setup_experiment(double start, double tolerance) {
  check(raw().SetupExperiment(component_, tolerance > 0 ? fmi2True : fmi2False, tolerance, start,
                              fmi2False, 0.0),
        "fmi2SetupExperiment");
}
void FmuInstance::enter_initialization_mode() {
  check(raw().EnterInitializationMode(component_), "fmi2EnterInitializationMode");
}
void FmuInstance::exit_initialization_mode() {
  check(raw().ExitInitializationMode(component_), "fmi2ExitInitializationMode");
}
void FmuInstance::initialize(double start, double tolerance) {
  setup_experiment(start, tolerance);
  enter_initialization_mode();
  exit_initialization_mode();
}
void FmuInstance::terminate() { check(raw().Terminate(component_), "fmi2Terminate"); }
void FmuInstance::reset() { check(raw().Reset(component_), "fmi2Reset"); }

double FmuInstance::get_real(const std::string& name) const {
  const fmi2ValueReference r = vr(name);
  double v = 0.0;
  check(raw().GetReal(component_, &r, 1, &v), "fmi2GetReal");
  return v;
}
std::vector<double> FmuInstance::get_reals(const std::vector<fmi2ValueReference>& vrs) const {
  std::vector<double> v(vrs.size());
  check(raw().GetReal(component_, vrs.data(), vrs.size(), v.data()), "fmi2GetReal");
  return v;
}
void FmuInstance::set_real(const std::string& name, double value) {
  const fmi2ValueReference r = vr(name);
  check(raw().SetReal(component_, &r, 1, &value), "fmi2SetReal");
}
void FmuInstance::set_reals(const std::vector<fmi2ValueReference>& vrs,
                            const std::vector<double>& values) {
  check(raw().SetReal(component_, vrs.data(), vrs.size(), values.data()), "fmi2SetReal");
}
bool FmuInstance::get_boolean(const std::string& name) const {
  const fmi2ValueReference r = vr(name);
  fmi2Boolean v = fmi2False;
  check(raw().GetBoolean(component_, &r, 1, &v), "fmi2GetBoolean");
  return v != fmi2False;
}
void FmuInstance::set_boolean(const std::string& name, bool value) {
  const fmi2ValueReference r = vr(name);
  const fmi2Boolean v = value ? fmi2True : fmi2False;
  check(raw().SetBoolean(component_, &r, 1, &v), "fmi2SetBoolean");
}
void FmuInstance::set_string(const std::string& name, const std::string& value) {
  const fmi2ValueReference r = vr(name);
  const fmi2String v = value.c_str();
  check(raw().SetString(component_, &r, 1, &v), "fmi2SetString");
}
void FmuInstance::set_real_input_derivatives(const std::vector<fmi2ValueReference>& vrs,
                                             const std::vector<double>& values) {
  const std::vector<fmi2Integer> order(vrs.size(), 1);
  check(raw().SetRealInputDerivatives(component_, vrs.data(), vrs.size(), order.data(),
                                      values.data()),
        "fmi2SetRealInputDerivatives");
}
void FmuInstance::do_step(double t, double h) {
  check(raw().DoStep(component_, t, h, fmi2True), "fmi2DoStep");
}
void FmuInstance::enter_continuous_time_mode() {
  fmi2EventInfo info{};
  check(raw().NewDiscreteStates(component_, &info), "fmi2NewDiscreteStates");
  check(raw().EnterContinuousTimeMode(component_), "fmi2EnterContinuousTimeMode");
}
void FmuInstance::enter_event_mode() { check(raw().EnterEventMode(component_), "fmi2EnterEventMode"); }
void FmuInstance::set_time(double t) { check(raw().SetTime(component_, t), "fmi2SetTime"); }
void FmuInstance::set_states(const std::vector<double>& x) {
  check(raw().SetContinuousStates(component_, x.data(), x.size()), "fmi2SetContinuousStates");
}
std::vector<double> FmuInstance::states() const {
  std::vector<double> x(num_states_);
  check(raw().GetContinuousStates(component_, x.data(), x.size()), "fmi2GetContinuousStates");
  return x;
}
std::vector<double> FmuInstance::derivatives() const {
  std::vector<double> dx(num_states_);
  check(raw().GetDerivatives(component_, dx.data(), dx.size()), "fmi2GetDerivatives");
  return dx;
}
std::vector<double> FmuInstance::event_indicators() const {
  std::vector<double> z(num_event_indicators());
  check(raw().GetEventIndicators(component_, z.data(), z.size()), "fmi2GetEventIndicators");
  return z;
}
std::vector<double> FmuInstance::directional_derivative(
    const std::vector<fmi2ValueReference>& unknowns, const std::vector<fmi2ValueReference>& knowns,
    const std::vector<double>& seed) const {
  std::vector<double> out(unknowns.size());
  check(raw().GetDirectionalDerivative(component_, unknowns.data(), unknowns.size(), knowns.data(),
                                       knowns.size(), seed.data(), out.data()),
        "fmi2GetDirectionalDerivative");
  return out;
}
fmi2FMUstate FmuInstance::get_state() const {
  fmi2FMUstate s = nullptr;
  check(raw().GetFMUstate(component_, &s), "fmi2GetFMUstate");
  return s;
}
void FmuInstance::set_state(fmi2FMUstate s) { check(raw().SetFMUstate(component_, s), "fmi2SetFMUstate"); }
void FmuInstance::free_state(fmi2FMUstate s) {
  check(raw().FreeFMUstate(component_, &s), "fmi2FreeFMUstate");
}
std::vector<char> FmuInstance::serialize(fmi2FMUstate s) const {
  size_t n = 0;
  check(raw().SerializedFMUstateSize(component_, s, &n), "fmi2SerializedFMUstateSize");
  std::vector<char> bytes(n);
  check(raw().SerializeFMUstate(component_, s, bytes.data(), n), "fmi2SerializeFMUstate");
  return bytes;
}
fmi2FMUstate FmuInstance::deserialize(const std::vector<char>& bytes) const {
  fmi2FMUstate s = nullptr;
  check(raw().DeSerializeFMUstate(component_, bytes.data(), bytes.size(), &s),
        "fmi2DeSerializeFMUstate");
  return s;
}

}  // namespace mowersim::import
