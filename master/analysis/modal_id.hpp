// Modal identification from measured frequency response functions (docs/modal_id.md):
//
// 1. Poles by the poly-reference least-squares complex frequency-domain method, LSCF / PolyMAX
//    (Guillaume, Verboven, Vanlanduit, Van der Auweraer, Peeters, "A poly-reference
//    implementation of the least-squares complex frequency-domain estimator", IMAC 21, 2003;
//    Peeters, Van der Auweraer, Guillaume, Leuridan, "The PolyMAX frequency-domain method: a new
//    standard for modal parameter estimation?", Shock and Vibration 11, 2004). A right matrix
//    fraction H(w) = B(w) A(w)^-1 with a common denominator A (Ni x Ni matrix polynomial) and one
//    numerator row B_o per output, both polynomials in the z-domain basis
//    Omega(w) = exp(j w dt) with real coefficients, dt = 1 / (2 f_max) (the "sampling-time
//    trick": the band is mapped on the upper half of the unit circle, where the powers of Omega
//    are nearly orthogonal). Linear least squares on the weighted equation error
//    w_o(w_k) (B_o(w_k) - H_o(w_k) A(w_k)), the numerators eliminated (reduced normal
//    equations), A's highest coefficient fixed to the identity. Poles z of A, lambda = ln(z)/dt.
// 2. A stabilisation diagram over the model orders, each pole compared with the nearest pole of
//    the previous order in frequency, damping and residue direction (MAC).
// 3. Automatic selection: clusters of poles stable over many orders, physical damping, inside the
//    band; one representative per cluster.
// 4. Residues by a least-squares frequency-domain fit (LSFD) with the selected poles fixed, with
//    a lower (residual mass) and an upper (residual flexibility) term; the fitted model is then
//    an FRF synthesiser.
//
// Pure numerics (Eigen), no files.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace mowersim::analysis {

// What the FRF measures per newton of input: displacement (m/N), velocity ((m/s)/N) or
// acceleration ((m/s2)/N). The same meaning as FrfQuantity of master/analysis/frf.hpp, kept here
// so that this library needs Eigen only.
enum class FrfType { receptance, mobility, accelerance };

// Measured FRFs of No outputs to Ni inputs.
struct MeasuredFrf {
  FrfType type = FrfType::receptance;
  std::vector<double> frequency_hz;  // lines, strictly increasing, > 0
  std::vector<Eigen::MatrixXcd> h;   // per line: outputs x inputs
  // Optional uncertainty, either one or none; per line outputs x inputs.
  //   variance: of H at that line (|H|^2 units), > 0;
  //   coherence: ordinary (Ni = 1) or multiple coherence, in [0, 1]. Turned into a variance by
  //   Bendat & Piersol (Random Data, 4th ed., eq. 9.52): var H ~ |H|^2 (1 - g^2) / g^2 (the
  //   number of averages is a common factor and does not matter).
  std::vector<Eigen::MatrixXd> variance;
  std::vector<Eigen::MatrixXd> coherence;
};

// How the band's lines are put on the unit circle, Omega = exp(j (w - w0) dt),
// dt = 1 / (2 (f_last - f0)):
//   from_zero: f0 = 0, the band on [pi f_first / f_last, pi] (the usual PolyMAX basis);
//   shifted: f0 = f_first, the band on [0, pi]; the real coefficients then also fit the band's
//     mirror image conj H(2 w0 - w), whose poles are the conjugates of the shifted physical
//     ones (dropped), while the physical poles' own conjugates (at -w - w0) are left to the
//     extra orders. For a band that starts far from 0 Hz: on a small arc the powers of Omega
//     are nearly dependent and the high orders are ill-conditioned.
//   automatic: shifted if f_first > 0.1 f_last, else from_zero.
enum class BandMapping { automatic, from_zero, shifted };

struct ModalIdOptions {
  // Band: only the lines in [band_min_hz, band_max_hz] are used; 0 = from the first / to the
  // last line.
  double band_min_hz = 0.0;
  double band_max_hz = 0.0;
  BandMapping band_mapping = BandMapping::automatic;
  // Model orders (the degree p of the denominator A; order p gives p Ni poles, that is up to
  // p Ni / 2 modes). All orders from order_min to order_max are solved.
  int order_min = 2;
  int order_max = 60;
  // Stabilisation: a pole of order p against the nearest pole (|lambda - lambda'| / |lambda|)
  // of order p - 1. Stable in frequency if |f - f'| <= frequency_tolerance f', in damping if
  // |zeta - zeta'| <= damping_tolerance |zeta'|, in vector if MAC(residue direction) >= mac_min.
  double frequency_tolerance = 0.01;
  double damping_tolerance = 0.05;
  double mac_min = 0.98;
  // Selection: a cluster of poles stable in all three criteria (at most one per order, each
  // within frequency_tolerance and mac_min of the cluster's last member) is physical if it holds
  // poles of at least min_stable_fraction of the orders solved, its damping ratio is in
  // (0, damping_max] and its frequency in the band.
  double min_stable_fraction = 0.3;
  double damping_max = 0.2;
  // LSFD residual terms, real, in receptance: lower LR / (jw)^2 (the modes below the band,
  // a residual mass), upper UR + UR2 (jw)^2 (the modes above it: the first two terms of their
  // expansion in w / w_r, a residual flexibility and its growth towards the next mode).
  bool lower_residual = true;
  bool upper_residual = true;
  bool upper_residual_quadratic = true;
  // A coherence above this is taken as this (a coherence of 1 would be an infinite weight).
  double coherence_max = 0.9999;
};

