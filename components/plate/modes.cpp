#include "components/plate/modes.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/plate/cholmod_solver.hpp"

namespace mowersim::plate {

namespace detail {

std::unique_ptr<CholmodFactor> factorize(const Eigen::SparseMatrix<double>& a, const char* what) {
  auto factor = std::make_unique<CholmodFactor>();
  // Supernodal LL^T with CHOLMOD's default fill-reducing ordering (AMD/METIS as available).
  factor->setMode(Eigen::CholmodSupernodalLLt);
  factor->compute(a);
  if (factor->info() != Eigen::Success) {
    throw std::runtime_error(std::string("CHOLMOD factorization failed for ") + what +
                             " (matrix not positive definite?)");
  }
  return factor;
}

}  // namespace detail

namespace {

// Spectra operation y = (K - sigma M)^-1 x, factorized with CHOLMOD on set_shift.
class CholmodShiftInvert {
 public:
  using Scalar = double;
  CholmodShiftInvert(const core::SparseMatrix& k, const core::SparseMatrix& m) : k_(k), m_(m) {}
  Eigen::Index rows() const { return k_.rows(); }
  Eigen::Index cols() const { return k_.cols(); }
  void set_shift(double sigma) {
    factor_ =
        detail::factorize(sigma == 0.0 ? k_ : core::SparseMatrix(k_ - sigma * m_), "K - shift M");
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    y = factor_->solve(x);
  }

 private:
  const core::SparseMatrix& k_;
  const core::SparseMatrix& m_;
  std::unique_ptr<detail::CholmodFactor> factor_;
};

}  // namespace

Modes solve_modes(const core::SparseMatrix& stiffness, const core::SparseMatrix& mass, int count,
                  double shift) {
  const Eigen::Index n = stiffness.rows();
  if (stiffness.cols() != n || mass.rows() != n || mass.cols() != n) {
    throw std::invalid_argument("solve_modes: K and M must be square and of the same size");
  }
  if (count < 1 || count >= n) {
    throw std::invalid_argument("solve_modes: need 1 <= count < number of DOF (" +
                                std::to_string(n) + "), got " + std::to_string(count));
  }
  CholmodShiftInvert op(stiffness, mass);
  Spectra::SparseSymMatProd<double> bop(mass);
  // Krylov subspace size: Spectra recommends ncv >= 2 nev; a few more converge faster.
  const Eigen::Index ncv =
      std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * count + 1, count + 20));
  Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      solver(op, bop, count, ncv, shift);
  solver.init();
  // Relative tolerance 1e-12 on the Ritz values; maxit generous, Lanczos needs few restarts.
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12, Spectra::SortRule::SmallestAlge);
  if (solver.info() != Spectra::CompInfo::Successful) {
    throw std::runtime_error("solve_modes: Lanczos iteration did not converge");
  }
  const Eigen::VectorXd values = solver.eigenvalues();
  const Eigen::MatrixXd vectors = solver.eigenvectors();
  std::vector<Eigen::Index> order(values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return values(a) < values(b); });
  Modes modes;
  modes.omega2.resize(values.size());
  modes.shapes.resize(n, values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    modes.omega2(i) = values(order[i]);
    modes.shapes.col(i) = vectors.col(order[i]);
  }
  // Mass-normalise explicitly (Spectra returns M-orthonormal vectors; this guards round-off).
  for (Eigen::Index k = 0; k < modes.shapes.cols(); ++k) {
    const double mk = modes.shapes.col(k).dot(mass * modes.shapes.col(k));
    modes.shapes.col(k) /= std::sqrt(mk);
  }
  return modes;
}

double max_relative_residual(const core::SparseMatrix& stiffness, const core::SparseMatrix& mass,
                             const Modes& modes, int first) {
  double worst = 0.0;
  for (Eigen::Index k = std::max(first, 0); k < modes.shapes.cols(); ++k) {
    const Eigen::VectorXd kphi = stiffness * modes.shapes.col(k);
    const Eigen::VectorXd mphi = modes.omega2(k) * (mass * modes.shapes.col(k));
    const double scale = kphi.norm() + mphi.norm();
    worst = std::max(worst, (kphi - mphi).norm() / scale);
  }
  return worst;
}

double frequency_hz(double omega2) {
  return std::sqrt(std::max(omega2, 0.0)) / (2.0 * std::numbers::pi);
}

}  // namespace mowersim::plate
