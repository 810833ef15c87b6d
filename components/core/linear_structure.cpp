#include "components/core/linear_structure.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <Eigen/Eigenvalues>
#include <limits>
#include <numbers>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

namespace mowersim::core {

void LinearStructureModel::declare_structure(VariableTable& table,
                                             const std::vector<std::string>& dof_names,
                                             const std::vector<std::string>& dof_units,
                                             std::vector<Port>& ports,
                                             const std::vector<std::string>& port_descriptions,
                                             bool may_damp) {
  num_dofs_ = static_cast<int>(dof_names.size());
  may_damp_ = may_damp;
  ports_ = &ports;
  for (int i = 0; i < num_dofs_; ++i) {
    table.state("q." + dof_names[i], dof_units[i], dof_units[i] + "/s",
                "Displacement of DOF " + dof_names[i]);
  }
  for (int i = 0; i < num_dofs_; ++i) {
    table.state("v." + dof_names[i], dof_units[i] + "/s", dof_units[i] + "/s2",
                "Velocity of DOF " + dof_names[i]);
  }
  for (std::size_t k = 0; k < ports.size(); ++k) table.port(ports[k], port_descriptions[k]);
}

void LinearStructureModel::declare_modal_cutoff(VariableTable& table) {
  table
      .parameter("cs_modal_cutoff", modal_cutoff_hz_, "Hz",
                 "Co-simulation steps: modes above this frequency take their quasi-static "
                 "response (0: the Nyquist frequency 1/(2h) of each step; 1e30: resolve all)")
      .range(0.0, std::numeric_limits<double>::infinity());
}

void LinearStructureModel::declare_numerical_damping(VariableTable& table) {
  table
      .parameter("damping_cutoff", damping_cutoff_hz_, "Hz",
                 "Numerical damping C = 2/w_c^3 K M^-1 K, w_c = 2 pi damping_cutoff: modal "
                 "damping ratio (f/damping_cutoff)^3, over-damps the modes above it (0: none)")
      .range(0.0, std::numeric_limits<double>::infinity());
}

namespace {

using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// Node-level adjacency (which nodes' DOF an entry couples) of a matrix over node DOF.
std::vector<std::vector<bool>> node_graph(const SparseMatrix& a, int num_nodes) {
  std::vector<std::vector<bool>> g(num_nodes, std::vector<bool>(num_nodes, false));
  for (int c = 0; c < a.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(a, c); it; ++it) {
      if (it.value() != 0.0) g[it.row() / kNodeDofs][c / kNodeDofs] = true;
    }
  }
  return g;
}

// The rows x cols matrix `values` restricted to the pattern `keep(row, col)`, explicit zeros
// kept where the pattern is set.
template <class Keep>
RowMajorMatrix in_pattern(const Eigen::MatrixXd& values, Keep keep) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < values.rows(); ++i) {
    for (int j = 0; j < values.cols(); ++j) {
      if (keep(i, j)) t.emplace_back(i, j, values(i, j));
    }
  }
  RowMajorMatrix m(values.rows(), values.cols());
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

// The sparse matrix `values` on a pattern given per node: row i holds the columns
// `columns[i / kNodeDofs]` (sorted or not), explicit zeros where `values` has none; entries of
// `values` outside the pattern are dropped.
RowMajorMatrix in_node_pattern(const SparseMatrix& values, const std::vector<std::vector<int>>& columns) {
  const RowMajorMatrix v = values;
  std::vector<double> row(v.cols(), 0.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int r = 0; r < v.rows(); ++r) {
    for (RowMajorMatrix::InnerIterator it(v, r); it; ++it) row[it.col()] = it.value();
    for (int c : columns[r / kNodeDofs]) t.emplace_back(r, c, row[c]);
    for (RowMajorMatrix::InnerIterator it(v, r); it; ++it) row[it.col()] = 0.0;
  }
  RowMajorMatrix m(v.rows(), v.cols());
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

}  // namespace

