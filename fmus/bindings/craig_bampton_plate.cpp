#include "components/plate/cb_plate_model.hpp"
#include "fmus/adapter/binding.hpp"

// Variants with another resource (components/plate/CMakeLists.txt) set their own identifier.
#ifndef MOWERSIM_PLATE_IDENTIFIER
#define MOWERSIM_PLATE_IDENTIFIER "CraigBamptonPlate"
#endif

namespace mowersim::fmu {
const Binding kBinding{
    MOWERSIM_PLATE_IDENTIFIER,
    "Central plate of the MTR 122: Craig-Bampton reduced shell model, 20 interface ports",
    [](const core::ModelContext& c) -> std::unique_ptr<core::Model> {
      return std::make_unique<plate::CraigBamptonPlateModel>(c.resource_dir);
    }};
}  // namespace mowersim::fmu
