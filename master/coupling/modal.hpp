// Modal analysis of a linearized assembly for a band of interest (docs/modes.md):
//  - sparse_modes: the finite eigenvalues s of the descriptor pencil (A, E) with |s| up to
//    2 pi fmax, by shift-invert Arnoldi (Spectra) on one sparse LU of A - sigma E;
//  - shapes at every port of every component (the port motion rows of the linearization);
//  - mode names from the shapes (rigid, roll, heave, pitch, bending, torsion, local modes);
//  - MAC between two shape sets.
// dense_modes is the dense check (`--dense`); compute_modes (linearization.hpp) solves the
// constrained ODE on the constraints' null space, densely.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "master/coupling/linearization.hpp"

namespace mowersim::coupling {

struct SparseModalOptions {
  double fmax_hz = 50.0;
  // Real shift (1/s), left of the imaginary axis so that the zero (rigid-body) eigenvalues are
  // not at the shift: the LU of A - sigma E stays regular.
  double shift = -2.0;
  int initial_count = 40;  // eigenvalues asked first; grown until the band is covered (docs/modes.md)
  double tolerance = 1e-12;  // Arnoldi (Ritz) tolerance
  double zero_tolerance = 1e-2;  // |s| (1/s) below this: a zero (rigid-body) mode (0.0016 Hz)
};

struct SparseModalStats {
  int requested = 0, operations = 0, restarts = 0;  // last Arnoldi run
  int size = 0;  // n + m
};

// Modes with |s| <= 2 pi fmax_hz, sorted by |s|, complex pairs once (Im s >= 0). Each has its
// residual on the full pencil. Throws std::runtime_error if the factorization or Arnoldi fails.
std::vector<Mode> sparse_modes(const Descriptor& d, SparseModalOptions options = {},
                               SparseModalStats* stats = nullptr);

// The dense check of sparse_modes (`modes --dense`): the same band of the same pencil with the
// same shift, from a dense LU of A - sigma E and all eigenvalues of the dense operator
// (A - sigma E)^-1 E (balanced; Eigen's EigenSolver). O(n^3): for checks, not for use.
std::vector<Mode> dense_modes(const Descriptor& d, SparseModalOptions options = {});

// Residual of any eigenpair (s, z) on the equilibrated pencil, as Mode::residual of
// sparse_modes: |Dr (A - s E) z| / (|Dr A Dc|_F |Dc^-1 z|), Dr and Dc the row and column
// scalings of A - shift E. To judge a pair from another solver by the same measure.
double pencil_residual(const Descriptor& d, std::complex<double> s, const Eigen::VectorXcd& z, double shift = -2.0);

// Solves (A - sigma E) x = b for the descriptor's pencil on the Ruiz-equilibrated sparse LU with
// two steps of iterative refinement: the factorization sparse_modes uses, for callers that need
// solves at a real shift (static corrections, residual terms). Throws std::runtime_error if the
// pencil is singular at sigma.
class ShiftedPencilSolver {
 public:
  ShiftedPencilSolver(const Descriptor& d, double sigma);
  ~ShiftedPencilSolver();
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;  // one column per right-hand side
  Eigen::MatrixXcd solve(const Eigen::MatrixXcd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Shape of a mode at the ports: 6 complex values per port (ux uy uz rx ry rz), port order of
// d.ports. Normalised so that the largest translation is real and 1.
Eigen::VectorXcd port_shape(const Descriptor& d, const Mode& mode);

// Modal assurance criterion |a_i^H b_j|^2 / ((a_i^H a_i)(b_j^H b_j)); columns are shapes.
Eigen::MatrixXd mac(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b);

// Name of a mode from its shape and how clear the decision was (docs/modes.md):
//   rigid-body part of the chassis motion (all ports except the wheels') by least squares;
//   mostly rigid -> heave / roll / pitch / surge / sway / yaw by the largest motion;
//   mostly elastic -> left/right symmetry of the vertical elastic deflection: bending
//   (symmetric) or torsion (antisymmetric); lateral (in-plane) when y dominates;
//   motion concentrated in one component that is not the chassis -> "<component>_local".
struct ModeName {
  std::string name;
  double clarity = 0.0;       // share of the winning measure in [0, 1]
  double rigid_share = 0.0;   // share of the chassis motion that is a rigid-body motion
  std::string evidence;       // the measures, in words
};
// `chassis`: the components whose ports make the chassis (the frame); the others can have
// local modes. Throws std::runtime_error if no chassis port is connected.
ModeName name_mode(const Descriptor& d, const Mode& mode, const std::vector<std::string>& chassis);

}  // namespace mowersim::coupling
