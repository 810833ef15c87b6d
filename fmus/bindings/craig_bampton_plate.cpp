#include "components/plate/cb_plate_model.hpp"
#include "fmus/adapter/binding.hpp"

namespace mowersim::fmu {
const Binding kBinding{
    "CraigBamptonPlate",
    "Central plate of the MTR 122: Craig-Bampton reduced shell model, 20 interface ports",
    [](const core::ModelContext& c) -> std::unique_ptr<core::Model> {
      return std::make_unique<plate::CraigBamptonPlateModel>(c.resource_dir);
    }};
}  // namespace mowersim::fmu
