// Archives made in the tests, with libzip, including the hostile ones (tests/hardening).
#pragma once

#include <zip.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mowersim::test {

struct ZipEntry {
  std::string name;
  std::string content;
  // Unix st_mode for the external attributes (ZIP_OPSYS_UNIX), 0: libzip's default.
  std::uint32_t unix_mode = 0;
};

inline void write_zip(const std::filesystem::path& out, const std::vector<ZipEntry>& entries) {
  int err = 0;
  zip_t* z = zip_open(out.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (z == nullptr) throw std::runtime_error("cannot create " + out.string());
  for (const ZipEntry& e : entries) {
    zip_int64_t index = -1;
    if (!e.name.empty() && e.name.back() == '/') {
      index = zip_dir_add(z, e.name.c_str(), 0);
    } else {
      // libzip does not free a zero-length buffer it was told to own (LeakSanitizer found it):
      // an empty entry gets no buffer.
      zip_source_t* src = nullptr;
      if (e.content.empty()) {
        src = zip_source_buffer(z, nullptr, 0, 0);
      } else {
        void* copy = std::malloc(e.content.size());
        std::memcpy(copy, e.content.data(), e.content.size());
        src = zip_source_buffer(z, copy, e.content.size(), 1);
      }
      index = zip_file_add(z, e.name.c_str(), src, 0);
    }
    if (index < 0)
      throw std::runtime_error("libzip refused entry '" + e.name + "': " + zip_strerror(z));
    if (e.unix_mode != 0 &&
        zip_file_set_external_attributes(z, static_cast<zip_uint64_t>(index), 0, ZIP_OPSYS_UNIX,
                                         e.unix_mode << 16) != 0) {
      throw std::runtime_error("cannot set the mode of '" + e.name + "'");
    }
  }
  if (zip_close(z) != 0) throw std::runtime_error("cannot write " + out.string());
}

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// Replaces every occurrence of `from` by `to` (same length) in the file's bytes: names in the
// local and central headers change together and the CRCs (of the data) stay right. This makes
// archives that libzip would not write, such as two entries of one name.
inline void patch_bytes(const std::filesystem::path& p, const std::string& from,
                        const std::string& to) {
  if (from.size() != to.size()) throw std::invalid_argument("patch_bytes: lengths differ");
  std::string bytes = read_bytes(p);
  int count = 0;
  for (std::size_t at = bytes.find(from); at != std::string::npos; at = bytes.find(from, at + 1)) {
    bytes.replace(at, from.size(), to);
    ++count;
  }
  if (count == 0) throw std::invalid_argument("patch_bytes: '" + from + "' not found");
  write_bytes(p, bytes);
}

}  // namespace mowersim::test
