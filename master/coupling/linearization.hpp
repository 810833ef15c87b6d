// Linearization of an assembly at an operating point (the static equilibrium) as the descriptor
// system  E z' = A z + B u,  y = C z,  z = [x; lambda],  E = diag(I, 0):
//   A = [A_x  W; Dp  0],  B = [bw P^T; 0],  C = [P cp  0]
// with A_x = df/dx (bushings included), W = bw G^T, Dp = G dY/dx, P the probe rows: u are
// forces along the probes' directions at their ports (N), y the probes' displacements (m).
// Modes: the finite eigenvalues of (A, E) from the constrained ODE on the null space of
// [Dp; Dv] (docs/coupling.md), each checked on the full pencil.
#pragma once

#include <complex>
#include <filesystem>

#include "master/coupling/assembly.hpp"

namespace mowersim::coupling {

// A port of the assembly as the linearization sees it (for mode shapes and their names).
struct DescriptorPort {
  std::string component, port;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // reference position, m
  bool connected = false;  // used by a joint, a bushing or a probe
};

struct Descriptor {
  int num_states = 0, num_multipliers = 0;
  SparseMatrix e, a, b, c;
  SparseMatrix port_motion;  // 6P x (n + m): port motions [u; theta] of every port from z
  // (n + m) x 6P: how a force and moment [f; m] applied at each port (N, N m, global axes)
  // enters the rows of A (the input matrix of the ports; zero on the joint rows). Structural
  // modifications (master/diagnosis) act through it.
  SparseMatrix port_force;
  std::vector<DescriptorPort> ports;
  std::vector<std::string> z_names;  // columns of A and E: state names then multiplier names
  std::vector<std::string> row_names;  // rows of A: "der(<state>)" then "<joint row>"
  std::vector<std::string> input_names, output_names;  // "<probe>.force", "<probe>.displacement"
};

// Throws std::runtime_error naming the size mismatch if x or lambda do not fit.
Descriptor linearize(Assembly& assembly, double t, const Eigen::VectorXd& x,
                     const Eigen::VectorXd& lambda);

struct Mode {
  std::complex<double> eigenvalue;  // 1/s
  double natural_frequency_hz = 0.0;  // |s| / 2 pi
  double damped_frequency_hz = 0.0;   // Im(s) / 2 pi
  double damping_ratio = 0.0;         // -Re(s) / |s|
  bool rigid = false;                 // |s| below the zero tolerance: rigid-body/mechanism mode
  double residual = 0.0;  // |(A - s E) z| / (|A|_F |z|), z = [x; lambda]
  Eigen::VectorXcd shape;  // z
};

struct ModalOptions {
  // |s| below zero_tolerance * max|s| (and below 1e-6 rad/s absolute at least) is a zero mode.
  double zero_tolerance = 1e-7;
};

// Balances a square matrix in place by a diagonal similarity in powers of 2, D^-1 A D
// (Parlett and Reinsch): `scale` is D, so A's eigenvectors are D times those of the result.
void balance(Eigen::MatrixXd& a, Eigen::VectorXd& scale);

// Modes sorted by |s|: complex pairs once (Im s > 0), real eigenvalues (zero modes, overdamped)
// each. Throws std::runtime_error if the descriptor is not mechanical in the sense used
// (Dp W != 0 or Dp A_x W-consistent velocity constraints missing) or the constraint forces are
// singular.
std::vector<Mode> compute_modes(const Descriptor& d, ModalOptions options = {});

// Writes E.mtx, A.mtx, B.mtx, C.mtx (Matrix Market, coordinate real general) and index.json
// (row and column names) into `dir`, each atomically. Throws std::runtime_error naming the file.
void write_descriptor(const Descriptor& d, const std::filesystem::path& dir);
// Modes as JSON (frequency, damping, rigid flag, residual), atomically.
void write_modes(const std::vector<Mode>& modes, const std::filesystem::path& file);

}  // namespace mowersim::coupling
