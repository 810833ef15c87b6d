// Generates an FMU's modelDescription.xml (FMI 2.0, section 2.2) from a model's variable table
// and Jacobian pattern. The generated text is the only description of the FMU: the build writes
// it into the archive and into modelDescriptions/, and the GUID is a hash of the text.
#pragma once

#include <string>

#include "components/core/model.hpp"

namespace mowersim::fmu {

struct FmuInfo {
  std::string identifier;   // modelIdentifier and modelName, e.g. "Tire"
  std::string description;  // one sentence
};

// Value reference of table variable i is i (unique across types); its ScalarVariable index in
// the XML is i + 1. The model must have been declared and set up with its default parameters.
// The GUID is derived from everything else in the text, so the same table always gives the same
// GUID and any change of the table gives another. Throws std::runtime_error for a unit that has
// no definition in the unit table.
std::string model_description_xml(const FmuInfo& info, const core::Model& model,
                                  const core::VariableTable& table);

// The guid="..." attribute value of a description made by model_description_xml.
std::string guid_of(const std::string& xml);

}  // namespace mowersim::fmu
