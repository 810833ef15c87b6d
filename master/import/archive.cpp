#include "master/import/archive.hpp"

#include <zip.h>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace mowersim::import {

namespace {
struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};
}  // namespace

void extract_archive(const std::filesystem::path& archive,
                     const std::filesystem::path& destination) {
  const std::string name = archive.string();
  if (!std::filesystem::exists(archive)) throw ImportError("FMU '" + name + "' does not exist");
  int err = 0;
  std::unique_ptr<zip_t, ZipCloser> zip(zip_open(name.c_str(), ZIP_RDONLY, &err));
  if (!zip) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    const std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw ImportError("FMU '" + name + "' is not a readable zip archive: " + why);
  }
  const zip_int64_t n = zip_get_num_entries(zip.get(), 0);
  std::vector<char> buffer(1 << 16);
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* entry = zip_get_name(zip.get(), i, 0);
    if (entry == nullptr) throw ImportError("FMU '" + name + "': unreadable entry " + std::to_string(i));
    const std::string e = entry;
    const std::filesystem::path rel = std::filesystem::path(e).lexically_normal();
    if (rel.is_absolute() || (!rel.empty() && *rel.begin() == "..")) {
      throw ImportError("FMU '" + name + "': entry '" + e + "' points outside the archive");
    }
    const std::filesystem::path out = destination / rel;
    if (!e.empty() && e.back() == '/') {
      std::filesystem::create_directories(out);
      continue;
    }
    std::filesystem::create_directories(out.parent_path());
    std::unique_ptr<zip_file_t, ZipFileCloser> file(zip_fopen_index(zip.get(), i, 0));
    if (!file) {
      throw ImportError("FMU '" + name + "': cannot read entry '" + e +
                        "': " + zip_strerror(zip.get()));
    }
    std::ofstream os(out, std::ios::binary);
    if (!os) throw ImportError("FMU '" + name + "': cannot write " + out.string());
    for (;;) {
      const zip_int64_t got = zip_fread(file.get(), buffer.data(), buffer.size());
      if (got < 0) {
        throw ImportError("FMU '" + name + "': entry '" + e + "' is corrupt: " +
                          zip_file_strerror(file.get()));
      }
      if (got == 0) break;
      os.write(buffer.data(), got);
    }
  }
}

}  // namespace mowersim::import
