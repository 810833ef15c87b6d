// The per-line kernel of the Hessenberg FRF solvers (frf.cpp, krylov_frf.cpp): an O(r^2)
// elimination of (s I - H) for upper Hessenberg H.
#pragma once

#include <Eigen/Core>
#include <complex>

namespace mowersim::analysis::detail {

using RowMajorComplex =
    Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Solves (s I - H) Z = R in place (R becomes Z), `minus_h` = -H upper Hessenberg, `m` workspace.
// Throws std::runtime_error naming the line `f` (Hz) if a pivot is at most `tiny`.
void hessenberg_solve(const RowMajorComplex& minus_h, double tiny, std::complex<double> s, double f,
                      RowMajorComplex& m, RowMajorComplex& r);

}  // namespace mowersim::analysis::detail
