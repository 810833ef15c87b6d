// Checks the commands make before any work (docs/cli.md, "Checks before any work"), so that a
// run fails in its first second, not after the transient: the output folder, the stop time
// against the step, the input files, and joints whose ports are apart in the reference pose.
// Public so that every command (simulate, linearize, analyze, and the commands added later)
// makes the same checks with the same words.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "master/coupling/assembly.hpp"
#include "master/system/system_spec.hpp"

namespace mowersim::cli {

// Throws std::runtime_error "cannot read <what> <path>: <cause>" unless `path` is a readable
// regular file (the cause from errno: no such file, permission, a folder given).
void check_input_file(const std::filesystem::path& path, const std::string& what);

// Creates `folder` (and its parents) if needed and proves it writable by creating and removing a
// probe file in it. Throws std::runtime_error naming the folder and the real cause from errno
// (a file in the way, permission denied, a read-only file system).
void check_output_folder(const std::filesystem::path& folder);

// Throws UsageError unless stop_time > 0, 0 < step <= stop_time and stop_time is a whole number
// of steps (within 1e-9 of a step). The co-simulation's macro step and the CSV's output interval
// are both `step` and fixed, so a stop time between two steps is refused (the message gives the
// two multiples around it) rather than silently ending at the earlier one.
void check_stop_time(double stop_time, double step);

// Ports of a joint are "apart" when their reference positions differ by more than:
inline constexpr double kPivotTolerance = 1e-3;   // m: spherical and revolute joints
inline constexpr double kRigidOffsetLimit = 0.1;  // m: fixed joints and bushings
// A spherical or revolute joint acts at the point of port b carried rigidly by port a; a fixed
// joint or bushing holds the two ports at their reference offset (a rigid lever, legitimate for
// a bracket). Ports more than kPivotTolerance apart (spherical, revolute) or kRigidOffsetLimit
// apart (fixed, bushing) are almost always a port placed by a forgotten parameter, so they are
// an error (std::runtime_error naming the joint, its .ssd line, both ports and positions)
// unless accept_offsets is set; then each accepted offset is returned as a warning line. Rods
// (their length is the distance) and joints to the ground (at a's position) are not checked.
std::vector<std::string> check_joint_offsets(const system::SystemSpec& spec,
                                             const coupling::Assembly& assembly,
                                             bool accept_offsets);

}  // namespace mowersim::cli
