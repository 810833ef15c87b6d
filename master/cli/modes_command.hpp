// `mowersim modes` and `mowersim calibrate`: the linearized modes of a system in a band, named
// from their shapes and compared with reference tables; the fit of chosen parameters to target
// frequencies (docs/modes.md, docs/vehicle.md).
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "master/cli/modal_table.hpp"
#include "master/coupling/modal.hpp"
#include "master/system/system_spec.hpp"

namespace mowersim::cli {

struct ModesOptions {
  std::filesystem::path ssd;
  std::filesystem::path out = "out/modes";
  double fmax_hz = 50.0;
  bool dense = false;            // also solve densely and compare (check)
  bool export_matrices = false;  // write E, A, B, C (Matrix Market) and index.json
  std::filesystem::path reference;  // CSV mode,<column>_hz,... (e.g. the paper's Table 2)
  std::filesystem::path compare;    // another modes.json: MAC against it
  std::vector<std::string> chassis;  // components of the chassis; default: structures
};

// One modal solution of a system: what modes, calibrate and the report need.
struct NamedMode {
  coupling::Mode mode;
  coupling::ModeName name;
};
struct ModalSolution {
  coupling::Descriptor descriptor;
  std::vector<NamedMode> modes;
  std::vector<std::string> chassis;
  double total_weight_n = 0.0;   // weight the tires carry to the ground at the equilibrium, N
  double statics_s = 0.0, load_s = 0.0, linearize_s = 0.0, eigen_s = 0.0, naming_s = 0.0;
  int statics_iterations = 0;
};

// Loads the system, finds the static equilibrium, linearizes there and solves the modes up to
// fmax_hz (sparse), names them. Throws std::runtime_error on failure.
ModalSolution solve_named_modes(const system::SystemSpec& spec, double fmax_hz,
                                const std::vector<std::string>& chassis = {});

// Default chassis: the TimoshenkoBeam and CraigBamptonPlate components; when there are none,
// every component but the tires.
std::vector<std::string> default_chassis(const system::SystemSpec& spec);

int modes(const ModesOptions& options);
void add_modes_command(CLI::App& app, ModesOptions& options, CLI::App*& command);

struct CalibrateOptions {
  std::filesystem::path ssd, targets, out = "out/calibration";
  // "glob.parameter[=first guess]"; the component part may use * and ? (e.g. tire_f?).
  std::vector<std::string> parameters;
  double fmax_hz = 50.0;
  int max_iterations = 30;
};
int calibrate(const CalibrateOptions& options);
void add_calibrate_command(CLI::App& app, CalibrateOptions& options, CLI::App*& command);


// Pairs each reference mode name (in order, the k-th "torsion" with our k-th "torsion") with the
// index of our mode of that name, or -1.
std::vector<int> match_by_name(const std::vector<std::string>& reference,
                               const std::vector<NamedMode>& ours);

}  // namespace mowersim::cli
