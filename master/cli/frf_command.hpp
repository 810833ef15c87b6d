// `mowersim frf`: frequency response functions of a system at its static equilibrium, written
// as a test lab exchanges them (docs/frf.md, docs/cli.md): analytic (the linearized system) or
// sweep (a time-domain run with the system's Shaker FMU and the H1 estimator).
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
  std::string method = "analytic";       // analytic | sweep
  std::string solver = "krylov";  // krylov | hessenberg | sparse_lu (master/analysis/frf.hpp) | modal
  std::string quantity = "mobility";     // receptance | mobility | accelerance
  std::filesystem::path out = "out/frf";
  std::string uff_format = "ascii";      // ascii (dataset 58) | binary (dataset 58b)
  // --- sweep only (docs/frf.md, "The sweep method") ---
  std::string coupling = "strong";  // strong | cosim
  double step = 1e-3;               // s: sampling interval
  // s: the co-simulation's macro step, step / k for an integer k; 0: the largest with at least
  // 40 macro steps per period of f_max (the ramp interface's error is second order in w h:
  // docs/frf.md, "The sweep on the MTR 122").
  double macro_step = 0.0;
  int block_length = 8000;          // samples per H1 block: lines every 1 / (block_length step)
  double overlap = 0.75;            // fraction shared by consecutive blocks
  // force: the Shaker's force cell (the structure's FRF); drive_force: its coil force (the FRF
  // of structure and armature together).
  std::string reference = "force";
  // strong: IDA's relative and absolute (m, rad, m/s, rad/s) tolerances and its highest BDF
  // order; refused elsewhere. Looser than `simulate`'s 1e-8 / 1e-11 / 5: on the MTR 122 sweep
  // the FRF moves by at most 0.07 dB and 0.33 degrees against those, in 0.55 of the IDA steps
  // and a tenth of the Newton matrices (docs/frf.md, "The strong sweep's integrator").
  double rtol = 1e-6, atol = 1e-9;
  int max_order = 3;
  bool integrator_options_given = false;  // --rtol, --atol or --max-order given
};

// Static equilibrium, then
// - analytic: linearization, H(jw) at the lines f_min, f_min + df, ... <= f_max;
// - sweep: one time-domain run from the equilibrium (the Shaker joined at the --input probe's
//   port drives it; --coupling), the force (--reference) and the probes' velocities sampled
//   every --step, H1 with coherence at the lines k / (block_length step) in [f_min, f_max];
// and <out>/frf.uff (UFF 58, one record per response; sweep: a coherence record each too) and
// <out>/frf.csv, each written atomically after everything is computed. Prints a summary with
// the time the FRF took. Returns 0. Throws std::runtime_error naming the option or probe for an
// unknown probe, a bad band, resolution, step or block, a sweep on a system without a Shaker
// joined at the input probe's port, or a massless one.
int run_frf(const FrfOptions& options);

// Adds the subcommand `frf` to `app`, its options bound to `options` (main.cpp runs run_frf
// when it is given: command_line.hpp's command_from).
void add_frf_command(CLI::App& app, FrfOptions& options, CLI::App*& command);

}  // namespace mowersim::cli
