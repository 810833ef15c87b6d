// A system of components as read from an SSP 1.0 system structure (.ssd) with mowersim's
// joint annotation: what the coupling algorithms assemble. Plain data; the reader
// (master/system/ssd_reader) fills it and names the file and line of every item.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mowersim::system {

struct ParameterValue {
  enum class Kind { real, boolean, string };
  std::string name;
  Kind kind = Kind::real;
  double real = 0.0;
  bool boolean = false;
  std::string string;
  std::filesystem::path file;  // the .ssd or .ssv that set it
  int line = 0;                // in that file
};

struct ComponentSpec {
  std::string name;
  std::filesystem::path fmu;  // absolute path of the .fmu
  std::vector<ParameterValue> parameters;
  int line = 0;
};

// A mechanical port of a component, or the ground (component empty).
struct PortRef {
  std::string component;
  std::string port;
  bool is_ground() const { return component.empty(); }
};

// Joints (docs/coupling.md, ../shared/COUPLING.md). Points a and b need not coincide: the
// offset r_ab between the reference positions of the two ports makes a fixed joint a rigid
// offset. For a joint to the ground, b is the ground at a's reference position.
enum class JointType { fixed, spherical, revolute, rod, bushing };

// The type's name as the mechanics annotation writes it (docs/ssd.md).
inline const char* joint_type_name(JointType t) {
  switch (t) {
    case JointType::fixed:
      return "fixed";
    case JointType::spherical:
      return "spherical";
    case JointType::revolute:
      return "revolute";
    case JointType::rod:
      return "rod";
    case JointType::bushing:
      return "bushing";
  }
  return "?";
}

struct JointSpec {
  std::string name;
  JointType type = JointType::fixed;
  PortRef a, b;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  // revolute: unit axis; rod: unused (a->b)
  Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();  // bushing
  Eigen::Matrix<double, 6, 6> damping = Eigen::Matrix<double, 6, 6>::Zero();    // bushing
  int line = 0;
};

// A measuring point: the motion of a port projected on a unit direction (a laser vibrometer).
struct ProbeSpec {
  std::string name;  // P1 .. P6
  PortRef at;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  // Calibration factor of the sensor: the probe reads gain * (d . u). 1 for a calibrated sensor;
  // the diagnosis (docs/diagnosis.md) fits it as the cause sensor_gain.
  double gain = 1.0;
  int line = 0;
};

// An SSP signal connection between a component output and another component's input.
struct SignalConnection {
  std::string from_component, from_variable, to_component, to_variable;
  int line = 0;
};

struct SystemSpec {
  std::string name;
  std::filesystem::path file;  // the .ssd
  std::vector<ComponentSpec> components;
  std::vector<JointSpec> joints;
  std::vector<ProbeSpec> probes;
  std::vector<SignalConnection> connections;
  bool gravity = true;  // sets every component's Boolean parameter "gravity"
};

}  // namespace mowersim::system
