// Named outputs: Real variables of a component that are not port quantities (the Shaker's force
// cell `force`, its coil force `drive_force`), recorded by the coupling algorithms at their
// output times together with the probes (StrongCoupling::sample, CoSimulation::sample).
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "master/coupling/assembly.hpp"

namespace mowersim::coupling {

struct NamedOutput {
  int subsystem = 0;     // index in Assembly::subsystems()
  std::string variable;  // the component's variable name, e.g. "force"
  std::string label;     // "<component>.<variable>"
};

// What the algorithms record at one output time.
struct OutputSample {
  double time = 0.0;               // s
  Eigen::VectorXd probe_motion;    // per probe: displacement along its direction, m (or rad)
  Eigen::VectorXd probe_velocity;  // per probe: velocity along its direction, m/s (or rad/s)
  Eigen::VectorXd named;           // per NamedOutput, in its unit
};

// "<component>.<variable>" as a NamedOutput of `assembly` (the variable is checked when it is
// first read). Throws std::runtime_error naming the text and the components there are.
inline NamedOutput named_output(const Assembly& assembly, const std::string& label) {
  const auto dot = label.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == label.size()) {
    throw std::runtime_error("named output '" + label + "': give <component>.<variable>");
  }
  const std::string component = label.substr(0, dot);
  std::string names;
  const auto& subs = assembly.subsystems();
  for (std::size_t s = 0; s < subs.size(); ++s) {
    if (subs[s]->name() == component) {
      return NamedOutput{static_cast<int>(s), label.substr(dot + 1), label};
    }
    names += (names.empty() ? "" : ", ") + subs[s]->name();
  }
  throw std::runtime_error("named output '" + label + "': no component '" + component +
                           "' (components: " + names + ")");
}

}  // namespace mowersim::coupling
