// Results are whole or absent: every output file is written to a temporary file in the same
// folder, flushed to the disk (fsync) and renamed into place, so that a run that fails, or is
// killed at any moment, never leaves a half-written file under a result's name
// (docs/hardening.md, "Whole results or none").
#pragma once

#include <filesystem>
#include <string>

namespace mowersim::io {

// Writes `content` to `path` atomically: to the hidden temporary ".<name>.tmp.<pid>" in the same
// folder, fsync, rename over `path`, then fsync of the folder so that the rename itself is
// durable. Creates missing parent folders. Either `path` afterwards holds exactly `content`,
// or it is unchanged (absent or the previous whole file) and the temporary is removed; a
// process killed meanwhile may leave only the temporary, never a partial `path`. Throws
// std::runtime_error naming the path and the system's reason on failure.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// True for the name of a temporary written by write_file_atomically (".<name>.tmp.<digits>"):
// such a file is never a result.
bool is_atomic_temporary(const std::filesystem::path& path);

}  // namespace mowersim::io
