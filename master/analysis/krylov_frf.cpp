#include "master/analysis/krylov_frf.hpp"

#include <Eigen/Dense>
#include <Eigen/KLUSupport>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "master/analysis/frf_detail.hpp"
#include "master/coupling/equilibration.hpp"

namespace mowersim::analysis {

namespace {

using Complex = std::complex<double>;
using coupling::SparseMatrix;

// Dr (sigma E - A) Dc at a real shift sigma, Dr and Dc from Ruiz's equilibration of
// |A| + |sigma| |E| (coupling/equilibration.hpp): one KLU factorization, solves with one step of
// iterative refinement (as the modes' shift-invert operator, coupling/modal.cpp).
class ScaledPencil {
 public:
  explicit ScaledPencil(const coupling::Descriptor& d) : d_(d) {}
  // Factors sigma E - A; false if KLU finds it singular.
  bool factorize(double sigma) {
    const SparseMatrix magnitude =
        SparseMatrix(d_.a.cwiseAbs()) + std::abs(sigma) * SparseMatrix(d_.e.cwiseAbs());
    scaling_ = coupling::equilibrate(magnitude);
    const auto dr = scaling_.dr.asDiagonal();
    const auto dc = scaling_.dc.asDiagonal();
    e_ = dr * d_.e * dc;
    k_ = sigma * e_ - SparseMatrix(dr * d_.a * dc);
    k_.makeCompressed();
    lu_.compute(k_);
    return lu_.info() == Eigen::Success;
  }
  const SparseMatrix& e() const { return e_; }
  const coupling::Scaled& scaling() const { return scaling_; }
  // (sigma E - A)^-1 b, equilibrated.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const {
    Eigen::VectorXd y = lu_.solve(b);
    const Eigen::VectorXd r = b - k_ * y;
    y += lu_.solve(r);
    return y;
  }

 private:
  const coupling::Descriptor& d_;
  coupling::Scaled scaling_;
  SparseMatrix e_, k_;
  Eigen::KLU<SparseMatrix> lu_;
};

// The constrained ODE of the descriptor (detail::ConstraintProjector, as the Hessenberg solver
// builds it) in the equilibrated state coordinates x = Dc_x x^: apply(x^) = Dc_x^-1 P A_x Dc_x x^.
// Every Krylov vector's state part satisfies Dp x = 0 and Dv x = 0 (the constraint rows of the
// pencil and their derivative), so the Galerkin projection on the state parts is the projection
// of this ODE, whose transfer function is the descriptor's.
class ConstrainedOperator {
 public:
  ConstrainedOperator(const detail::ConstraintProjector& projector, const Eigen::VectorXd& dc_x)
      : projector_(projector), dc_(dc_x) {}
  Eigen::Index size() const { return dc_.size(); }
  Eigen::VectorXd apply(const Eigen::VectorXd& x) const {
    return projector_.constrain(projector_.ax() * dc_.cwiseProduct(x)).cwiseQuotient(dc_);
  }

 private:
  const detail::ConstraintProjector& projector_;
  Eigen::VectorXd dc_;
};

// A real orthonormal basis V of the (equilibrated) state space, with the operator's image
// A V kept beside it and the projection V^T A V grown a block at a time.
class Basis {
 public:
  Basis(const ConstrainedOperator& op, Eigen::Index capacity)
      : op_(op), v_(op.size(), capacity), av_(op.size(), capacity), ar_(capacity, capacity) {}
  Eigen::Index size() const { return r_; }
  Eigen::Index capacity() const { return v_.cols(); }
  auto v() const { return v_.leftCols(r_); }

  // w - V V^T w, twice (classical Gram-Schmidt with reorthogonalization).
  void orthogonalize(Eigen::VectorXd& w) const {
    for (int pass = 0; pass < 2; ++pass) w -= v() * (v().transpose() * w);
  }
  // Appends w's new direction; false if w lies in the span (to 1e-10 of its norm) or V is full.
  bool add(Eigen::VectorXd w) {
    const double n0 = w.norm();
    if (n0 == 0.0 || r_ == capacity()) return false;
    orthogonalize(w);
    const double n1 = w.norm();
    if (!(n1 > 1e-10 * n0)) return false;
    v_.col(r_) = w / n1;
    av_.col(r_) = op_.apply(v_.col(r_));
    ++r_;
    return true;
  }
  // Brings V^T A V up to the current size.
  void project() {
    const Eigen::Index r0 = projected_, k = r_ - r0;
    if (k == 0) return;
    ar_.block(0, r0, r_, k) = v().transpose() * av_.middleCols(r0, k);
    ar_.block(r0, 0, k, r0) = v_.middleCols(r0, k).transpose() * av_.leftCols(r0);
    projected_ = r_;
  }
  auto ar() const { return ar_.topLeftCorner(r_, r_); }

