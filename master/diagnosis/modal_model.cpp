#include "master/diagnosis/modal_model.hpp"

#include <algorithm>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "master/coupling/modal.hpp"

namespace mowersim::diagnosis {

namespace {
using coupling::SparseMatrix;

struct Pair {
  Complex s;
  Eigen::VectorXcd right, left;  // left: y with y^T (A - s E) = 0
};
}  // namespace

ModalModel modal_model(const coupling::Descriptor& d, double fcut_hz) {
  coupling::SparseModalOptions options;
  options.fmax_hz = fcut_hz;
  coupling::SparseModalStats right_stats;
  const std::vector<coupling::Mode> right = coupling::sparse_modes(d, options, &right_stats);
  coupling::Descriptor dt;
  dt.num_states = d.num_states;
  dt.num_multipliers = d.num_multipliers;
  dt.e = d.e.transpose();
  dt.a = d.a.transpose();
  // The transposed pencil has the same eigenvalues: ask at once for the count that covered the
  // band on the right (the growth from 40 had cost the left side 484 of its 722 operations on
  // the MTR 122 to 400 Hz).
  coupling::SparseModalOptions left_options = options;
  left_options.initial_count = std::max(options.initial_count, right_stats.requested);
  const std::vector<coupling::Mode> left = coupling::sparse_modes(dt, left_options);

  ModalModel model;
  model.fcut_hz = fcut_hz;
  model.shift = options.shift;
  const Eigen::MatrixXd b = Eigen::MatrixXd(d.b), c = Eigen::MatrixXd(d.c);
  std::vector<Pair> pairs;
  std::vector<bool> used(left.size(), false);
  const coupling::SparseMatrix e = d.e;
  const double band = 2 * std::numbers::pi * fcut_hz;
  for (const auto& r : right) {
    if (r.rigid) {
      // Zero modes (rolling, wheel spin): left out, the vertical probes do not see them.
      ++model.num_rigid;
      continue;
    }
    // The left partner: among the left eigenvalues within 1e-3 |s|, the vector most aligned
    // with phi through E (close modes of a symmetric frame are told apart by their shapes).
    int best = -1;
    double align = -1.0;
    const double tol = 1e-3 * std::max(1.0, std::abs(r.eigenvalue));
    const Eigen::VectorXcd ephi = e.cast<Complex>() * r.shape;
    for (std::size_t j = 0; j < left.size(); ++j) {
      if (used[j] || left[j].rigid) continue;
      if (std::abs(left[j].eigenvalue - r.eigenvalue) > tol) continue;
      const double a = std::abs(left[j].shape.dot(ephi.conjugate())) / left[j].shape.norm();
      if (a > align) best = static_cast<int>(j), align = a;
    }
    if (best < 0) {
      // The last eigenvalues near |s| = band may be found on one side only: they are outside
      // the part of the model that matters, leave them to the residual.
      if (std::abs(r.eigenvalue) > 0.95 * band) continue;
      throw std::runtime_error("diagnosis: the eigenvalue " + std::to_string(r.eigenvalue.real()) +
                               (r.eigenvalue.imag() >= 0 ? "+" : "") +
                               std::to_string(r.eigenvalue.imag()) +
                               "j has no left eigenvector (a defective pencil in the band)");
    }
    used[best] = true;
    pairs.push_back({r.eigenvalue, r.shape, left[best].shape});
  }
  int k = 0;
  for (const auto& p : pairs) k += std::abs(p.s.imag()) > 0.0 ? 2 : 1;
  const int n = static_cast<int>(d.a.rows());
  model.s.resize(k);
  model.phi.resize(n, k);
  model.left.resize(k, n);
  int col = 0;
  for (const auto& p : pairs) {
    const Complex norm = p.left.transpose() * (e.cast<Complex>() * p.right);
    if (std::abs(norm) == 0.0) throw std::runtime_error("diagnosis: a mode with y^T E phi = 0");
    const Eigen::RowVectorXcd y = p.left.transpose() / norm;
    model.s[col] = p.s;
    model.phi.col(col) = p.right;
    model.left.row(col) = y;
    ++col;
    if (std::abs(p.s.imag()) > 0.0) {
      model.s[col] = std::conj(p.s);
      model.phi.col(col) = p.right.conjugate();
      model.left.row(col) = y.conjugate();
      ++col;
    }
  }
  // Bi-orthonormal: Y^T E Phi = I. For distinct eigenvalues the normalization above gives it
  // (to rounding). The vectors of a repeated eigenvalue (equal modes of a symmetric structure,
  // the three translations of a body on an isotropic mount) are any bases of its right and left
  // eigenspaces, paired one by one above; M^-1 Y^T makes them dual to each other (without it
  // the sum counts such a mode's response several times).
  const Eigen::MatrixXcd dual = model.left * (e.cast<Complex>() * model.phi);
  model.left = dual.partialPivLu().solve(model.left);
  model.c_phi = c.cast<Complex>() * model.phi;
  model.left_b = model.left * b.cast<Complex>();
  // R = C (s0 E - A)^-1 B - sum_k (C phi_k)(y_k^T B) / (s0 - s_k)
  const coupling::ShiftedPencilSolver solver(d, model.shift);
  const Eigen::MatrixXd x = -solver.solve(b);
  Eigen::MatrixXcd modal = Eigen::MatrixXcd::Zero(c.rows(), b.cols());
  for (int i = 0; i < k; ++i) {
    modal += model.c_phi.col(i) * model.left_b.row(i) / (model.shift - model.s[i]);
  }
  model.residual = (c * x).cast<Complex>() - modal;
  return model;
}

Eigen::MatrixXcd project(const ModalModel& model, const SparseMatrix& dx) {
  return model.left * (dx.cast<Complex>() * model.phi);
}

Eigen::MatrixXcd project(const ModalModel& model, const Eigen::VectorXd& u,
                         const Eigen::RowVectorXd& v) {
  const Eigen::VectorXcd lu = model.left * u.cast<Complex>();
  const Eigen::RowVectorXcd vp = v.cast<Complex>() * model.phi;
  return lu * vp;
}

Complex ModalResponse::at(int o, int i, double omega) const {
  Complex h = residual(o, i);
  const Complex jw(0.0, omega);
  for (int k = 0; k < poles.size(); ++k) h += c_modal(o, k) * b_modal(k, i) / (jw - poles[k]);
  return h;
}

ModalResponse modify(const ModalModel& model, const std::vector<ReducedTerm>& terms,
                     const std::vector<double>& p, int level, const Eigen::VectorXd& output_gain) {
  std::vector<std::pair<const ReducedTerm*, double>> weighted;
  for (const auto& t : terms) weighted.emplace_back(&t, t.coefficient(p, level));
  return modify(model, weighted, output_gain);
}

ModalResponse modify(const ModalModel& model,
                     const std::vector<std::pair<const ReducedTerm*, double>>& weighted,
                     const Eigen::VectorXd& output_gain) {
  const int k = static_cast<int>(model.s.size());
  Eigen::MatrixXcd er = Eigen::MatrixXcd::Identity(k, k);
  Eigen::MatrixXcd ar = model.s.asDiagonal();
  bool changed = false;
  for (const auto& [t, c] : weighted) {
    if (c == 0.0) continue;
    changed = true;
    (t->on_e ? er : ar) += c * t->matrix;
  }
  ModalResponse r;
  const Eigen::VectorXd gain =
      output_gain.size() ? output_gain : Eigen::VectorXd::Ones(model.c_phi.rows());
  r.residual = gain.cast<Complex>().asDiagonal() * model.residual;
  if (!changed) {
    r.poles = model.s;
    r.c_modal = gain.cast<Complex>().asDiagonal() * model.c_phi;
    r.b_modal = model.left_b;
    r.vectors = Eigen::MatrixXcd::Identity(k, k);
    return r;
  }
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(er);
  const Eigen::MatrixXcd m = lu.solve(ar);
  if (!m.allFinite()) throw std::runtime_error("diagnosis: the modified mass pencil is singular");
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(m);
  if (es.info() != Eigen::Success) throw std::runtime_error("diagnosis: eigen-solution failed");
  r.poles = es.eigenvalues();
  r.vectors = es.eigenvectors();
  // (jw E_r - A_r)^-1 = X (jw - D)^-1 X^-1 E_r^-1
  const Eigen::MatrixXcd xinv_erinv_b =
      Eigen::PartialPivLU<Eigen::MatrixXcd>(r.vectors).solve(lu.solve(model.left_b));
  r.c_modal = gain.cast<Complex>().asDiagonal() * model.c_phi * r.vectors;
  r.b_modal = xinv_erinv_b;
  return r;
}

}  // namespace mowersim::diagnosis
