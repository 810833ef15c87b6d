// What the FRF solvers (frf.cpp, krylov_frf.cpp) share: the checks of a descriptor and its
// lines, and the per-line kernel of the Hessenberg solvers, an O(r^2) elimination of (s I - H)
// for upper Hessenberg H.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <complex>
#include <string>
#include <vector>

#include "master/analysis/frf.hpp"

namespace mowersim::analysis::detail {

using RowMajorComplex =
    Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Solves (s I - H) Z = R in place (R becomes Z), `minus_h` = -H upper Hessenberg, `m` workspace.
// Throws std::runtime_error naming the line `f` (Hz) if a pivot is at most `tiny`.
// An empty FrfSet for the descriptor's inputs and outputs at the lines. Throws
// std::invalid_argument, its message starting with `who`, for descriptor sizes that do not fit
// or a negative or non-finite frequency.
FrfSet checked_frf_set(const coupling::Descriptor& d, const std::vector<double>& frequency_hz,
                       FrfQuantity quantity, const std::string& who);

// The constrained ODE of a mechanical descriptor: with Dv = Dp A_x (the velocity constraints) and
// Dv x' = 0 holding the multipliers, x' = P (A_x x + B_x u), P = I - W (Dv W)^-1 Dv. Throws
// std::runtime_error, its message starting with `who`, if the multipliers act on the position
// constraints directly (Dp W != 0) or Dv W is singular.
class ConstraintProjector {
 public:
  ConstraintProjector(const coupling::Descriptor& d, const std::string& who);
  const coupling::SparseMatrix& ax() const { return ax_; }  // A_x, n x n
  const coupling::SparseMatrix& dp() const { return dp_; }  // Dp, m x n
  const coupling::SparseMatrix& dv() const { return dv_; }  // Dv, m x n
  // P y, column by column, for state-space vectors y (n rows).
  template <typename Derived>
  Eigen::Matrix<double, Eigen::Dynamic, Derived::ColsAtCompileTime> constrain(
      const Eigen::MatrixBase<Derived>& y) const {
    Eigen::Matrix<double, Eigen::Dynamic, Derived::ColsAtCompileTime> p = y;
    if (dv_.rows() > 0) p -= w_ * lu_.solve(Eigen::MatrixXd(dv_ * p));
    return p;
  }

 private:
  coupling::SparseMatrix ax_, w_, dp_, dv_;
  Eigen::FullPivLU<Eigen::MatrixXd> lu_;
};

void hessenberg_solve(const RowMajorComplex& minus_h, double tiny, std::complex<double> s, double f,
                      RowMajorComplex& m, RowMajorComplex& r);

}  // namespace mowersim::analysis::detail
