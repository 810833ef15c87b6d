// `mowersim frf`: frequency response functions of a system at its static equilibrium, written
// as a test lab exchanges them (docs/frf.md, docs/cli.md). Only the analytic method exists so
// far; the sweep (a time-domain run with the Shaker FMU and the H1 estimator) is the next step.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace mowersim::cli {

struct FrfOptions {
  std::filesystem::path ssd;
  std::string input = "P2";              // reference probe: the force acts along its direction
  std::vector<std::string> outputs;      // response probes; empty: every probe
  double fmin_hz = 1.0, fmax_hz = 50.0;  // band
  double resolution_hz = 0.05;           // line spacing (E13.5 holds it exactly in UFF)
  std::string method = "analytic";
  std::string solver = "hessenberg";  // hessenberg | sparse_lu (master/analysis/frf.hpp)
  std::string quantity = "mobility";  // receptance | mobility | accelerance
  std::filesystem::path out = "out/frf";
};

// Static equilibrium, linearization, H(jw) at the lines f_min, f_min + df, ... <= f_max, and
// <out>/frf.uff (UFF 58, one record per response), <out>/frf.csv, <out>/frf.svg (magnitude in
// dB and phase per response), each written atomically after everything is computed. Prints a
// summary with the time the FRF took. Returns 0. Throws std::runtime_error naming the option
// or probe for an unknown probe, a bad band or resolution, a method other than analytic.
int run_frf(const FrfOptions& options);

// Adds the subcommand `frf` to `app`, its options bound to `options` (main.cpp runs run_frf
// when it is given: command_line.hpp's command_from).
void add_frf_command(CLI::App& app, FrfOptions& options, CLI::App*& command);

}  // namespace mowersim::cli
