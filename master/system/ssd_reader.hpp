// Reader of SSP 1.0 system structure descriptions (.ssd, with .ssv parameter sets) and of
// mowersim's mechanics annotation (joints, probes, gravity); schema in docs/ssd.md.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "master/system/system_spec.hpp"

namespace mowersim::system {

// Every problem found in a system description. what() is "<file>:<line>: <message>" where file
// is the .ssd or .ssv at fault and line the line of the offending element (0 if none applies).
class SystemError : public std::runtime_error {
 public:
  SystemError(const std::filesystem::path& file, int line, const std::string& message);
  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::filesystem::path file_;
  int line_;
  std::string message_;
};

// Reads `ssd` and validates it against the model descriptions of its FMUs.
SystemSpec read_ssd(const std::filesystem::path& ssd);

}  // namespace mowersim::system