void LinearStructureModel::assemble(StructuralModel structure, std::vector<SparseMatrix> port_maps,
                                    double gravity_m_s2, InverseMassPattern inverse_mass) {
  const int n = num_dofs_;
  if (structure.num_dofs() != n || structure.stiffness.rows() != n ||
      structure.stiffness.cols() != n) {
    std::ostringstream msg;
    msg << "structure has " << structure.num_dofs() << " DOF, the model declared " << n;
    throw std::logic_error(msg.str());
  }
  const int num_nodes = static_cast<int>(structure.nodes.size());
  const bool node_blocks = inverse_mass == InverseMassPattern::kNodeBlocks;
  if (node_blocks) {
    if (n != kNodeDofs * num_nodes) {
      throw std::logic_error("InverseMassPattern::kNodeBlocks: " + std::to_string(n) + " DOF for " +
                             std::to_string(num_nodes) + " nodes");
    }
    for (int c = 0; c < structure.mass.outerSize(); ++c) {
      for (SparseMatrix::InnerIterator it(structure.mass, c); it; ++it) {
        if (it.value() != 0.0 && it.row() / kNodeDofs != c / kNodeDofs) {
          throw std::logic_error("InverseMassPattern::kNodeBlocks: mass entry (" +
                                 std::to_string(it.row()) + ", " + std::to_string(c) +
                                 ") couples two nodes");
        }
      }
    }
  }
  const int nu = static_cast<int>(ports_->size()) * kPortInputs;
  const bool stiff = structure.stiffness.nonZeros() > 0;
  const double w_c = 2.0 * std::numbers::pi * damping_cutoff_hz_;
  if (damping_cutoff_hz_ > 0.0 && !may_damp_)
    throw std::logic_error("damping_cutoff needs a structure declared may_damp");
  if (!node_blocks) {
    // Dense M^-1: every block full (as far as K, C, T are non-zero at all).
    const Eigen::MatrixXd m = Eigen::MatrixXd(structure.mass);
    Eigen::LLT<Eigen::MatrixXd> llt(m);
    if (llt.info() != Eigen::Success) {
      throw InvalidParameter("mass matrix is not positive definite (check masses and inertias)");
    }
    const Eigen::MatrixXd minv = llt.solve(Eigen::MatrixXd::Identity(n, n));
    const Eigen::MatrixXd k = Eigen::MatrixXd(structure.stiffness);
    const Eigen::MatrixXd minv_k = minv * k;
    if (damping_cutoff_hz_ > 0.0) {
      const Eigen::MatrixXd c_num = (2.0 / (w_c * w_c * w_c)) * (k * minv_k);
      const SparseMatrix c_sparse = c_num.sparseView();
      structure.damping =
          structure.damping.rows() == n ? SparseMatrix(structure.damping + c_sparse) : c_sparse;
    }
    const bool damped = structure.damping.rows() == n;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, nu);
    for (std::size_t p = 0; p < ports_->size(); ++p) {
      b.middleCols((*ports_)[p].input_offset, kPortInputs) =
          minv * Eigen::MatrixXd(port_maps[p].transpose());
    }
    a_q_ = in_pattern(-minv_k, [&](int, int) { return stiff; });
    if (may_damp_) {
      a_v_ = in_pattern(damped ? Eigen::MatrixXd(-minv * Eigen::MatrixXd(structure.damping))
                               : Eigen::MatrixXd::Zero(n, n),
                        [](int, int) { return true; });
    }
    b_ = in_pattern(b, [](int, int) { return true; });
  } else {
    // Node-block M^-1, inverted block by block, and every product sparse: the cost grows with
    // the number of nodes, not its cube (a 480-element beam took 40 s to set up densely).
    std::vector<Eigen::Triplet<double>> tm;
    for (int i = 0; i < num_nodes; ++i) {
      const Eigen::Matrix<double, kNodeDofs, kNodeDofs> block =
          Eigen::MatrixXd(structure.mass.block(kNodeDofs * i, kNodeDofs * i, kNodeDofs, kNodeDofs));
      Eigen::LLT<Eigen::Matrix<double, kNodeDofs, kNodeDofs>> llt(block);
      if (llt.info() != Eigen::Success) {
        throw InvalidParameter("mass matrix is not positive definite (check masses and inertias)");
      }
      const Eigen::Matrix<double, kNodeDofs, kNodeDofs> inv =
          llt.solve(Eigen::Matrix<double, kNodeDofs, kNodeDofs>::Identity());
      for (int r = 0; r < kNodeDofs; ++r)
        for (int c = 0; c < kNodeDofs; ++c)
          if (inv(r, c) != 0.0) tm.emplace_back(kNodeDofs * i + r, kNodeDofs * i + c, inv(r, c));
    }
    SparseMatrix minv(n, n);
    minv.setFromTriplets(tm.begin(), tm.end());
    const SparseMatrix minv_k = minv * structure.stiffness;
    if (damping_cutoff_hz_ > 0.0) {
      const SparseMatrix c_num = (2.0 / (w_c * w_c * w_c)) * SparseMatrix(structure.stiffness * minv_k);
      structure.damping =
          structure.damping.rows() == n ? SparseMatrix(structure.damping + c_num) : c_num;
    }
    const bool damped = structure.damping.rows() == n;
    SparseMatrix b(n, nu);
    {
      std::vector<Eigen::Triplet<double>> tb;
      for (std::size_t p = 0; p < ports_->size(); ++p) {
        const SparseMatrix mt = minv * SparseMatrix(port_maps[p].transpose());
        for (int c = 0; c < mt.outerSize(); ++c)
          for (SparseMatrix::InnerIterator it(mt, c); it; ++it)
            tb.emplace_back(it.row(), (*ports_)[p].input_offset + c, it.value());
      }
      b.setFromTriplets(tb.begin(), tb.end());
    }
    // Declared patterns: row i couples to the DOF of every node that node(i) couples to in K
    // (for -M^-1 K), in K M^-1 K (for -M^-1 C: Rayleigh and numerical damping alike, whatever
    // their current values), and to the inputs of the ports acting on node(i)'s DOF.
    const auto k_graph = node_graph(structure.stiffness, num_nodes);
    std::vector<std::vector<int>> k_cols(num_nodes), damp_cols(num_nodes), port_cols(num_nodes);
    std::vector<std::vector<int>> neighbours(num_nodes);
    for (int i = 0; i < num_nodes; ++i)
      for (int j = 0; j < num_nodes; ++j)
        if (k_graph[i][j]) neighbours[i].push_back(j);
    auto node_dofs = [](const std::vector<int>& nodes) {
      std::vector<int> cols;
      for (int j : nodes)
        for (int d = 0; d < kNodeDofs; ++d) cols.push_back(kNodeDofs * j + d);
      return cols;
    };
    const auto c_graph = damped ? node_graph(structure.damping, num_nodes)
                                : std::vector<std::vector<bool>>(num_nodes, std::vector<bool>(num_nodes, false));
    for (int i = 0; i < num_nodes; ++i) {
      k_cols[i] = node_dofs(neighbours[i]);
      std::vector<bool> reach(num_nodes, false);  // K M^-1 K: two K-steps; C's own pattern
      reach[i] = true;
      for (int l : neighbours[i])
        for (int j : neighbours[l]) reach[j] = true;
      for (int j = 0; j < num_nodes; ++j) reach[j] = reach[j] || c_graph[i][j];
      std::vector<int> nodes;
      for (int j = 0; j < num_nodes; ++j)
        if (reach[j]) nodes.push_back(j);
      damp_cols[i] = node_dofs(nodes);
    }
    // Port inputs acting on each node: from the pattern of T_k^T.
    for (std::size_t p = 0; p < ports_->size(); ++p) {
      const SparseMatrix tt = port_maps[p].transpose();
      for (int c = 0; c < tt.outerSize(); ++c) {
        for (SparseMatrix::InnerIterator it(tt, c); it; ++it) {
          auto& cols = port_cols[it.row() / kNodeDofs];
          const int col = (*ports_)[p].input_offset + c;
          if (std::find(cols.begin(), cols.end(), col) == cols.end()) cols.push_back(col);
        }
      }
    }
    a_q_ = in_node_pattern(SparseMatrix(-minv_k), k_cols);
    if (may_damp_) {
      a_v_ = in_node_pattern(damped ? SparseMatrix(-(minv * structure.damping)) : SparseMatrix(n, n),
                             damp_cols);
    }
    b_ = in_node_pattern(b, port_cols);
  }
  dense_ = !node_blocks;
  a_q_dense_ = dense_ ? Eigen::MatrixXd(a_q_) : Eigen::MatrixXd();
  a_v_dense_ = dense_ && may_damp_ ? Eigen::MatrixXd(a_v_) : Eigen::MatrixXd();
  b_dense_ = dense_ ? Eigen::MatrixXd(b_) : Eigen::MatrixXd();
  Eigen::VectorXd e_z = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < structure.nodes.size(); ++i) e_z[kNodeDofs * i + 2] = 1.0;
  g_ = -gravity_m_s2 * e_z;  // M^-1 (-g M e_z)

  // Jacobian with the structural pattern: rows [q'; v'; y], columns [q; v; u].
  const int ny = static_cast<int>(ports_->size()) * kPortOutputs;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) t.emplace_back(i, n + i, 1.0);
  auto add_block = [&t, n](const RowMajorMatrix& block, int col0) {
    for (int r = 0; r < block.outerSize(); ++r) {
      for (RowMajorMatrix::InnerIterator it(block, r); it; ++it) {
        t.emplace_back(n + r, col0 + it.col(), it.value());
      }
    }
  };
  add_block(a_q_, 0);
  if (may_damp_) add_block(a_v_, n);
  add_block(b_, 2 * n);
  for (std::size_t p = 0; p < ports_->size(); ++p) {
    const int row0 = 2 * n + (*ports_)[p].output_offset;
    const SparseMatrix& tk = port_maps[p];
    for (int c = 0; c < tk.outerSize(); ++c) {
      for (SparseMatrix::InnerIterator it(tk, c); it; ++it) {
        t.emplace_back(row0 + it.row(), it.col(), it.value());
        t.emplace_back(row0 + 6 + it.row(), n + it.col(), it.value());
      }
    }
  }
  jacobian_.resize(2 * n + ny, 2 * n + nu);
  jacobian_.setFromTriplets(t.begin(), t.end());

  // The modes of the exact co-simulation step are computed on its first use (modal_data):
  // a dense generalized eigen-solution that model exchange, statics and linearization never
  // need (it was a third of the time `mowersim modes` spent loading the vehicle).
  modal_computed_ = false;
  modal_ok_ = false;
  cached_h_ = -1.0;
  prepared_cut_ = -1.0;
  structure_ = std::move(structure);
  port_maps_ = std::move(port_maps);
  {
    std::vector<Eigen::Triplet<double>> t;
    for (std::size_t k = 0; k < port_maps_.size(); ++k) {
      for (int c = 0; c < port_maps_[k].outerSize(); ++c) {
        for (SparseMatrix::InnerIterator it(port_maps_[k], c); it; ++it) {
          t.emplace_back(static_cast<int>(6 * k + it.row()), c, it.value());
        }
      }
    }
    stacked_ports_.resize(static_cast<int>(6 * port_maps_.size()), num_dofs_);
    stacked_ports_.setFromTriplets(t.begin(), t.end());
  }
}

