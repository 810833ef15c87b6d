// mowersim command line. Every failure prints one line naming what is wrong and exits non-zero.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "master/cli/commands.hpp"
#include "master/cli/demo.hpp"
#include "master/cli/modes_command.hpp"

namespace {
std::filesystem::path default_fmu_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("build/fmus") : exe.parent_path().parent_path() / "fmus";
}
}  // namespace

int main(int argc, char** argv) {
  using namespace mowersim::cli;
  CLI::App app{"mowersim: vehicle vibration from FMI components"};
  app.require_subcommand(1);

  std::filesystem::path fmu_dir = default_fmu_dir();
  std::filesystem::path demo_out = "out/demo";
  CLI::App* demo = app.add_subcommand("demo", "Import the built FMUs, run them, check them against closed forms");
  demo->add_option("--fmu-dir", fmu_dir, "Folder with the .fmu files")->check(CLI::ExistingDirectory);
  demo->add_option("--out", demo_out, "Output folder");

  SimulateOptions sim;
  std::string coupling = "strong", interface = "ramp";
  CLI::App* simulate_cmd = app.add_subcommand("simulate", "Transient run of a system (.ssd); CSV of the probes");
  simulate_cmd->add_option("system", sim.ssd, "System structure file (.ssd)")->required()->check(CLI::ExistingFile);
  simulate_cmd->add_option("--stop-time", sim.stop_time, "End time, s")->required();
  simulate_cmd->add_option("--coupling", coupling, "strong (IDA + KLU) or cosim (fmi2DoStep, implicit)")
      ->check(CLI::IsMember({"strong", "cosim"}));
  simulate_cmd->add_option("--interface", interface,
                           "cosim: ramp (reactions linear over the step, position and velocity "
                           "closed; needs canInterpolateInputs) or held (reactions held, position "
                           "closed)")
      ->check(CLI::IsMember({"ramp", "held"}));
  simulate_cmd->add_option("--step", sim.step, "Output interval and co-simulation macro step, s");
  simulate_cmd->add_option("--out", sim.out, "Output folder");
  simulate_cmd->add_option("--var", sim.variables, "Extra state column <component>.<state> (repeatable)");
  simulate_cmd->add_flag("--from-equilibrium", sim.from_equilibrium, "Start at the static equilibrium");
  simulate_cmd->add_option("--rtol", sim.rtol, "strong: IDA relative tolerance")->capture_default_str();
  simulate_cmd->add_option("--atol", sim.atol,
                           "strong: IDA absolute tolerance on the states (m, rad, m/s, rad/s)")
      ->capture_default_str();

  std::filesystem::path lin_ssd, lin_out = "out/linearized";
  CLI::App* lin = app.add_subcommand("linearize", "Descriptor matrices E, A, B, C and modes at static equilibrium");
  lin->add_option("system", lin_ssd, "System structure file (.ssd)")->required()->check(CLI::ExistingFile);
  lin->add_option("--out", lin_out, "Output folder");

  std::filesystem::path an_ssd, an_out = "out/analysis";
  double an_stop = 1.0;
  CLI::App* an = app.add_subcommand("analyze", "Static equilibrium, modes and transients (both couplings) of a system");
  an->add_option("system", an_ssd, "System structure file (.ssd)")->required()->check(CLI::ExistingFile);
  an->add_option("--out", an_out, "Output folder");
  an->add_option("--stop-time", an_stop, "Transient length, s");

  ModesOptions modes_options;
  CLI::App* modes_cmd = nullptr;
  add_modes_command(app, modes_options, modes_cmd);
  CalibrateOptions calibrate_options;
  CLI::App* calibrate_cmd = nullptr;
  add_calibrate_command(app, calibrate_options, calibrate_cmd);

  CLI11_PARSE(app, argc, argv);
  try {
    if (demo->parsed()) return run_demo(fmu_dir, demo_out);
    if (simulate_cmd->parsed()) {
      sim.coupling = coupling == "cosim" ? Coupling::cosim : Coupling::strong;
      sim.held_interface = interface == "held";
      return simulate(sim);
    }
    if (lin->parsed()) return linearize(lin_ssd, lin_out);
    if (an->parsed()) return analyze(an_ssd, an_out, an_stop);
    if (modes_cmd->parsed()) return modes(modes_options);
    if (calibrate_cmd->parsed()) return calibrate(calibrate_options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mowersim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
