#include "components/tire/tire.hpp"
#include "fmus/adapter/binding.hpp"

namespace mowersim::fmu {
const Binding kBinding{
    "Tire",
    "Rigid wheel on a radial linear spring and damper to the ground, with lift-off",
    [](const core::ModelContext&) -> std::unique_ptr<core::Model> { return std::make_unique<tire::Tire>(); }};
}  // namespace mowersim::fmu
