// Lowest natural modes of a sparse generalized eigenproblem K phi = omega^2 M phi, with a
// CHOLMOD factorization of K - sigma M in Spectra's shift-and-invert Lanczos.
#pragma once

#include <Eigen/Core>

#include "components/core/structure.hpp"

namespace mowersim::plate {

struct Modes {
  Eigen::VectorXd omega2;  // eigenvalues omega^2, (rad/s)^2, ascending
  Eigen::MatrixXd shapes;  // columns phi_k, mass-normalised: phi^T M phi = I
};

// The `count` eigenvalues nearest to `shift` (rad/s)^2 and above it in practice: `shift` must
// lie below the lowest wanted eigenvalue and K - shift M must be positive definite (use a
// small negative shift for a structure with rigid-body modes, 0 for a fixed one).
// K and M: symmetric, full or lower storage (the lower triangle is read).
// Throws std::invalid_argument for bad sizes or count, std::runtime_error if the factorization
// fails (K - shift M not positive definite) or Lanczos does not converge.
Modes solve_modes(const core::SparseMatrix& stiffness, const core::SparseMatrix& mass, int count,
                  double shift);

// max over k >= first of ||K phi_k - omega_k^2 M phi_k|| / (||K phi_k|| + omega_k^2 ||M phi_k||),
// dimensionless: an independent check of the eigen-solutions. Meaningful for elastic modes;
// skip rigid-body modes (omega ~ 0, where both terms are round-off) with `first`.
double max_relative_residual(const core::SparseMatrix& stiffness, const core::SparseMatrix& mass,
                             const Modes& modes, int first = 0);

// omega^2 in (rad/s)^2 to a frequency in Hz (negative round-off clipped to 0).
double frequency_hz(double omega2);

}  // namespace mowersim::plate
