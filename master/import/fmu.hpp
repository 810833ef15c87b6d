// The master's FMU importer: an unpacked archive, its model description and its shared
// library with the fmi2 functions resolved into a typed table. FmuInstance wraps one
// instance; its checked calls throw FmiError with the function name and the FMU's own logged
// message, and raw() gives the unchecked table for tests of misuse.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fmus/fmi2/fmi2_functions.h"
#include "master/import/archive.hpp"
#include "master/import/model_description.hpp"
#include "master/import/temp_dir.hpp"

namespace mowersim::import {

struct Fmi2Functions {
  fmi2GetTypesPlatformTYPE* GetTypesPlatform;
  fmi2GetVersionTYPE* GetVersion;
  fmi2SetDebugLoggingTYPE* SetDebugLogging;
  fmi2InstantiateTYPE* Instantiate;
  fmi2FreeInstanceTYPE* FreeInstance;
  fmi2SetupExperimentTYPE* SetupExperiment;
  fmi2EnterInitializationModeTYPE* EnterInitializationMode;
  fmi2ExitInitializationModeTYPE* ExitInitializationMode;
  fmi2TerminateTYPE* Terminate;
  fmi2ResetTYPE* Reset;
  fmi2GetRealTYPE* GetReal;
  fmi2GetIntegerTYPE* GetInteger;
  fmi2GetBooleanTYPE* GetBoolean;
  fmi2GetStringTYPE* GetString;
  fmi2SetRealTYPE* SetReal;
  fmi2SetIntegerTYPE* SetInteger;
  fmi2SetBooleanTYPE* SetBoolean;
  fmi2SetStringTYPE* SetString;
  fmi2GetFMUstateTYPE* GetFMUstate;
  fmi2SetFMUstateTYPE* SetFMUstate;
  fmi2FreeFMUstateTYPE* FreeFMUstate;
  fmi2SerializedFMUstateSizeTYPE* SerializedFMUstateSize;
  fmi2SerializeFMUstateTYPE* SerializeFMUstate;
  fmi2DeSerializeFMUstateTYPE* DeSerializeFMUstate;
  fmi2GetDirectionalDerivativeTYPE* GetDirectionalDerivative;
  // Model exchange (null if the FMU has no ModelExchange interface).
  fmi2EnterEventModeTYPE* EnterEventMode;
  fmi2NewDiscreteStatesTYPE* NewDiscreteStates;
  fmi2EnterContinuousTimeModeTYPE* EnterContinuousTimeMode;
  fmi2CompletedIntegratorStepTYPE* CompletedIntegratorStep;
  fmi2SetTimeTYPE* SetTime;
  fmi2SetContinuousStatesTYPE* SetContinuousStates;
  fmi2GetDerivativesTYPE* GetDerivatives;
  fmi2GetEventIndicatorsTYPE* GetEventIndicators;
  fmi2GetContinuousStatesTYPE* GetContinuousStates;
  fmi2GetNominalsOfContinuousStatesTYPE* GetNominalsOfContinuousStates;
  // Co-simulation (null if the FMU has no CoSimulation interface).
  fmi2SetRealInputDerivativesTYPE* SetRealInputDerivatives;
  fmi2GetRealOutputDerivativesTYPE* GetRealOutputDerivatives;
  fmi2DoStepTYPE* DoStep;
  fmi2CancelStepTYPE* CancelStep;
  fmi2GetStatusTYPE* GetStatus;
  fmi2GetRealStatusTYPE* GetRealStatus;
  fmi2GetIntegerStatusTYPE* GetIntegerStatus;
  fmi2GetBooleanStatusTYPE* GetBooleanStatus;
  fmi2GetStringStatusTYPE* GetStringStatus;
};

// A call that returned fmi2Error or fmi2Fatal (or an instance that could not be made).
class FmiError : public std::runtime_error {
 public:
  FmiError(const std::string& message, fmi2Status status)
      : std::runtime_error(message), status_(status) {}
  fmi2Status status() const { return status_; }

 private:
  fmi2Status status_;
};

class Fmu {
 public:
  // Unpacks `archive`, reads its modelDescription.xml and loads binaries/linux64/<id>.so.
  // Throws ImportError naming the file: missing or corrupt archive, malformed description (with
  // line), missing binary, a missing fmi2 symbol.
  explicit Fmu(const std::filesystem::path& archive);
  ~Fmu();
  Fmu(const Fmu&) = delete;
  Fmu& operator=(const Fmu&) = delete;

  const ModelDescription& description() const { return description_; }
  const Fmi2Functions& functions() const { return functions_; }
  const std::filesystem::path& archive() const { return archive_; }
  std::filesystem::path resource_dir() const { return dir_.path() / "resources"; }
  // "file:///..." URI of the resources folder (FMI 2.0 section 2.1.5).
  std::string resource_uri() const;

