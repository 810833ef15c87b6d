// Results are written to a temporary file in the same folder and renamed into place, so a
// failed run never leaves a half-written file that looks complete.
#pragma once

#include <filesystem>
#include <string>

namespace mowersim::io {

// Writes `content` to `path` atomically (temporary file + rename). Creates missing parent
// folders. Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace mowersim::io
