// A two-sided modal model of the linearized vehicle, and structural modifications on it
// (docs/diagnosis.md): what the diagnosis evaluates thousands of times while it fits causes.
//
// Baseline: the finite eigenpairs of the descriptor pencil (A, E) with |s| <= 2 pi fcut, right
// vectors phi (A - s E) phi = 0 and left vectors y^T (A - s E) = 0 (the right vectors of the
// transposed pencil), scaled so that y^T E phi = 1. The frequency response is
//   H(jw) = sum_k (C phi_k)(y_k^T B) / (jw - s_k) + R,
// R the part of the truncated modes (and of the constraints), evaluated exactly at a real shift
// s0 by one sparse solve and taken constant over the band.
//
// A modification E + dE(p), A + dA(p), with dE and dA sums of fixed matrices times scalar
// coefficients c_i(p), reduces to the k x k pencil
//   E_r = I + sum c_i Y^T dE_i Phi,   A_r = diag(s) + sum c_i Y^T dA_i Phi,
// whose eigen-decomposition gives the modified poles and the modified response (exact for the
// retained modes to first order, Rayleigh-Ritz beyond). Output gains scale the rows of C.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <vector>

#include "master/coupling/linearization.hpp"

namespace mowersim::diagnosis {

using Complex = std::complex<double>;

struct ModalModel {
  Eigen::VectorXcd s;         // k retained eigenvalues, both of each complex pair
  Eigen::MatrixXcd phi;       // (n + m) x k right vectors
  Eigen::MatrixXcd left;      // k x (n + m): rows y_k^T / (y_k^T E phi_k)
  Eigen::MatrixXcd c_phi;     // outputs x k
  Eigen::MatrixXcd left_b;    // k x inputs
  Eigen::MatrixXcd residual;  // outputs x inputs
  double fcut_hz = 0.0, shift = -2.0;
  int num_rigid = 0;  // zero eigenvalues left out (rolling, wheel spin)
};

// Throws std::runtime_error if a right eigenvalue has no left partner (the pencil is defective
// in the band) or a factorization fails.
ModalModel modal_model(const coupling::Descriptor& d, double fcut_hz);

// One term of a modification: coefficient(p, level) times `matrix` added to E_r (on_e) or A_r.
struct ReducedTerm {
  bool on_e = false;
  Eigen::MatrixXcd matrix;  // k x k, Y^T dX Phi
  std::function<double(const std::vector<double>& p, int level)> coefficient;
};

// Projects a full-size change dX ((n + m) x (n + m), sparse) on the modal model.
Eigen::MatrixXcd project(const ModalModel& model, const coupling::SparseMatrix& dx);
// Projects a rank-one change u v^T.
Eigen::MatrixXcd project(const ModalModel& model, const Eigen::VectorXd& u,
                         const Eigen::RowVectorXd& v);

// The modified system: poles and what each contributes at the outputs.
struct ModalResponse {
  Eigen::VectorXcd poles;     // k
  Eigen::MatrixXcd c_modal;   // outputs x k
  Eigen::MatrixXcd b_modal;   // k x inputs
  Eigen::MatrixXcd residual;  // outputs x inputs
  Eigen::MatrixXcd vectors;   // k x k: modified modes in the baseline's modal coordinates
  // H(output o, input i) at jw.
  Complex at(int o, int i, double omega) const;
};

// `terms` with coefficients at p and level; `output_gain` (size outputs, or empty for ones).
// Throws std::runtime_error if E_r is singular.
ModalResponse modify(const ModalModel& model, const std::vector<ReducedTerm>& terms,
                     const std::vector<double>& p, int level,
                     const Eigen::VectorXd& output_gain = {});
// The same with the coefficients given: (term, coefficient) pairs.
ModalResponse modify(const ModalModel& model,
                     const std::vector<std::pair<const ReducedTerm*, double>>& weighted,
                     const Eigen::VectorXd& output_gain = {});

}  // namespace mowersim::diagnosis
