#include "components/rigid_body/rigid_body.hpp"
#include "fmus/adapter/binding.hpp"

namespace mowersim::fmu {
const Binding kBinding{
    "RigidBody", "Rigid body, 6 DOF in small motion about its reference pose, with 8 ports",
    [](const core::ModelContext&) -> std::unique_ptr<core::Model> { return std::make_unique<rigid_body::RigidBody>(); }};
}  // namespace mowersim::fmu
