// Row and column scaling of a sparse matrix by Ruiz's iteration (each pass divides rows and
// columns by the square root of their largest entry). The descriptor's rows span K / m ~ 1e12
// (accelerations of light beam nodes) next to the unit rows q' = v and the constraint rows, and
// an unscaled LU picks poor pivots (the low modes came out with 1 % errors and spurious real
// eigenvalues); the sparse eigen-solution (modal.cpp) and the Krylov FRF
// (master/analysis/krylov_frf.cpp) factor the equilibrated matrix.
#pragma once

#include <Eigen/Core>

#include "master/coupling/assembly.hpp"

namespace mowersim::coupling {

// scaled = diag(dr) m diag(dc); a row or column without entries keeps the factor 1.
struct Scaled {
  SparseMatrix m;
  Eigen::VectorXd dr, dc;
};

Scaled equilibrate(const SparseMatrix& m, int passes = 8);

}  // namespace mowersim::coupling