void LinearStructureModel::modal_data() const {
  modal_computed_ = true;
  modal_ok_ = false;
  const int n = num_dofs_;
  const Eigen::MatrixXd m(structure_.mass);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(
      Eigen::MatrixXd(structure_.stiffness), m);
  if (ges.info() != Eigen::Success) return;
  phi_ = ges.eigenvectors();
  omega2_ = ges.eigenvalues().cwiseMax(0.0);
  const Eigen::MatrixXd c_modal =
      structure_.damping.rows() == n
          ? Eigen::MatrixXd(phi_.transpose() * Eigen::MatrixXd(structure_.damping) * phi_)
          : Eigen::MatrixXd::Zero(n, n);
  modal_c_ = c_modal.diagonal();
  // Proportional if the off-diagonal modal damping is negligible against the diagonal scale.
  const double scale = std::max(c_modal.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  const double off =
      (c_modal - Eigen::MatrixXd(c_modal.diagonal().asDiagonal())).cwiseAbs().maxCoeff();
  modal_ok_ = off <= 1e-9 * scale;
  phi_t_m_ = phi_.transpose() * m;
  // Phi^T M M^-1 T^T = Phi^T T^T, per port.
  const int nu = static_cast<int>(ports_->size()) * kPortInputs;
  modal_b_.resize(n, nu);
  for (std::size_t p = 0; p < ports_->size(); ++p) {
    modal_b_.middleCols((*ports_)[p].input_offset, kPortInputs) =
        phi_.transpose() * Eigen::MatrixXd(port_maps_[p].transpose());
  }
  modal_g_ = phi_t_m_ * g_;
}

void LinearStructureModel::prepare_step(double h) const {
  const int n = num_dofs_;
  if (h != cached_h_) {
    cached_exp_.resize(n);
    for (int i = 0; i < n; ++i) {
      Eigen::Matrix4d a;
      a << 0.0, 1.0, 0.0, 0.0,                  //
          -omega2_[i], -modal_c_[i], 1.0, 0.0,  //
          0.0, 0.0, 0.0, 1.0,                   //
          0.0, 0.0, 0.0, 0.0;
      cached_exp_[i] = (a * h).exp();
    }
    cached_h_ = h;
    prepared_cut_ = -1.0;
  }
  const double w_cut =
      modal_cutoff_hz_ > 0.0 ? 2.0 * std::numbers::pi * modal_cutoff_hz_ : std::numbers::pi / h;
  if (w_cut == prepared_cut_) return;
  prepared_cut_ = w_cut;
  int d = 0;
  while (d < n && !(omega2_[d] > w_cut * w_cut)) ++d;
  dynamic_count_ = d;
  collective_ = false;
  if (!allow_collective_ || d == n) return;
  // One lag for all, to rounding (c_i is a product with the modes: its error is ~1e-16 of
  // beta w_max^2, so relative 1e-9 on tau leaves a wide margin).
  double tau_min = std::numeric_limits<double>::infinity(), tau_max = 0.0;
  for (int i = d; i < n; ++i) {
    const double tau = std::max(modal_c_[i], 0.0) / omega2_[i];
    tau_min = std::min(tau_min, tau);
    tau_max = std::max(tau_max, tau);
  }
  if (tau_max - tau_min > 1e-9 * tau_max) return;
  collective_ = true;
  collective_tau_ = 0.5 * (tau_min + tau_max);
  const int q = n - d;
  phi_d_ = phi_.leftCols(d);
  phi_d_t_m_ = phi_t_m_.topRows(d);
  b_d_ = modal_b_.topRows(d);
  const Eigen::VectorXd inv_w2 = omega2_.tail(q).cwiseInverse();
  const Eigen::MatrixXd phi_q_scaled = phi_.rightCols(q) * inv_w2.asDiagonal();
  g_t_ = phi_q_scaled * modal_b_.bottomRows(q);
  g_gravity_ = phi_q_scaled * modal_g_.tail(q);
}

bool LinearStructureModel::advance_exact(double h, const Eigen::VectorXd& u,
                                         const Eigen::VectorXd& du, Eigen::VectorXd& x) const {
  if (!modal_computed_) modal_data();
  if (!modal_ok_) return false;
  const int n = num_dofs_;
  prepare_step(h);
  const int d = dynamic_count_;
  const Eigen::VectorXd rate_in = du.size() ? du : Eigen::VectorXd::Zero(u.size());
  // The dynamic modes: each q_i'' + c_i q_i' + w_i^2 q_i = p_i + p'_i s through the
  // exponential of its augmented matrix.
  const auto dynamic = [&](const Eigen::VectorXd& eta, const Eigen::VectorXd& eta_dot,
                           const Eigen::VectorXd& p, const Eigen::VectorXd& dp, Eigen::VectorXd& eta1,
                           Eigen::VectorXd& eta_dot1) {
    for (int i = 0; i < d; ++i) {
      const Eigen::Matrix4d& e = cached_exp_[i];
      eta1[i] = e(0, 0) * eta[i] + e(0, 1) * eta_dot[i] + e(0, 2) * p[i] + e(0, 3) * dp[i];
      eta_dot1[i] = e(1, 0) * eta[i] + e(1, 1) * eta_dot[i] + e(1, 2) * p[i] + e(1, 3) * dp[i];
    }
  };
  if (collective_) {
    const Eigen::VectorXd eta = phi_d_t_m_ * x.head(n), eta_dot = phi_d_t_m_ * x.tail(n);
    const Eigen::VectorXd p = b_d_ * u + modal_g_.head(d), dp = b_d_ * rate_in;
    Eigen::VectorXd eta1(d), eta_dot1(d);
    dynamic(eta, eta_dot, p, dp, eta1, eta_dot1);
    // The inertia-free part (see the header): its start, its lagging response to the load at
    // s = 0, and the decay of the difference.
    const double tau = collective_tau_;
    const Eigen::VectorXd start = x.head(n) - phi_d_ * eta;
    const Eigen::VectorXd rate = g_t_ * rate_in;
    const Eigen::VectorXd lagging = g_t_ * u + g_gravity_ - tau * rate;
    const double decay = tau > 0.0 ? std::exp(-h / tau) : 0.0;
    const Eigen::VectorXd off = (start - lagging) * decay;
    x.head(n) = phi_d_ * eta1 + lagging + h * rate + off;
    x.tail(n) = phi_d_ * eta_dot1 + rate - (tau > 0.0 ? Eigen::VectorXd(off / tau) : Eigen::VectorXd::Zero(n));
    return true;
  }
  const Eigen::VectorXd eta = phi_t_m_ * x.head(n);
  const Eigen::VectorXd eta_dot = phi_t_m_ * x.tail(n);
  const Eigen::VectorXd p = modal_b_ * u + modal_g_;
  const Eigen::VectorXd dp = modal_b_ * rate_in;
  Eigen::VectorXd eta1(n), eta_dot1(n);
  dynamic(eta, eta_dot, p, dp, eta1, eta_dot1);
  for (int i = d; i < n; ++i) {  // inertia-free (see the header)
    // c eta' + w^2 eta = p + p' s, exact over the step: eta follows the load with the lag
    // tau = c / w^2 (beta for stiffness-proportional damping, whatever the mode), and a start
    // off that response decays as exp(-s / tau). Dropping c here took the damping of every
    // mode above the cut-off out of the coupled response: the co-simulated sweep of the MTR
    // 122 had its frame modes 3 to 5 dB sharper than the strong coupling's (docs/coupling.md).
    const double tau = modal_c_[i] > 0.0 ? modal_c_[i] / omega2_[i] : 0.0;
    const double start = (p[i] - dp[i] * tau) / omega2_[i];  // the lagging response at s = 0
    const double decay = tau > 0.0 ? std::exp(-h / tau) : 0.0;
    eta1[i] = start + dp[i] * h / omega2_[i] + (eta[i] - start) * decay;
    eta_dot1[i] = dp[i] / omega2_[i] - (tau > 0.0 ? (eta[i] - start) * decay / tau : 0.0);
  }
  x.head(n) = phi_ * eta1;
  x.tail(n) = phi_ * eta_dot1;
  return true;
}

void LinearStructureModel::derivatives(double, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                       Eigen::Ref<Eigen::VectorXd> dx) const {
  const int n = num_dofs_;
  dx.head(n) = x.tail(n);
  if (dense_) {
    dx.tail(n).noalias() = a_q_dense_ * x.head(n) + b_dense_ * u + g_;
    if (may_damp_) dx.tail(n).noalias() += a_v_dense_ * x.tail(n);
    return;
  }
  dx.tail(n) = a_q_ * x.head(n) + b_ * u + g_;
  if (may_damp_) dx.tail(n) += a_v_ * x.tail(n);
}

void LinearStructureModel::outputs(double, const Eigen::VectorXd& x, const Eigen::VectorXd&,
                                   Eigen::Ref<Eigen::VectorXd> y) const {
  const int n = num_dofs_;
  const Eigen::VectorXd motion = stacked_ports_ * x.head(n), velocity = stacked_ports_ * x.tail(n);
  for (std::size_t k = 0; k < ports_->size(); ++k) {
    const int o = (*ports_)[k].output_offset;
    y.segment<6>(o) = motion.segment<6>(static_cast<Eigen::Index>(6 * k));
    y.segment<6>(o + 6) = velocity.segment<6>(static_cast<Eigen::Index>(6 * k));
  }
}

Eigen::SparseMatrix<double> LinearStructureModel::jacobian(double, const Eigen::VectorXd&,
                                                           const Eigen::VectorXd&) const {
  return jacobian_;
}

}  // namespace mowersim::core
