// The analytic FRF H(jw) = C (jw E - A)^-1 B by a rational Krylov reduction of the descriptor
// (docs/frf.md, "Krylov"), what NVH codes call a Krylov harmonic solution. At one real shift
// sigma = -w_c (w_c the band's middle, rad/s) the moments
//   (sigma E - A)^-1 B,  ((sigma E - A)^-1 E)^k (sigma E - A)^-1 B,  k = 1, 2, ...
// span a real orthonormal basis V of the constrained state space (their state parts; the
// multipliers follow from the states), and the Galerkin projection of the constrained ODE
//   x' = P A_x x + P B_x u,  y = C_x x   (P as in the Hessenberg solver, frf.hpp)
// on V matches the first moments of H at sigma. Each line comes from the reduced matrix's
// eigen-decomposition, O(r) per line and output. One sparse LU (KLU, equilibrated) and one
// sparse solve per moment; the basis grows until no line changes by more than the tolerance
// between two successive reduced models.
#pragma once

#include <vector>

#include "master/analysis/frf.hpp"

namespace mowersim::analysis {

struct KrylovOptions {
  // Stop when the last basis growth changed no line of any output by more than this, relative
  // to max(|H| at the line, floor * max |H| of that output over the band).
  double tolerance = 1e-4;
  double floor = 1e-6;
  int first_moments = 12;    // moments before the first reduced model
  int moments_per_step = 3;  // moments added before each further check
  int max_dimension = 600;   // real basis vectors
};

struct KrylovReport {
  int dimension = 0;                 // columns of V
  double shift = 0.0;                // sigma, 1/s
  int moments = 0;                   // per input
  int solves = 0;                    // sparse solves, refinement steps not counted
  int checks = 0;                    // reduced models evaluated on every line
  double last_change = 0.0;          // the largest relative change of the last growth
  std::size_t last_change_line = 0;  // where it was
  bool converged = false;
  bool modal = true;  // the last reduced model in pole-residue form (else Hessenberg)
};

// Throws std::invalid_argument for descriptor sizes that do not fit or a negative/non-finite
// frequency; std::runtime_error if the pencil is singular at the shift, the constraints do not
// have the mechanical form (Dp W = 0, Dv W invertible), a line is on a pole of the reduced model
// (an undamped mode, or 0 Hz with a rigid-body mode) or the basis reaches max_dimension without
// meeting the tolerance.
FrfSet krylov_frf(const coupling::Descriptor& d, const std::vector<double>& frequency_hz,
                  FrfQuantity quantity = FrfQuantity::receptance, const KrylovOptions& options = {},
                  KrylovReport* report = nullptr);

}  // namespace mowersim::analysis
