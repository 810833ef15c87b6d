// `mowersim report RESULT_DIR... --out report.html`: the page of master/report/report.hpp from
// the result folders (or files) of modes, frf and diagnose (docs/report.md, docs/cli.md).
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace mowersim::cli {

struct ReportCommandOptions {
  std::vector<std::filesystem::path> inputs;  // result folders or single files
  std::filesystem::path out = "out/report/report.html";
  std::filesystem::path reference;  // modal table to set against the modes (table2.csv)
  std::string title;
};

// Writes the page and its JSON (report.json beside report.html). Returns 0. Throws
// std::runtime_error naming the input, file or output path at fault; nothing is written then.
int run_report(const ReportCommandOptions& options);
void add_report_command(CLI::App& app, ReportCommandOptions& options, CLI::App*& command);

}  // namespace mowersim::cli
