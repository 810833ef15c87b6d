// Craig-Bampton component mode synthesis (Craig & Bampton, AIAA J. 6 (1968) 1313-1319):
// interface nodes kept as physical DOF, interior represented by static constraint modes plus
// a truncated set of fixed-interface normal modes.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "components/core/structure.hpp"

namespace mowersim::plate {

struct CraigBamptonResult {
  // Reduced model: DOF = 6 per interface node (ux uy uz rx ry rz, in the given node order),
  // then the modal coordinates q_1..q_n (mass-normalised fixed-interface modes, so their
  // mass block is I and their stiffness block diag(omega_k^2)). nodes = interface node
  // coordinates, dof_names "<name>.ux" ... and "mode<k>". Dense blocks stored as sparse
  // (the exact zero block K_bm is not stored).
  core::StructuralModel reduced;
  Eigen::VectorXd fixed_interface_omega2;  // omega_k^2 of the retained modes, (rad/s)^2
  // Reduction basis T (full DOF x reduced DOF) in the full model's DOF order, so that
  // u_full = T q_reduced; only filled when asked for (it is dense).
  Eigen::MatrixXd basis;
  double seconds_constraint_modes = 0.0;  // CHOLMOD factorization + solves
  double seconds_normal_modes = 0.0;      // Lanczos
  double seconds_projection = 0.0;        // reduced M, K
};

// Reduces `full` onto the interface nodes `interface_nodes` (indices into full.nodes, distinct)
// named `interface_names` (same length), keeping `num_modes` >= 0 fixed-interface modes.
//   Psi = -K_ii^-1 K_ib  (static condensation, sparse Cholesky)
//   K_ii Phi = M_ii Phi Omega^2 (lowest num_modes, shift-invert Lanczos)
//   T = [I 0; Psi Phi],  K_r = T^T K T,  M_r = T^T M T.
// Throws std::invalid_argument for bad indices or sizes, std::runtime_error if K_ii is not
// positive definite (the interface does not fix the rigid-body motion) or Lanczos fails.
CraigBamptonResult craig_bampton(const core::StructuralModel& full,
                                 const std::vector<int>& interface_nodes,
                                 const std::vector<std::string>& interface_names, int num_modes,
                                 bool keep_basis = false);

}  // namespace mowersim::plate