 private:
  const ConstrainedOperator& op_;
  Eigen::MatrixXd v_, av_, ar_;
  Eigen::Index r_ = 0, projected_ = 0;
};

// The reduced transfer function H_r(s) = C_r (s I - A_r)^-1 B_r, in pole-residue form from
// A_r = X diag(p) X^-1 while X is well conditioned: H_r(s) = sum_k F(:, k) G(k, :) / (s - p_k),
// O(r) per line; otherwise (a rigid-body mode's Jordan block, whose eigenvectors are parallel)
// from the Hessenberg form A_r = Q H Q^T, O(r^2) per line.
class ReducedModel {
 public:
  // Throws std::runtime_error if the eigen-solution of A_r does not converge.
  ReducedModel(const Eigen::MatrixXd& ar, const Eigen::MatrixXd& br, const Eigen::MatrixXd& cr) {
    const Eigen::EigenSolver<Eigen::MatrixXd> eig(ar);
    if (eig.info() != Eigen::Success) {
      throw std::runtime_error(
          "analytic FRF (krylov): the reduced eigen-solution did not converge");
    }
    poles_ = eig.eigenvalues();
    const Eigen::MatrixXcd x = eig.eigenvectors();
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lx(x);
    modal_ = lx.rcond() > 1e-8;
    if (modal_) {
      f_ = cr.cast<Complex>() * x;
      g_ = lx.solve(br.cast<Complex>());
    } else {
      const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hd(ar);
      const Eigen::MatrixXd q = hd.matrixQ();
      minus_h_ = (-Eigen::MatrixXd(hd.matrixH())).cast<Complex>();
      f_ = (cr * q).cast<Complex>();
      g_ = (q.transpose() * br).cast<Complex>();
    }
  }
  bool modal() const { return modal_; }

  // The line nearest a pole: the smallest |j omega - p_k| relative to max(1, |p_k|) goes to
  // `closest`, a pole of magnitude at most `zero` counting as 0 (a rigid-body mode).
  Eigen::Index line_nearest_a_pole(const Eigen::VectorXd& omega, double zero,
                                   double& closest) const {
    const Eigen::Index r = poles_.size(), count = omega.size();
    closest = std::numeric_limits<double>::infinity();
    Eigen::Index closest_line = 0;
    for (Eigen::Index l = 0; l < count; ++l) {
      for (Eigen::Index k = 0; k < r; ++k) {
        const double p = std::abs(poles_[k]);
        const double gap = p <= zero
                               ? omega[l] / std::max(1.0, zero)
                               : std::abs(Complex(0.0, omega[l]) - poles_[k]) / std::max(1.0, p);
        if (gap < closest) {
          closest = gap;
          closest_line = l;
        }
      }
    }
    return closest_line;
  }

  // (outputs * inputs) x lines at s = j omega: row o + outputs i is H(o, i) over the lines.
  Eigen::MatrixXcd on_lines(const Eigen::VectorXd& omega) const {
    const Eigen::Index r = poles_.size(), count = omega.size(), no = f_.rows(), ni = g_.cols();
    Eigen::MatrixXcd out(no * ni, count);
    if (modal_) {
      Eigen::MatrixXcd d(r, count);
      for (Eigen::Index l = 0; l < count; ++l) {
        for (Eigen::Index k = 0; k < r; ++k) {
          const Complex z = Complex(0.0, omega[l]) - poles_[k];
          d(k, l) = std::conj(z) / std::norm(z);
        }
      }
      for (Eigen::Index i = 0; i < ni; ++i)
        out.middleRows(i * no, no).noalias() = f_ * (g_.col(i).asDiagonal() * d);
    } else {
      detail::RowMajorComplex work, z;
      for (Eigen::Index l = 0; l < count; ++l) {
        z = g_;
        detail::hessenberg_solve(minus_h_, 0.0, Complex(0.0, omega[l]),
                                 omega[l] / (2.0 * std::numbers::pi), work, z);
        out.col(l) = (f_ * z).reshaped();
      }
    }
    return out;
  }

 private:
  Eigen::VectorXcd poles_;
  bool modal_ = true;
  Eigen::MatrixXcd f_, g_;  // outputs x r, r x inputs (modal or Hessenberg coordinates)
  detail::RowMajorComplex minus_h_;
};

[[noreturn]] void singular_at(double f) {
  std::ostringstream s;
  s << "analytic FRF (krylov): jw E - A is singular at " << f
    << " Hz: an undamped mode or, at 0 Hz, a rigid-body mode";
  throw std::runtime_error(s.str());
}

}  // namespace

