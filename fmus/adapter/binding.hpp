// What one FMU adds to the generic layer: its identifier, a sentence, and a factory. Each
// fmus/bindings/<name>.cpp defines kBinding; the build generates kGuid from the description.
#pragma once

#include <memory>

#include "components/core/model.hpp"

namespace mowersim::fmu {

struct Binding {
  const char* identifier;
  const char* description;
  // Makes the model; `context.resource_dir` is the FMU's resources folder (may be empty).
  std::unique_ptr<core::Model> (*create)(const core::ModelContext& context);
};

extern const Binding kBinding;
extern const char* const kGuid;

}  // namespace mowersim::fmu
