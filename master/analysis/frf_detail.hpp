// What the FRF solvers (frf.cpp, krylov_frf.cpp) share: the checks of a descriptor and its
// lines, and the per-line kernel of the Hessenberg solvers, an O(r^2) elimination of (s I - H)
// for upper Hessenberg H.
#pragma once

#include <Eigen/Core>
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

void hessenberg_solve(const RowMajorComplex& minus_h, double tiny, std::complex<double> s, double f,
                      RowMajorComplex& m, RowMajorComplex& r);

}  // namespace mowersim::analysis::detail
