#include "master/coupling/subsystem.hpp"

#include <stdexcept>

namespace mowersim::coupling {

int Subsystem::port_index(const std::string& port) const {
  const auto& p = ports();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].name == port) return static_cast<int>(i);
  }
  std::string known;
  for (const auto& q : p) known += (known.empty() ? "" : ", ") + q.name;
  throw std::runtime_error("subsystem '" + name() + "' has no port '" + port + "' (ports: " +
                           known + ")");
}

}  // namespace mowersim::coupling
