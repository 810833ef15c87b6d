#include "components/plate/craig_bampton.hpp"

#include <chrono>
#include <set>
#include <stdexcept>

#include "components/plate/assembly.hpp"
#include "components/plate/cholmod_solver.hpp"
#include "components/plate/modes.hpp"

namespace mowersim::plate {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Dense block A(rows, cols) of a sparse matrix (column-major storage).
Eigen::MatrixXd dense_block(const core::SparseMatrix& a, const std::vector<int>& rows,
                            const std::vector<int>& cols) {
  std::vector<int> row_map(a.rows(), -1);
  for (std::size_t i = 0; i < rows.size(); ++i) row_map[rows[i]] = static_cast<int>(i);
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(rows.size(), cols.size());
  for (std::size_t j = 0; j < cols.size(); ++j) {
    for (core::SparseMatrix::InnerIterator it(a, cols[j]); it; ++it) {
      if (row_map[it.row()] >= 0) block(row_map[it.row()], j) = it.value();
    }
  }
  return block;
}

Eigen::MatrixXd symmetric_part(const Eigen::MatrixXd& a) { return 0.5 * (a + a.transpose()); }

}  // namespace

CraigBamptonResult craig_bampton(const core::StructuralModel& full,
                                 const std::vector<int>& interface_nodes,
                                 const std::vector<std::string>& interface_names, int num_modes,
                                 bool keep_basis) {
  const int n_nodes = static_cast<int>(full.nodes.size());
  const int n = full.num_dofs();
  if (full.stiffness.rows() != n || full.stiffness.cols() != n || full.mass.cols() != n ||
      n != core::kNodeDofs * n_nodes) {
    throw std::invalid_argument("craig_bampton: K, M and nodes must describe 6 DOF per node");
  }
  if (interface_nodes.empty() || interface_nodes.size() != interface_names.size()) {
    throw std::invalid_argument(
        "craig_bampton: need at least one interface node and one name per node");
  }
  std::set<int> seen;
  for (int node : interface_nodes) {
    if (node < 0 || node >= n_nodes || !seen.insert(node).second) {
      throw std::invalid_argument("craig_bampton: interface node " + std::to_string(node) +
                                  " out of range or repeated");
    }
  }
  std::vector<int> b_dofs, i_dofs;
  std::vector<char> is_boundary(n, 0);
  for (int node : interface_nodes) {
    for (int k = 0; k < core::kNodeDofs; ++k) {
      b_dofs.push_back(core::kNodeDofs * node + k);
      is_boundary[b_dofs.back()] = 1;
    }
  }
  for (int d = 0; d < n; ++d) {
    if (!is_boundary[d]) i_dofs.push_back(d);
  }
  const int nb = static_cast<int>(b_dofs.size());
  const int ni = static_cast<int>(i_dofs.size());
  if (num_modes < 0 || num_modes >= ni) {
    throw std::invalid_argument("craig_bampton: num_modes must be in [0, " + std::to_string(ni) +
                                ")");
  }

  CraigBamptonResult result;
  // Constraint modes: unit displacement of each interface DOF, interior statically condensed.
  auto t0 = Clock::now();
  const core::SparseMatrix k_ii = restrict_dofs(full.stiffness, i_dofs);
  const core::SparseMatrix m_ii = restrict_dofs(full.mass, i_dofs);
  const Eigen::MatrixXd k_ib = dense_block(full.stiffness, i_dofs, b_dofs);
  const Eigen::MatrixXd m_ib = dense_block(full.mass, i_dofs, b_dofs);
  const Eigen::MatrixXd k_bb = dense_block(full.stiffness, b_dofs, b_dofs);
  const Eigen::MatrixXd m_bb = dense_block(full.mass, b_dofs, b_dofs);
  const auto factor = detail::factorize(k_ii, "the interior stiffness K_ii");
  const Eigen::MatrixXd psi = -factor->solve(k_ib);
  result.seconds_constraint_modes = seconds_since(t0);

  // Fixed-interface normal modes. K_ii is positive definite, so the shift is 0.
  t0 = Clock::now();
  Eigen::MatrixXd phi(ni, 0);
  if (num_modes > 0) {
    const Modes modes = solve_modes(k_ii, m_ii, num_modes, 0.0);
    phi = modes.shapes;
    result.fixed_interface_omega2 = modes.omega2;
  }
  result.seconds_normal_modes = seconds_since(t0);

  // Projection T^T K T and T^T M T by blocks.
  t0 = Clock::now();
  const int nr = nb + num_modes;
  Eigen::MatrixXd k_r = Eigen::MatrixXd::Zero(nr, nr);
  Eigen::MatrixXd m_r = Eigen::MatrixXd::Zero(nr, nr);
  const Eigen::MatrixXd m_ii_psi = m_ii * psi;
  // Guyan block: K_bb + K_bi Psi (the cross terms cancel because K_ii Psi = -K_ib).
  k_r.topLeftCorner(nb, nb) = symmetric_part(k_bb + k_ib.transpose() * psi);
  m_r.topLeftCorner(nb, nb) = symmetric_part(m_bb + psi.transpose() * m_ib +
                                             m_ib.transpose() * psi + psi.transpose() * m_ii_psi);
  if (num_modes > 0) {
    // K_bm = Psi^T K_ii Phi + K_bi Phi = 0 exactly; K_mm = Phi^T K_ii Phi = Omega^2.
    k_r.bottomRightCorner(num_modes, num_modes) =
        result.fixed_interface_omega2.asDiagonal().toDenseMatrix();
    const Eigen::MatrixXd m_bm = (m_ib + m_ii_psi).transpose() * phi;
    m_r.topRightCorner(nb, num_modes) = m_bm;
    m_r.bottomLeftCorner(num_modes, nb) = m_bm.transpose();
    m_r.bottomRightCorner(num_modes, num_modes) = symmetric_part(phi.transpose() * (m_ii * phi));
  }
  result.reduced.stiffness = k_r.sparseView(1.0, 0.0);
  result.reduced.mass = m_r.sparseView(1.0, 0.0);
  for (std::size_t a = 0; a < interface_nodes.size(); ++a) {
    result.reduced.nodes.push_back(full.nodes[interface_nodes[a]]);
    for (int k = 0; k < core::kNodeDofs; ++k) {
      result.reduced.dof_names.push_back(interface_names[a] + "." + kDofSuffix[k]);
    }
  }
  for (int k = 0; k < num_modes; ++k) {
    result.reduced.dof_names.push_back("mode" + std::to_string(k + 1));
  }
  if (keep_basis) {
    result.basis = Eigen::MatrixXd::Zero(n, nr);
    for (int j = 0; j < nb; ++j) result.basis(b_dofs[j], j) = 1.0;
    for (int r = 0; r < ni; ++r) {
      result.basis.row(i_dofs[r]).head(nb) = psi.row(r);
      if (num_modes > 0) result.basis.row(i_dofs[r]).tail(num_modes) = phi.row(r);
    }
  }
  result.seconds_projection = seconds_since(t0);
  return result;
}

}  // namespace mowersim::plate