// One pole of the stabilisation diagram.
struct DiagramPole {
  std::complex<double> pole;       // lambda, rad/s, Im > 0
  double frequency_hz = 0.0;       // undamped: |lambda| / (2 pi)
  double damping_ratio = 0.0;      // -Re(lambda) / |lambda|
  Eigen::VectorXcd participation;  // Ni, unit norm (1 for Ni = 1)
  Eigen::VectorXcd vector;         // residue direction psi (x) L, No Ni entries, unit norm
  bool stable_frequency = false;   // against the previous order (false at the first order)
  bool stable_damping = false;
  bool stable_vector = false;
  bool stable() const { return stable_frequency && stable_damping && stable_vector; }
};

struct DiagramOrder {
  int order = 0;
  std::vector<DiagramPole> poles;  // ascending frequency
};

struct StabilizationDiagram {
  double band_min_hz = 0.0;  // the first and last line used
  double band_max_hz = 0.0;
  int lines = 0;          // lines used
  double dt = 0.0;        // s, of the z-domain basis
  double shift_hz = 0.0;  // f0 of the mapping (BandMapping)
  std::vector<DiagramOrder> orders;
};

// A pole chosen as physical.
struct SelectedPole {
  std::complex<double> pole;  // rad/s
  double frequency_hz = 0.0;  // undamped
  double damping_ratio = 0.0;
  int stability_count = 0;  // orders holding a stable pole of this cluster
  int order = 0;            // order of the representative (the member nearest the median)
  Eigen::VectorXcd participation;
};

// Poles with fixed residues: the identified model of the FRFs.
//   receptance H(w) = sum_r [ R_r / (jw - lambda_r) + conj(R_r) / (jw - conj(lambda_r)) ]
//                     + LR / (jw)^2 + UR + UR2 (jw)^2,
// mobility jw H, accelerance (jw)^2 H. R_r (m/N/s), LR ((m/N)(rad/s)^2, the inverse of a
// residual mass), UR (m/N, a residual flexibility) and UR2 ((m/N)(s/rad)^2) are receptance
// terms whatever the measured type.
struct ModalModel {
  std::vector<std::complex<double>> poles;   // rad/s, Im > 0
  std::vector<Eigen::MatrixXcd> residues;    // per pole: outputs x inputs
  Eigen::MatrixXd lower_residual;            // outputs x inputs (zero when not fitted)
  Eigen::MatrixXd upper_residual;            // outputs x inputs (zero when not fitted)
  Eigen::MatrixXd upper_residual_quadratic;  // outputs x inputs (zero when not fitted)
  // H at one line, outputs x inputs. Throws std::invalid_argument for a frequency <= 0.
  Eigen::MatrixXcd evaluate(double frequency_hz, FrfType type) const;
};

struct IdentifiedMode {
  std::complex<double> pole;         // rad/s
  double frequency_hz = 0.0;         // undamped, |lambda| / (2 pi)
  double damped_frequency_hz = 0.0;  // Im(lambda) / (2 pi)
  double damping_ratio = 0.0;
  int stability_count = 0;
  // Complex shape at the outputs: the dominant left singular vector of the residue matrix
  // times its singular value (for Ni = 1 the residue column itself, m/N/s); participation: the
  // matching unit right vector, conjugated (R = shape participation^T).
  Eigen::VectorXcd shape;
  Eigen::VectorXcd participation;
};

struct ModalIdResult {
  StabilizationDiagram diagram;
  std::vector<IdentifiedMode> modes;  // ascending frequency
  ModalModel model;
  std::vector<double> frequency_hz;           // the lines fitted (the band)
  std::vector<Eigen::MatrixXcd> synthesized;  // model at those lines, in the measured type
};

// Modal assurance criterion |a^H b|^2 / ((a^H a)(b^H b)); 0 if either is zero.
double modal_assurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

// LSCF / PolyMAX poles for every order with their stability flags. Throws std::invalid_argument
// naming the value for: no lines, lines not increasing or <= 0, a line's matrix of another size
// than the first's or with a non-finite entry, variance or coherence given with the wrong count
// or size or out of range (variance <= 0, coherence outside [0, 1]), both given, orders
// order_min < 1 or order_max < order_min, a band that holds fewer than order_max + 1 lines,
// tolerances or fractions <= 0.
StabilizationDiagram stabilization_diagram(const MeasuredFrf& frf,
                                           const ModalIdOptions& options = {});

// The physical poles of a diagram (see ModalIdOptions), ascending frequency. Two clusters whose
// representatives are within the frequency tolerance and the MAC of each other are one: the one
// with the larger count is kept.
std::vector<SelectedPole> select_physical_poles(const StabilizationDiagram& diagram,
                                                const ModalIdOptions& options = {});

// LSFD: residues of the given poles (rad/s, Im > 0) and the residual terms the options ask for,
// fitted to the lines in the band by weighted linear least squares (the weights of
// stabilization_diagram), per output. Throws std::invalid_argument as stabilization_diagram for
// the data, and for a pole with Im <= 0 or more unknowns than equations.
ModalModel fit_residues(const MeasuredFrf& frf, const std::vector<std::complex<double>>& poles,
                        const ModalIdOptions& options = {});

// All four steps. Throws as the functions above.
ModalIdResult identify_modes(const MeasuredFrf& frf, const ModalIdOptions& options = {});

}  // namespace mowersim::analysis
