// The mowersim subcommands on a system structure (.ssd). Each returns the process exit code and
// throws on bad input (the caller prints one line): UsageError for a command line that asks for
// something the command cannot do (exit 2), anything else for a failure of the run (exit 1).
// Every command checks its options, the output folder and the system's joints before any work.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "master/coupling/assembly.hpp"
#include "master/system/system_spec.hpp"

namespace mowersim::cli {

// Every component of `spec` as an FMU subsystem, joined by its joints and probes (the assembly
// every command works on). Throws what FmuSubsystem and Assembly throw.
std::unique_ptr<coupling::Assembly> load_assembly(const system::SystemSpec& spec);

// A command line that is well formed for the parser but asks for something that cannot be done
// or would silently do nothing (an option that does not apply to the chosen coupling, a stop
// time that is not a multiple of the step). main() prints it and exits 2, like a syntax error.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Coupling { strong, cosim };

// Default output folders, relative to the working directory (docs/cli.md).
inline const char* const kSimulateOut = "out/simulate";
inline const char* const kLinearizeOut = "out/linearized";
inline const char* const kAnalyzeOut = "out/analysis";
inline const char* const kDemoOut = "out/demo";

struct SimulateOptions {
  std::filesystem::path ssd;
  double stop_time = 1.0;  // s
  Coupling coupling = Coupling::strong;
  double step = 1e-3;           // s: output interval, and the macro step of the co-simulation
  bool held_interface = false;  // co-simulation: reactions held over the step (default: ramp)
  std::filesystem::path out = kSimulateOut;
  bool from_equilibrium = false;  // start at static equilibrium (default: the reference pose)
  // Extra columns "<component>.<variable>": a state, an output, a port quantity
  // ("<port>.z", "<port>.fz") or any other Real variable of the component's FMU.
  std::vector<std::string> variables;
  double rtol = 1e-8;  // strong coupling: IDA relative tolerance
  double atol =
      1e-11;  // strong coupling: IDA absolute tolerance on the states (m, rad, m/s, rad/s)
  // Whether the user gave --interface / --rtol or --atol: an option that does nothing in the
  // chosen coupling is a UsageError, not silently ignored.
  bool interface_given = false;
  bool tolerances_given = false;
  // Co-simulation: the macro step may grow to this (s, --step times a power of two) while the
  // reactions follow their ramps (CoSimulationOptions::max_step_multiple); 0: fixed at --step.
  double max_macro_step = 0.0;
  // Accept joints whose two ports are apart in the reference pose (checks.hpp).
  bool accept_offsets = false;
};

// Transient run; writes <out>/<coupling>.csv (time, probes, requested variables). Returns 0.
int simulate(const SimulateOptions& options);

struct LinearizeOptions {
  std::filesystem::path ssd;
  std::filesystem::path out = kLinearizeOut;
  bool accept_offsets = false;
};

// Static equilibrium, descriptor matrices (Matrix Market + index.json) and modes.json in `out`.
int linearize(const LinearizeOptions& options);
int linearize(const std::filesystem::path& ssd, const std::filesystem::path& out);

struct AnalyzeOptions {
  std::filesystem::path ssd;
  std::filesystem::path out = kAnalyzeOut;
  double stop_time = 1.0;         // s, transient length
  double step = 1e-3;             // s, output interval and co-simulation macro step
  bool strong = true;             // transient with the strong coupling
  bool cosim = true;              // transient with the co-simulation (both: compared)
  bool transient = true;          // false: statics and modes only
  bool from_equilibrium = false;  // transient from the static equilibrium, not the reference pose
  bool held_interface = false;
  double rtol = 1e-8, atol = 1e-11;
  bool interface_given = false, tolerances_given = false;
  bool accept_offsets = false;
};

// The main job on a system: static equilibrium, the linearized modes at it, a transient with the
// chosen couplings (both: compared); results and summary.txt in `out`. Statics and modes are
// printed (and summary.txt written) as soon as they are known, before the transient starts.
int analyze(const AnalyzeOptions& options);
int analyze(const std::filesystem::path& ssd, const std::filesystem::path& out, double stop_time);

}  // namespace mowersim::cli
