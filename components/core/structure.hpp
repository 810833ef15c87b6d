// Common currency of the structural components: sparse mass, damping and stiffness matrices
// over a DOF vector, with the reference coordinates of the nodes that own the first DOFs.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

namespace mowersim::core {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Number of DOF of one structural node: ux uy uz rx ry rz (m, rad), vehicle axes x forward,
// y left, z up, small motion about the reference configuration.
inline constexpr int kNodeDofs = 6;

// Linear structure M q'' + C q' + K q = f. The DOF of node i are 6i .. 6i+5 in the order
// ux uy uz rx ry rz; DOF past 6 * nodes.size() are generalized (e.g. Craig-Bampton modal)
// coordinates without a position. Units: M in kg (kg m, kg m^2 for rotations), K in N/m
// (N, N m/rad), C in N s/m (likewise).
struct StructuralModel {
  SparseMatrix mass;
  SparseMatrix stiffness;
  SparseMatrix damping;                // may be empty (0 x 0): no damping
  std::vector<Eigen::Vector3d> nodes;  // reference coordinates, m
  std::vector<std::string> dof_names;  // one per DOF, e.g. "n3.uz" or "mode7"

  int num_dofs() const { return static_cast<int>(mass.rows()); }
};

}  // namespace mowersim::core
