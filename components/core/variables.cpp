#include "components/core/variables.hpp"

#include <stdexcept>

namespace mowersim::core {

Variable& VariableTable::add(Variable v) {
  for (const Variable& existing : variables_) {
    if (existing.name == v.name) {
      throw std::logic_error("variable '" + v.name + "' declared twice");
    }
  }
  variables_.push_back(std::move(v));
  return variables_.back();
}

Variable& VariableTable::parameter(const std::string& name, double& ref, const std::string& unit,
                                   const std::string& description) {
  Variable v;
  v.name = name;
  v.unit = unit;
  v.description = description;
  v.real = &ref;
  v.start = ref;
  return add(std::move(v));
}

Variable& VariableTable::parameter(const std::string& name, bool& ref,
                                   const std::string& description) {
  Variable v;
  v.name = name;
  v.description = description;
  v.type = Type::boolean;
  v.boolean = &ref;
  v.boolean_start = ref;
  return add(std::move(v));
}

Variable& VariableTable::parameter(const std::string& name, std::string& ref,
                                   const std::string& description) {
  Variable v;
  v.name = name;
  v.description = description;
  v.type = Type::string;
  v.string = &ref;
  v.string_start = ref;
  return add(std::move(v));
}

Variable& VariableTable::calculated(const std::string& name, double& ref, const std::string& unit,
                                    const std::string& description) {
  Variable v;
  v.name = name;
  v.unit = unit;
  v.description = description;
  v.causality = Causality::calculated_parameter;
  v.real = &ref;
  v.start = ref;
  return add(std::move(v));
}

int VariableTable::state(const std::string& name, const std::string& unit,
                         const std::string& derivative_unit, const std::string& description) {
  Variable s;
  s.name = name;
  s.unit = unit;
  s.description = description;
  s.causality = Causality::local;
  s.variability = Variability::continuous;
  s.role = Role::state;
  s.index = num_states_;
  add(std::move(s));
  Variable d;
  d.name = "der(" + name + ")";
  d.unit = derivative_unit;
  d.description = "Time derivative of " + name;
  d.causality = Causality::local;
  d.variability = Variability::continuous;
  d.role = Role::derivative;
  d.index = num_states_;
  add(std::move(d));
  return num_states_++;
}

int VariableTable::input(const std::string& name, const std::string& unit,
                         const std::string& description) {
  Variable v;
  v.name = name;
  v.unit = unit;
  v.description = description;
  v.causality = Causality::input;
  v.variability = Variability::continuous;
  v.role = Role::input;
  v.index = num_inputs_;
  add(std::move(v));
  return num_inputs_++;
}

int VariableTable::output(const std::string& name, const std::string& unit,
                          const std::string& description) {
  Variable v;
  v.name = name;
  v.unit = unit;
  v.description = description;
  v.causality = Causality::output;
  v.variability = Variability::continuous;
  v.role = Role::output;
  v.index = num_outputs_;
  add(std::move(v));
  return num_outputs_++;
}

void VariableTable::port(Port& port, const std::string& description) {
  static const char* kMotion[] = {"x", "y", "z", "rx", "ry", "rz"};
  static const char* kMotionUnit[] = {"m", "m", "m", "rad", "rad", "rad"};
  static const char* kVelocity[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  static const char* kVelocityUnit[] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
  static const char* kWrench[] = {"fx", "fy", "fz", "mx", "my", "mz"};
  static const char* kWrenchUnit[] = {"N", "N", "N", "N.m", "N.m", "N.m"};
  static const char* kAxis[] = {"x", "y", "z"};
  const std::string& p = port.name;
  for (int i = 0; i < 3; ++i) {
    calculated(p + "." + kAxis[i] + "0", port.position[i], "m",
               std::string("Reference position of port ") + p + " along " + kAxis[i]);
  }
  port.input_offset = num_inputs_;
  for (int i = 0; i < 6; ++i) {
    input(p + "." + kWrench[i], kWrenchUnit[i],
          std::string(i < 3 ? "Force" : "Moment") + " applied at " + description + " about/along " +
              kAxis[i % 3]);
  }
  port.output_offset = num_outputs_;
  for (int i = 0; i < 6; ++i) {
    output(p + "." + kMotion[i], kMotionUnit[i],
           std::string(i < 3 ? "Displacement" : "Rotation") + " of " + description + " along/about " +
               kAxis[i % 3]);
  }
  for (int i = 0; i < 6; ++i) {
    output(p + "." + kVelocity[i], kVelocityUnit[i],
           std::string(i < 3 ? "Velocity" : "Angular velocity") + " of " + description +
               " along/about " + kAxis[i % 3]);
  }
}

const Variable& VariableTable::find(const std::string& name) const {
  for (const Variable& v : variables_) {
    if (v.name == name) return v;
  }
  throw std::out_of_range("no variable named '" + name + "'");
}

}  // namespace mowersim::core