FrfSet krylov_frf(const coupling::Descriptor& d, const std::vector<double>& frequency_hz,
                  FrfQuantity quantity, const KrylovOptions& options, KrylovReport* report) {
  const Eigen::Index n = d.a.rows();
  FrfSet out = detail::checked_frf_set(d, frequency_hz, quantity, "analytic FRF (krylov)");
  KrylovReport rep;
  const std::size_t lines = frequency_hz.size();
  if (lines == 0 || n == 0) {
    if (report) *report = rep;
    return out;
  }
  const double two_pi = 2.0 * std::numbers::pi;
  const auto [fmin, fmax] = std::minmax_element(frequency_hz.begin(), frequency_hz.end());
  // The shift: -w_c, w_c the band's middle, moved by 10 % while the pencil is singular there.
  ScaledPencil pencil(d);
  double sigma = -two_pi * std::max(0.5 * (*fmin + *fmax), 1e-3);
  for (int attempt = 0; !pencil.factorize(sigma); ++attempt) {
    if (attempt == 5) {
      throw std::runtime_error(
          "analytic FRF (krylov): sigma E - A is singular at every shift tried");
    }
    sigma *= 1.1;
  }
  rep.shift = sigma;
  const int ns = d.num_states;
  const Eigen::VectorXd dc_x = pencil.scaling().dc.head(ns);
  const Eigen::MatrixXd b = pencil.scaling().dr.asDiagonal() * Eigen::MatrixXd(d.b);
  const Eigen::Index inputs = b.cols(), outputs = d.c.rows();
  // The reduced ODE's input and output maps in the equilibrated state coordinates.
  const detail::ConstraintProjector projector(d, "analytic FRF (krylov)");
  const ConstrainedOperator op(projector, dc_x);
  const Eigen::MatrixXd b_state =
      dc_x.cwiseInverse().asDiagonal() * projector.constrain(Eigen::MatrixXd(d.b).topRows(ns));
  const Eigen::MatrixXd c_state = Eigen::MatrixXd(d.c).leftCols(ns) * dc_x.asDiagonal();
  Basis basis(op, std::min<Eigen::Index>(ns, options.max_dimension));

  // The moments: (sigma E - A)^-1 B, then (sigma E - A)^-1 E u with u the last basis vector of
  // each input (the state part, made orthogonal to V: E sees only it).
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(n, inputs);
  bool invariant = false;  // no input added a direction: V holds the exact solution
  auto grow = [&](int count) {
    for (int step = 0; step < count && !invariant; ++step) {
      invariant = true;
      for (Eigen::Index i = 0; i < inputs; ++i) {
        const Eigen::VectorXd rhs =
            rep.moments == 0 ? Eigen::VectorXd(b.col(i)) : Eigen::VectorXd(pencil.e() * u.col(i));
        const Eigen::VectorXd w = pencil.solve(rhs);
        ++rep.solves;
        if (basis.add(w.head(ns))) {
          u.col(i).head(ns) = basis.v().rightCols(1);
          invariant = false;
        }
      }
      ++rep.moments;
    }
  };

  Eigen::VectorXd omega(static_cast<Eigen::Index>(lines));
  for (std::size_t i = 0; i < lines; ++i)
    omega[static_cast<Eigen::Index>(i)] = two_pi * frequency_hz[i];
  Eigen::MatrixXcd h, previous;
  std::optional<ReducedModel> model;
  while (true) {
    grow(rep.checks == 0 ? options.first_moments : options.moments_per_step);
    basis.project();
    model.emplace(basis.ar(), basis.v().transpose() * b_state, c_state * basis.v());
    rep.modal = model->modal();
    ++rep.checks;
    h = model->on_lines(omega);
    // The largest change of a line since the last model, relative to max(|H|, floor peak).
    if (previous.size() > 0) {
      const Eigen::MatrixXd magnitude = h.cwiseAbs();
      const Eigen::VectorXd peak = magnitude.rowwise().maxCoeff();
      const Eigen::MatrixXd scale =
          magnitude.cwiseMax((options.floor * peak).replicate(1, magnitude.cols()))
              .cwiseMax(std::numeric_limits<double>::min());  // an output that is zero throughout
      Eigen::Index row = 0, col = 0;
      rep.last_change = (h - previous).cwiseAbs().cwiseQuotient(scale).maxCoeff(&row, &col);
      rep.last_change_line = static_cast<std::size_t>(col);
      if (rep.last_change <= options.tolerance) {
        rep.converged = true;
        break;
      }
    }
    // A full basis, or an invariant subspace, is exact.
    if (invariant || basis.size() == ns) {
      rep.converged = true;
      break;
    }
    if (basis.size() >= basis.capacity()) break;
    previous.swap(h);
  }
  rep.dimension = static_cast<int>(basis.size());
  if (report) *report = rep;
  if (!rep.converged) {
    std::ostringstream s;
    s << "analytic FRF (krylov): the reduced model did not converge to " << options.tolerance
      << " within " << basis.size() << " basis vectors (last change " << rep.last_change
      << "); use --solver hessenberg";
    throw std::runtime_error(s.str());
  }
  double closest = 0.0;
  const Eigen::Index line = model->line_nearest_a_pole(omega, 1e-9 * std::abs(sigma), closest);
  if (closest <= 1e-14) singular_at(frequency_hz[static_cast<std::size_t>(line)]);
  out.h.resize(lines);
  for (std::size_t i = 0; i < lines; ++i) {
    const Eigen::Index l = static_cast<Eigen::Index>(i);
    out.h[i] = h.col(l).reshaped(outputs, inputs) * from_receptance(quantity, omega[l]);
  }
  return out;
}

}  // namespace mowersim::analysis
