// Small dense helpers for the beam tests: restriction of the assembled matrices to a DOF subset
// (supports, one bending plane), generalized eigen-solutions and their residuals.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <utility>
#include <vector>

#include "components/core/structure.hpp"

namespace mowersim::beam::testing {

// DOF indices 6 i + c for every node i < num_nodes and component c in `components`
// (0..5 = ux uy uz rx ry rz), except the (node, component) pairs in `removed` (supports).
inline std::vector<int> select_dofs(int num_nodes, const std::vector<int>& components,
                                    const std::vector<std::pair<int, int>>& removed = {}) {
  std::vector<int> dofs;
  for (int node = 0; node < num_nodes; ++node) {
    for (int c : components) {
      if (std::find(removed.begin(), removed.end(), std::make_pair(node, c)) == removed.end()) {
        dofs.push_back(core::kNodeDofs * node + c);
      }
    }
  }
  return dofs;
}

inline Eigen::MatrixXd restrict_to(const core::SparseMatrix& matrix, const std::vector<int>& dofs) {
  const Eigen::MatrixXd dense(matrix);
  const int n = static_cast<int>(dofs.size());
  Eigen::MatrixXd result(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) result(i, j) = dense(dofs[i], dofs[j]);
  }
  return result;
}

struct Modes {
  Eigen::VectorXd eigenvalues;  // omega^2, (rad/s)^2, ascending
  Eigen::MatrixXd shapes;       // one column per eigenvalue
};

// K phi = omega^2 M phi solved as M phi = mu (K + shift M) phi, omega^2 = 1/mu - shift. In this
// inverted form the dense solver's absolute error (machine epsilon times the largest mu) falls
// on the lowest modes with relative size, so the low frequencies keep ~12 digits even for
// 96-element meshes whose K/M spectrum spans 1e9. shift (rad/s)^2 > 0 is needed when K is
// singular (free-free); 0 otherwise.
inline Modes solve_modes(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m, double shift) {
  const Eigen::MatrixXd shifted = k + shift * m;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(m, shifted);
  const Eigen::VectorXd mu = solver.eigenvalues();  // ascending mu = descending omega^2
  const int n = static_cast<int>(mu.size());
  Modes modes;
  modes.eigenvalues.resize(n);
  modes.shapes.resize(n, n);
  for (int i = 0; i < n; ++i) {
    modes.eigenvalues(i) = 1.0 / mu(n - 1 - i) - shift;
    modes.shapes.col(i) = solver.eigenvectors().col(n - 1 - i);
  }
  return modes;
}

// ||K phi - omega^2 M phi|| / ||K phi|| of mode i (meaningful for flexible modes only).
inline double eigen_residual(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m, const Modes& modes,
                             int i) {
  const Eigen::VectorXd phi = modes.shapes.col(i);
  const Eigen::VectorXd k_phi = k * phi;
  return (k_phi - modes.eigenvalues(i) * (m * phi)).norm() / k_phi.norm();
}

}  // namespace mowersim::beam::testing
