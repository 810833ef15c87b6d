// The mowersim command line: each subcommand's options (CLI11) and the mapping of every failure
// to docs/cli.md's exit codes. A command is registered by one add_xxx_command call in main.cpp;
// a new command adds its own add_xxx_command (in its own file) returning a Command.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mowersim::cli {

// A subcommand as main() sees it: its CLI11 sub-app (with options bound to values that `run`
// reads) and what runs it once the command line has parsed. `run` returns the exit code and
// throws UsageError (exit 2) or any std::exception (exit 1).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// A CLI11 validator accepting only one of `allowed`; its message names the value given and the
// choices ("--coupling: 'strnog' is not one of strong, cosim").
CLI::Validator one_of(std::vector<std::string> allowed);

// A command written as `void add(CLI::App&, Options&, CLI::App*& command)` plus
// `int run(const Options&)` (modes, calibrate), wrapped as a Command.
template <class Options>
Command command_from(CLI::App& app, void (*add)(CLI::App&, Options&, CLI::App*&),
                     int (*run)(const Options&)) {
  auto options = std::make_shared<Options>();
  CLI::App* command = nullptr;
  add(app, *options, command);
  return {command, [options, run] { return run(*options); }};
}

Command add_demo_command(CLI::App& app, const std::filesystem::path& default_fmu_dir);
Command add_simulate_command(CLI::App& app);
Command add_linearize_command(CLI::App& app);
Command add_analyze_command(CLI::App& app);
Command add_info_command(CLI::App& app);

// Parses argv, runs the chosen command and returns the process exit code: 0 when done (or for
// --help), 1 when the run failed, 2 for a command-line error (CLI11's parse errors and
// UsageError). Every failure prints one line "mowersim: error: ..." on stderr.
int run_command_line(CLI::App& app, const std::vector<Command>& commands, int argc, char** argv);

}  // namespace mowersim::cli
