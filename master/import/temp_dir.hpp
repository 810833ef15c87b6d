// A temporary directory removed with everything in it when its owner goes (RAII, move-only).
#pragma once

#include <filesystem>
#include <string>

namespace mowersim::import {

class TempDir {
 public:
  // Creates a fresh directory under the system temporary path; throws std::runtime_error.
  explicit TempDir(const std::string& prefix = "mowersim");
  ~TempDir();
  TempDir(TempDir&& other) noexcept;
  TempDir& operator=(TempDir&& other) noexcept;
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace mowersim::import