 private:
  std::filesystem::path archive_;
  TempDir dir_;
  ModelDescription description_;
  void* library_ = nullptr;
  Fmi2Functions functions_{};
};

// The loaded FMU of an archive, shared by every caller in the process while one holds it: the
// components of a system that use one FMU file (the four tires) unpack and load it once and
// instantiate it several times, as FMI 2.0 allows (section 2.1.5). An FMU that declares
// canBeInstantiatedOnlyOncePerProcess is loaded anew (own folder, own copy of its library) for
// each caller. A file changed since (size or time) is loaded anew. Throws as Fmu's constructor.
std::shared_ptr<const Fmu> shared_fmu(const std::filesystem::path& archive);

// The model description of an archive, from its modelDescription.xml read into memory (the
// archive's entries checked as for extraction, nothing unpacked, the library not loaded), parsed
// once per version of the file in the process: a file changed since (size or time) is read
// anew. The last 32 files read are kept. Throws ImportError naming the archive (and the line
// of modelDescription.xml) as parse_model_description does.
std::shared_ptr<const ModelDescription> archive_model_description(const std::filesystem::path& archive);

struct LogMessage {
  fmi2Status status;
  std::string category;
  std::string text;
};

class FmuInstance {
 public:
  // Instantiates with the description's GUID unless `guid` is given. Throws FmiError if the FMU
  // returns NULL (with the FMU's logged reason).
  FmuInstance(const Fmu& fmu, const std::string& name, fmi2Type type, bool logging = false,
              const char* guid = nullptr);
  ~FmuInstance();
  FmuInstance(const FmuInstance&) = delete;
  FmuInstance& operator=(const FmuInstance&) = delete;

  const Fmu& fmu() const { return fmu_; }
  fmi2Component component() const { return component_; }
  const Fmi2Functions& raw() const { return fmu_.functions(); }
  const std::vector<LogMessage>& messages() const { return log_->messages; }
  std::string last_message() const;
  void clear_messages() { log_->messages.clear(); }

  fmi2ValueReference vr(const std::string& name) const;

  // Checked calls: throw FmiError on fmi2Error or fmi2Fatal.
  void setup_experiment(double start = 0.0, double tolerance = 0.0);
  void enter_initialization_mode();
  void exit_initialization_mode();
  // setup_experiment + enter + exit in one.
  void initialize(double start = 0.0, double tolerance = 0.0);
  void terminate();
  void reset();
  double get_real(const std::string& name) const;
  std::vector<double> get_reals(const std::vector<fmi2ValueReference>& vrs) const;
  void set_real(const std::string& name, double value);
  void set_reals(const std::vector<fmi2ValueReference>& vrs, const std::vector<double>& values);
  bool get_boolean(const std::string& name) const;
  void set_boolean(const std::string& name, bool value);
  void set_string(const std::string& name, const std::string& value);
  // First derivatives (order 1) of the inputs over the next step.
  void set_real_input_derivatives(const std::vector<fmi2ValueReference>& vrs,
                                  const std::vector<double>& values);
  void do_step(double t, double h);
  // Model exchange.
  void enter_continuous_time_mode();
  void enter_event_mode();
  void set_time(double t);
  void set_states(const std::vector<double>& x);
  std::vector<double> states() const;
  std::vector<double> derivatives() const;
  std::vector<double> event_indicators() const;
  std::vector<double> directional_derivative(const std::vector<fmi2ValueReference>& unknowns,
                                             const std::vector<fmi2ValueReference>& knowns,
                                             const std::vector<double>& seed) const;
  fmi2FMUstate get_state() const;
  void set_state(fmi2FMUstate s);
  void free_state(fmi2FMUstate s);
  std::vector<char> serialize(fmi2FMUstate s) const;
  fmi2FMUstate deserialize(const std::vector<char>& bytes) const;

  int num_states() const { return num_states_; }
  int num_event_indicators() const { return fmu_.description().number_of_event_indicators; }

  // Throws FmiError if `status` is fmi2Error or fmi2Fatal; returns it otherwise.
  fmi2Status check(fmi2Status status, const char* function) const;

 private:
  struct Log {
    std::vector<LogMessage> messages;
  };
  const Fmu& fmu_;
  std::string name_;
  std::unique_ptr<Log> log_;
  fmi2CallbackFunctions callbacks_{};
  fmi2Component component_ = nullptr;
  int num_states_ = 0;

  static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                     fmi2String category, fmi2String message, ...);
};

}  // namespace mowersim::import
