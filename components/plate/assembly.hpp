// Assembly of the plate's sparse stiffness and mass matrices from MITC4 elements.
#pragma once

#include <vector>

#include "components/core/structure.hpp"
#include "components/plate/mesh.hpp"

namespace mowersim::plate {

// Assembles K and M (full symmetric storage, both triangles) over all mesh nodes, 6 DOF per
// node in the core order ux uy uz rx ry rz; no damping; dof names "n<i>.<ux..rz>".
// Throws std::invalid_argument for a bad spec or a degenerate element.
core::StructuralModel assemble(const PlateSpec& spec, const PlateMesh& mesh);

// The sub-matrix A(keep, keep) for sorted or unsorted DOF indices `keep` (order kept).
core::SparseMatrix restrict_dofs(const core::SparseMatrix& a, const std::vector<int>& keep);

// Names of the six DOF of a node, in order.
inline constexpr const char* kDofSuffix[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};

}  // namespace mowersim::plate
