#include "components/shaker/shaker.hpp"

#include "fmus/adapter/binding.hpp"

namespace mowersim::fmu {
const Binding kBinding{
    "Shaker",
    "Electrodynamic shaker: swept or stepped sine force along a direction at port armature, "
    "with armature mass and suspension",
    [](const core::ModelContext&) -> std::unique_ptr<core::Model> {
      return std::make_unique<shaker::Shaker>();
    }};
}  // namespace mowersim::fmu
