// Measured data for the diagnosis (docs/diagnosis.md): FRFs from UFF 58 or CSV files, one file
// per excitation level, and modal tables.
//
// UFF 58: response node k is probe Pk and reference node r is probe Pr (default; `node_map`
// changes it, e.g. {101: "P1"}), direction +Z unless the record says otherwise (it must then
// agree with the probe's direction). The quantity follows the ordinate's data type: 8
// displacement (receptance), 11 velocity (mobility), 12 acceleration (accelerance).
// CSV: the `frf.csv` layout of `mowersim frf`: a header `frequency_hz,<probe>_re,<probe>_im,...`
// (other columns ignored), optional leading `# key=value` lines: quantity=receptance|mobility|
// accelerance (default receptance), input=P2 (default P2), amplitude=<N>.
// The excitation amplitude of a file (N, for amplitude-dependent effects) comes from
// `amplitude=<value>` in a UFF ID line or a CSV comment, or from the command line.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "master/analysis/frf_quantity.hpp"

namespace mowersim::diagnosis {

struct MeasuredFrf {
  std::filesystem::path file;
  analysis::FrfQuantity quantity = analysis::FrfQuantity::receptance;
  std::string input = "P2";
  std::optional<double> amplitude;  // N
  std::vector<double> frequency_hz;
  std::vector<std::string> outputs;  // probe names, one row of h each
  Eigen::MatrixXcd h;                // outputs x lines, in `quantity`
  // The same data as receptance (m/N): mobility / jw, accelerance / -w^2.
  Eigen::MatrixXcd receptance() const;
};

// Throws std::runtime_error naming the file (and line) for a file that cannot be read, records
// that disagree on their abscissae, input or quantity, or probes the mapping does not know.
MeasuredFrf read_measured_uff(const std::filesystem::path& file,
                              const std::map<int, std::string>& node_map = {});
MeasuredFrf read_measured_csv(const std::filesystem::path& file);
// By extension: .uff/.unv/.uf -> UFF, .csv -> CSV (FRFs).
MeasuredFrf read_measured(const std::filesystem::path& file,
                          const std::map<int, std::string>& node_map = {});

// Whether a CSV file is a modal table (its header starts with `mode,`).
bool is_modal_table(const std::filesystem::path& file);

// Writes FRFs as UFF 58 (complex double, even abscissa), one record per output; the amplitude,
// if any, goes into ID line 4 as `amplitude=<value> N`. Atomic.
void write_measured_uff(const MeasuredFrf& m, const std::map<std::string, int>& probe_nodes,
                        const std::filesystem::path& file, const std::string& description);

// Local noise estimate of each line of log H (per output), from the data alone: the mean
// square of the third differences of log H over `window` lines (a smooth FRF has small third
// differences at fine resolution, noise does not), its largest tenth dropped (a sharp peak's own
// curvature), over what pure noise of standard deviation sigma per part gives (29.78 sigma^2).
// `floor` bounds it below. Returns outputs x lines.
Eigen::MatrixXd log_noise(const Eigen::MatrixXcd& h, int window = 31, double floor = 1e-3);

}  // namespace mowersim::diagnosis
