// The parts of an FMI 2.0 modelDescription.xml that the master uses, read with pugixml.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fmus/fmi2/fmi2_types.h"

namespace mowersim::import {

enum class VariableType { real, integer, boolean, string, enumeration };

struct ScalarVariable {
  std::string name;
  fmi2ValueReference value_reference = 0;
  VariableType type = VariableType::real;
  std::string causality = "local";      // parameter, calculatedParameter, input, output, local, independent
  std::string variability = "continuous";
  std::string initial;                  // may be empty
  std::string unit;
  std::string description;
  std::optional<double> start;          // Real, Integer, Boolean (as 0/1)
  std::optional<std::string> start_string;
  int derivative_of = 0;                // 1-based index of the state, 0 if not a derivative
  int line = 0;                         // line in modelDescription.xml
};

struct Unknown {
  int index = 0;                 // 1-based ScalarVariable index
  bool has_dependencies = false;  // attribute present
  std::vector<int> dependencies;  // 1-based indices
};

struct ModelDescription {
  std::string fmi_version;
  std::string model_name;
  std::string guid;
  std::string me_identifier;  // empty if no ModelExchange element
  std::string cs_identifier;  // empty if no CoSimulation element
  bool provides_directional_derivative = false;
  bool can_get_and_set_fmu_state = false;
  // <CoSimulation canInterpolateInputs maxOutputDerivativeOrder>: whether fmi2SetRealInputDerivatives
  // (order 1) is honoured by fmi2DoStep.
  bool can_interpolate_inputs = false;
  // canBeInstantiatedOnlyOncePerProcess of <ModelExchange> or <CoSimulation>.
  bool only_once_per_process = false;
  int number_of_event_indicators = 0;
  std::vector<ScalarVariable> variables;
  std::vector<Unknown> outputs, derivatives, initial_unknowns;
  std::map<std::string, int> by_name;  // name -> 0-based position in variables

  // Throws std::out_of_range naming the variable and the model.
  const ScalarVariable& variable(const std::string& name) const;
  // 0-based positions of the continuous states, in the order of <Derivatives>.
  std::vector<int> states() const;
};

// Parses a modelDescription.xml. Throws ImportError with the file name and line for malformed
// XML, a missing or invalid required attribute, or an inconsistent ModelStructure.
ModelDescription read_model_description(const std::filesystem::path& file);
// The same from the text of a model description; `file` names it in the messages.
ModelDescription parse_model_description(const std::string& text, const std::filesystem::path& file);

}  // namespace mowersim::import
