#include "master/system/ssd_reader.hpp"

namespace mowersim::system {

SystemError::SystemError(const std::filesystem::path& file, int line, const std::string& message)
    : std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + message),
      file_(file),
      line_(line),
      message_(message) {}

SystemSpec read_ssd(const std::filesystem::path& ssd) {
  throw SystemError(ssd, 0, "the SSD reader is being written");
}

}  // namespace mowersim::system
