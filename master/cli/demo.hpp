// The README's main job until the full vehicle exists: the built FMUs imported by the
// master's importer, run, and checked against closed-form references.
#pragma once

#include <filesystem>

namespace mowersim::cli {

// Returns the process exit code: 0 if every check passed, 1 otherwise.
int run_demo(const std::filesystem::path& fmu_dir, const std::filesystem::path& out_dir);

}  // namespace mowersim::cli
