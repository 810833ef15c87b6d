// Extraction of an FMU archive (a zip file) with libzip.
#pragma once

#include <filesystem>
#include <stdexcept>

namespace mowersim::import {

// Every import failure: the message names the FMU file and what is wrong with it.
class ImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Extracts all entries of `archive` below `destination`. Throws ImportError if the file is
// missing, is not a zip archive, is corrupt, or has an entry that would land outside
// `destination` (absolute path or "..").
void extract_archive(const std::filesystem::path& archive, const std::filesystem::path& destination);

}  // namespace mowersim::import
