// Internal: a sparse Cholesky factorization (SuiteSparse CHOLMOD through Eigen) shared by the
// eigensolver and the static condensation. Not part of the resource library.
#pragma once

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <memory>

namespace mowersim::plate::detail {

using CholmodFactor = Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>;

// Factorizes A (lower triangle read). Throws std::runtime_error naming `what` if A is not
// positive definite.
std::unique_ptr<CholmodFactor> factorize(const Eigen::SparseMatrix<double>& a, const char* what);

}  // namespace mowersim::plate::detail
