// `mowersim diagnose` and `mowersim synthesize` (docs/diagnosis.md).
//  diagnose SYSTEM.ssd --measured FILE [--measured FILE2 ...] --out DIR: what the simulation
//    gets wrong against measured FRFs, the cause, the extended system and its gain; or against
//    a modal table (mode,frequency_hz[,damping_ratio]) through its frequencies.
//  synthesize SYSTEM.ssd --effect KIND:LOCATION:VALUE[:VALUE...] --out DIR: "measured" FRFs of
//    the system with one effect of the library applied through the system files (FMUs, not the
//    diagnosis's reduced model), with noise; the answer in DIR/truth.json.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace mowersim::cli {

struct DiagnoseOptions {
  std::filesystem::path ssd;
  std::vector<std::filesystem::path> measured;
  std::vector<double> amplitudes;  // N, one per measured file (else from the files)
  std::vector<std::string> kinds;  // restrict the library
  std::vector<std::string> node_map;  // "101=P1", UFF node -> probe
  double fmin_hz = 0.0, fmax_hz = 0.0;
  double fcut_hz = 0.0;  // modes kept in the modal model (0: max(4 fmax, 150 Hz))
  double max_noise = 0.3;  // lines whose noise estimate (log units) exceeds this are left out
  // A modal table as measured data (docs/diagnosis.md, "A modal table"): the frequency column
  // (empty: frequency_hz, or the table's only *_hz column) and the uncertainty of the data.
  std::string column;
  double frequency_uncertainty = 0.01;  // relative, one standard deviation
  std::filesystem::path out = "out/diagnosis";
};
int diagnose(const DiagnoseOptions& options);
void add_diagnose_command(CLI::App& app, DiagnoseOptions& options, CLI::App*& command);

struct SynthesizeOptions {
  std::filesystem::path ssd;
  std::string effect;  // KIND:LOCATION:VALUE[:VALUE...]; "none" for the control
  std::vector<double> amplitudes;  // N; one file per amplitude (default one, 10 N)
  double noise = 0.01;   // relative complex noise, standard deviation per part
  double floor = 0.002;  // additive noise, relative to each response's largest magnitude
  unsigned seed = 1;
  double fmin_hz = 1.0, fmax_hz = 50.0, resolution_hz = 0.05;
  std::string quantity = "mobility";
  std::string solver = "modal";  // modal (modes to 400 Hz + residual) or exact (sparse LU)
  // Also the truth's modal table (measured_modes.csv, mode,frequency_hz: the named modes below
  // fmax of level 1, through the FMUs), each frequency with relative normal noise of this size.
  bool modal_table = false;
  double frequency_noise = 0.005;
  std::filesystem::path out = "out/synthesized";
};
int synthesize(const SynthesizeOptions& options);
void add_synthesize_command(CLI::App& app, SynthesizeOptions& options, CLI::App*& command);

}  // namespace mowersim::cli
