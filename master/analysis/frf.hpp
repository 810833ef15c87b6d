// Analytic frequency response of the linearized system (master/coupling/linearization.hpp):
//   H(jw) = C (jw E - A)^-1 B
// inputs u: forces along the probes' directions (N), outputs y: the probes' displacements (m),
// so H is the receptance; mobility jw H ((m/s)/N) and accelerance -w^2 H ((m/s2)/N) follow.
// One sparse complex LU per line: the pattern of jw E - A (the union of E's and A's) is
// analysed once (Eigen SparseLU, COLAMD ordering), then factorized and solved for all inputs
// at each frequency.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "master/analysis/frf_quantity.hpp"
#include "master/coupling/linearization.hpp"

namespace mowersim::analysis {

// How each line is solved.
// sparse_lu: jw E - A of the whole descriptor (multipliers included), Eigen SparseLU, pattern
//   analysed once, one factorization per line. Exact, simple; its cost per line is that of the
//   factorization, which is dense when a component's mass matrix is (the beam's M^-1 K).
// hessenberg: once, the constrained ODE on the null space N of [Dp; Dv] (as compute_modes builds
//   it: x' = P A_x x + P B_x u, P = I - W (Dv W)^-1 Dv, Dp W = 0 required), reduced to upper
//   Hessenberg form A_N = Q H Q^T (Laub 1981); then per line one O(r^2) elimination of
//   (jw I - H) with adjacent-row pivoting. Needs a mechanical descriptor (throws otherwise).
// krylov: an adaptive rational Krylov reduction of the descriptor (krylov_frf.hpp), converged to
//   1e-7 between successive reduced models; a few sparse LUs for the whole band.
enum class FrfSolver { sparse_lu, hessenberg, krylov };


struct FrfSet {
  FrfQuantity quantity = FrfQuantity::receptance;
  std::vector<double> frequency_hz;       // lines
  std::vector<Eigen::MatrixXcd> h;        // per line: outputs x inputs
  std::vector<std::string> input_names;   // the descriptor's "<probe>.force"
  std::vector<std::string> output_names;  // the descriptor's "<probe>.displacement"
  // H(output o, input i) over the lines.
  std::vector<std::complex<double>> curve(int output, int input) const;
};

// Evenly spaced lines f_min, f_min + df, ..., f_max (count >= 2), or {f_min} for count 1.
// Throws std::invalid_argument for non-finite or negative frequencies, f_max < f_min or
// count < 1.
std::vector<double> frequency_lines(double f_min_hz, double f_max_hz, int count);

// Throws std::invalid_argument for sizes that do not fit or a negative/non-finite frequency,
// std::runtime_error naming the frequency if jw E - A is singular there (a line on an undamped
// pole, or w = 0 with a rigid-body mode).
FrfSet analytic_frf(const coupling::Descriptor& d, const std::vector<double>& frequency_hz,
                    FrfQuantity quantity = FrfQuantity::receptance,
                    FrfSolver solver = FrfSolver::sparse_lu);

}  // namespace mowersim::analysis
