// mowersim command line. Every failure prints one line naming what is wrong and exits non-zero.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "master/cli/demo.hpp"

namespace {
std::filesystem::path default_fmu_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("build/fmus") : exe.parent_path().parent_path() / "fmus";
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mowersim: vehicle vibration from FMI components"};
  app.require_subcommand(1);
  std::filesystem::path fmu_dir = default_fmu_dir();
  std::filesystem::path out_dir = "out/demo";
  CLI::App* demo = app.add_subcommand("demo", "Import the built FMUs, run them, check them against closed forms");
  demo->add_option("--fmu-dir", fmu_dir, "Folder with the .fmu files")->check(CLI::ExistingDirectory);
  demo->add_option("--out", out_dir, "Output folder");
  CLI11_PARSE(app, argc, argv);
  try {
    if (demo->parsed()) return mowersim::cli::run_demo(fmu_dir, out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mowersim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
