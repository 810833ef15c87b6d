// The beam FMU; MOWERSIM_BEAM_ELEMENTS (default 48) fixes the number of elements at build time,
// MOWERSIM_BEAM_SPARSE (default 0) the lumped mass and its sparse Jacobian pattern
// (beam_model.hpp).
#include "components/beam/beam_model.hpp"
#include "fmus/adapter/binding.hpp"

#ifndef MOWERSIM_BEAM_ELEMENTS
#define MOWERSIM_BEAM_ELEMENTS 48
#endif
#ifndef MOWERSIM_BEAM_SPARSE
#define MOWERSIM_BEAM_SPARSE 0
#endif
#ifndef MOWERSIM_BEAM_IDENTIFIER
#define MOWERSIM_BEAM_IDENTIFIER "TimoshenkoBeam"
#endif

namespace mowersim::fmu {
const Binding kBinding{
    MOWERSIM_BEAM_IDENTIFIER,
    "Longeron: straight thin-walled rectangular steel tube of 3D Timoshenko beam elements",
    [](const core::ModelContext&) -> std::unique_ptr<core::Model> {
      return std::make_unique<beam::TimoshenkoBeamModel>(MOWERSIM_BEAM_ELEMENTS,
                                                         MOWERSIM_BEAM_SPARSE != 0);
    }};
}  // namespace mowersim::fmu
