// Extraction of an FMU archive (a zip file) with libzip, refusing anything that could write
// outside the extraction folder or fill the disk (rules in docs/hardening.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace mowersim::import {

// Every import failure: the message names the FMU file and what is wrong with it.
class ImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bounds on what one archive may expand to. The defaults are far above the largest bundled
// FMU (TimoshenkoBeam: 3 MB of modelDescription.xml, a few MB of binary) and far below what
// fills a disk; a deflate "zip bomb" expands about 1000 times, legitimate FMUs (text and code)
// 3 to 30 times.
struct ExtractLimits {
  std::uint64_t max_entries = 100'000;
  std::uint64_t max_entry_bytes = std::uint64_t{1} << 30;  // 1 GiB uncompressed per entry
  std::uint64_t max_total_bytes = std::uint64_t{2} << 30;  // 2 GiB uncompressed in all
  // Uncompressed bytes per byte of archive, checked once the archive has expanded past
  // ratio_floor_bytes (a small file of repeated text may legitimately compress 100 times).
  double max_ratio = 200.0;
  std::uint64_t ratio_floor_bytes = std::uint64_t{64} << 20;  // 64 MiB
};

// Extracts all entries of `archive` below `destination` (a folder that should be new and
// empty; it is created if missing). Every entry is checked before any byte is written, and
// the data again while it is written. Throws ImportError, naming the FMU file and the entry,
// if the file is missing, is not a zip archive or is corrupt, or if an entry
//  - has an absolute path, a ".." component, an empty name or a NUL or backslash in its name,
//  - is a symbolic link or another special file (Unix mode in the external attributes),
//  - repeats the name of an earlier entry, or is a file where another entry needs a folder,
//  - or the archive exceeds a bound of `limits` (entries, bytes per entry, total bytes, ratio),
// and if the archive has no modelDescription.xml at its root. On an error the files written
// so far stay in `destination` (the caller's temporary folder removes them).
void extract_archive(const std::filesystem::path& archive, const std::filesystem::path& destination,
                     const ExtractLimits& limits = {});

// The data of the file entry `name` of `archive` (e.g. "modelDescription.xml"), read into
// memory after the same checks of every entry as extract_archive; nothing is written. Throws
// ImportError as extract_archive does, and if there is no such file entry.
std::string read_archive_entry(const std::filesystem::path& archive, const std::string& name,
                               const ExtractLimits& limits = {});

}  // namespace mowersim::import
