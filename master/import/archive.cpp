#include "master/import/archive.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zip.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace mowersim::import {

namespace fs = std::filesystem;

namespace {

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

// A file descriptor closed when its owner goes.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_;
};

std::string bytes(std::uint64_t n) { return std::to_string(n) + " bytes"; }

// One entry, checked: where it goes and what it is.
struct Entry {
  zip_uint64_t index = 0;
  std::string name;   // as stored in the archive
  fs::path relative;  // normalized, relative, no trailing slash
  bool directory = false;
  std::uint64_t size = 0;  // declared uncompressed size, bytes
};

class Extractor {
 public:
  Extractor(const fs::path& archive, const ExtractLimits& limits)
      : file_(archive.string()), limits_(limits) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ImportError("FMU '" + file_ + "': " + what);
  }
  [[noreturn]] void fail(const Entry& e, const std::string& what) const {
    fail("entry '" + e.name + "' " + what);
  }

  void open() {
    std::error_code ec;
    const fs::file_status st = fs::status(file_, ec);
    if (ec || !fs::exists(st)) throw ImportError("FMU '" + file_ + "' does not exist");
    if (!fs::is_regular_file(st)) throw ImportError("FMU '" + file_ + "' is not a regular file");
    archive_bytes_ = fs::file_size(file_, ec);
    if (ec) throw ImportError("FMU '" + file_ + "': cannot read its size: " + ec.message());
    int err = 0;
    // Names and sizes come from the central directory only, which is what is checked below.
    // (ZIP_CHECKCONS, a comparison with the local headers, refuses the archives that CMake's
    // own zip writer makes: data descriptors.)
    zip_.reset(zip_open(file_.c_str(), ZIP_RDONLY, &err));
    if (!zip_) {
      zip_error_t ze;
      zip_error_init_with_code(&ze, err);
      const std::string why = zip_error_strerror(&ze);
      zip_error_fini(&ze);
      throw ImportError("FMU '" + file_ + "' is not a readable zip archive: " + why);
    }
  }

  // Checks every entry before anything is written.
  void check() {
    const zip_int64_t n = zip_get_num_entries(zip_.get(), 0);
    if (n < 0) fail("cannot count the entries: " + std::string(zip_strerror(zip_.get())));
    if (static_cast<std::uint64_t>(n) > limits_.max_entries) {
      fail("has " + std::to_string(n) + " entries, more than the limit of " +
           std::to_string(limits_.max_entries));
    }
    std::set<fs::path> files, folders, names;
    std::uint64_t total = 0;
    for (zip_int64_t i = 0; i < n; ++i) {
      Entry e = describe(static_cast<zip_uint64_t>(i));
      if (!names.insert(e.relative).second) {
        fail(e, "appears twice in the archive (as '" + e.relative.string() + "')");
      }
      for (fs::path p = e.relative.parent_path(); !p.empty(); p = p.parent_path()) {
        if (files.count(p)) fail(e, "needs '" + p.string() + "' as a folder, but it is a file");
        folders.insert(p);
      }
      if (e.directory) {
        if (files.count(e.relative))
          fail(e, "is a folder, but an earlier entry is a file of that name");
        folders.insert(e.relative);
      } else {
        if (folders.count(e.relative)) fail(e, "is a file, but another entry needs it as a folder");
        files.insert(e.relative);
      }
      if (e.size > limits_.max_entry_bytes) {
        fail(e, "expands to " + bytes(e.size) + ", more than the limit of " +
                    bytes(limits_.max_entry_bytes) + " per entry");
      }
      total += e.size;
      if (total > limits_.max_total_bytes) {
        fail("expands to more than the limit of " + bytes(limits_.max_total_bytes) +
             " (at entry '" + e.name + "')");
      }
      entries_.push_back(std::move(e));
    }
    check_ratio(total);
    if (!files.count("modelDescription.xml")) fail("has no modelDescription.xml at its root");
  }

  // The data of one checked entry, in memory (the declared size bounds what is read).
  std::string read(const std::string& name) const {
    for (const Entry& e : entries_) {
      if (e.directory || e.relative != fs::path(name)) continue;
      std::unique_ptr<zip_file_t, ZipFileCloser> in(zip_fopen_index(zip_.get(), e.index, 0));
      if (!in) fail(e, "cannot be read: " + std::string(zip_strerror(zip_.get())));
      std::string data(static_cast<std::size_t>(e.size), '\0');
      std::uint64_t got_total = 0;
      for (;;) {
        char extra = 0;
        char* at = got_total < e.size ? data.data() + got_total : &extra;
        const zip_uint64_t room = got_total < e.size ? e.size - got_total : 1;
        const zip_int64_t got = zip_fread(in.get(), at, room);
        if (got < 0) fail(e, "is corrupt: " + std::string(zip_file_strerror(in.get())));
        if (got == 0) break;
        got_total += static_cast<std::uint64_t>(got);
        if (got_total > e.size)
          fail(e, "holds more data than its declared size of " + std::to_string(e.size) + " bytes");
      }
      if (got_total != e.size)
        fail(e, "holds " + std::to_string(got_total) + " bytes, its header says " + std::to_string(e.size));
      return data;
    }
    fail("has no entry '" + name + "'");
  }

  void extract(const fs::path& destination) {
    try {
      fs::create_directories(destination);
      std::vector<char> buffer(1 << 16);
      std::uint64_t total = 0;
      for (const Entry& e : entries_) {
        const fs::path out = destination / e.relative;
        if (e.directory) {
          fs::create_directories(out);
          continue;
        }
        fs::create_directories(out.parent_path());
        std::unique_ptr<zip_file_t, ZipFileCloser> in(zip_fopen_index(zip_.get(), e.index, 0));
        if (!in) fail(e, "cannot be read: " + std::string(zip_strerror(zip_.get())));
        // O_EXCL and O_NOFOLLOW: never write through something that is already there.
        Fd fd(::open(out.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644));
        if (fd.get() < 0) fail("cannot create " + out.string() + ": " + std::strerror(errno));
        std::uint64_t written = 0;
        for (;;) {
          const zip_int64_t got = zip_fread(in.get(), buffer.data(), buffer.size());
          if (got < 0) fail(e, "is corrupt: " + std::string(zip_file_strerror(in.get())));
          if (got == 0) break;
          written += static_cast<std::uint64_t>(got);
          total += static_cast<std::uint64_t>(got);
          // The declared sizes were checked; the data must keep to them.
          if (written > e.size)
            fail(e,
                 "holds more data than its declared size of " + std::to_string(e.size) + " bytes");
          if (total > limits_.max_total_bytes)
            fail("expands to more than the limit of " + bytes(limits_.max_total_bytes));
          write_all(fd.get(), buffer.data(), static_cast<std::size_t>(got), out);
        }
        if (written != e.size) {
          fail(e, "holds " + std::to_string(written) + " bytes, its header says " +
                      std::to_string(e.size));
        }
        if (::close(fd.release()) != 0)
          fail("cannot write " + out.string() + ": " + std::strerror(errno));
      }
    } catch (const fs::filesystem_error& x) {
      fail(std::string("cannot extract: ") + x.what());
    }
  }

 private:
  Entry describe(zip_uint64_t i) const {
    Entry e;
    e.index = i;
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(zip_.get(), i, 0, &st) != 0 || !(st.valid & ZIP_STAT_NAME) ||
        st.name == nullptr) {
      fail("entry " + std::to_string(i) + " is unreadable: " + zip_strerror(zip_.get()));
    }
    e.name = st.name;
    if (!(st.valid & ZIP_STAT_SIZE)) fail(e, "has no size");
    e.size = st.size;
    if (e.name.empty()) fail("entry " + std::to_string(i) + " has an empty name");
    if (e.name.find('\\') != std::string::npos) {
      fail(e, "has a backslash in its name (zip paths are separated by '/')");
    }
    if (e.name.front() == '/')
      fail(e, "has an absolute path, it would be written outside the archive's folder");
    const fs::path raw(e.name);
    for (const fs::path& part : raw) {
      if (part == "..")
        fail(e, "has a '..' component, it would be written outside the archive's folder");
    }
    e.directory = e.name.back() == '/';
    fs::path normal = raw.lexically_normal();
    if (!normal.empty() && !normal.has_filename()) normal = normal.parent_path();  // "a/b/"
    if (normal.empty() || normal == ".") fail(e, "names no file or folder");
    e.relative = normal;

    zip_uint8_t opsys = 0;
    zip_uint32_t attributes = 0;
    if (zip_file_get_external_attributes(zip_.get(), i, 0, &opsys, &attributes) != 0) {
      fail(e, "has unreadable attributes: " + std::string(zip_strerror(zip_.get())));
    }
    if (opsys == ZIP_OPSYS_UNIX) {
      // The high 16 bits hold the Unix st_mode (APPNOTE 4.4.15 and Info-ZIP's convention).
      const unsigned type = (attributes >> 16) & S_IFMT;
      if (type == S_IFLNK) fail(e, "is a symbolic link; an FMU may hold only files and folders");
      if (type == S_IFDIR) e.directory = true;
      if (type != 0 && type != S_IFREG && type != S_IFDIR) {
        fail(e, "is a special file (mode " + std::to_string(type) +
                    "); an FMU may hold only files and folders");
      }
    }
    if (e.directory && e.size != 0)
      fail(e, "is a folder with " + std::to_string(e.size) + " bytes of data");
    return e;
  }

  void check_ratio(std::uint64_t total) const {
    if (total <= limits_.ratio_floor_bytes) return;
    const double ratio = static_cast<double>(total) /
                         static_cast<double>(std::max<std::uint64_t>(archive_bytes_, 1));
    if (ratio > limits_.max_ratio) {
      fail("expands " + std::to_string(static_cast<long long>(ratio)) + " times (" + bytes(total) +
           " from " + bytes(archive_bytes_) + "), more than the limit of " +
           std::to_string(static_cast<long long>(limits_.max_ratio)) +
           " times: refused as a zip bomb");
    }
  }

  void write_all(int fd, const char* data, std::size_t size, const fs::path& out) const {
    while (size > 0) {
      const ssize_t n = ::write(fd, data, size);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail("cannot write " + out.string() + ": " + std::strerror(errno));
      data += n;
      size -= static_cast<std::size_t>(n);
    }
  }

  std::string file_;
  ExtractLimits limits_;
  std::unique_ptr<zip_t, ZipCloser> zip_;
  std::uint64_t archive_bytes_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace

std::string read_archive_entry(const fs::path& archive, const std::string& name, const ExtractLimits& limits) {
  Extractor x(archive, limits);
  x.open();
  x.check();
  return x.read(name);
}

void extract_archive(const fs::path& archive, const fs::path& destination,
                     const ExtractLimits& limits) {
  Extractor x(archive, limits);
  x.open();
  x.check();
  x.extract(destination);
}

}  // namespace mowersim::import
