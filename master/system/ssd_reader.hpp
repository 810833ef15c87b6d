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

// Reads the system of `ssd` (SSP 1.0, with its .ssv files and the org.mowersim.mechanics
// annotation; docs/ssd.md) and checks it against the model description of every FMU it names:
// component sources are resolved relative to the folder of the .ssd. The result names each
// FMU by its absolute path, gives each component its parameter values (one entry per variable,
// the last binding winning) and the joints, probes, signal connections and gravity switch.
// Throws SystemError naming the .ssd or .ssv and the line for: unreadable or malformed XML,
// a missing required element or attribute, unknown components, connectors, parameters or
// ports, a wrong parameter type, a unit that differs from the FMU variable's, a connection
// between different units or not from an output to an input, an FMU that does not exist or
// cannot be read, an unknown joint type, a zero or non-unit axis or direction, duplicate
// names, and SSP features that mowersim does not support (nested systems, parameter
// mappings, connection transformations, system-level connectors).
SystemSpec read_ssd(const std::filesystem::path& ssd);

}  // namespace mowersim::system
