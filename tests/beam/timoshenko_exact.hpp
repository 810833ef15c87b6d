// Reference solutions of the uniform Timoshenko beam used by the beam tests: natural
// frequencies from the exact frequency equations, independent of the finite element.
//
// Equations (harmonic motion at circular frequency omega, deflection w, section rotation psi,
// both in one bending plane; T. C. Huang, J. Appl. Mech. 28 (1961) 579-584; N. F. J. van
// Rensburg and A. J. van der Merwe, Wave Motion 44 (2006) 58-69):
//   kappa G A (w'' - psi') + rho A omega^2 w = 0
//   E I psi'' + kappa G A (w' - psi) + rho I omega^2 psi = 0
// Bending moment E I psi', shear force kappa G A (w' - psi). Eliminating psi gives
//   w'''' + a w'' + b w = 0,  a = rho omega^2 (1 / (kappa G) + 1 / E),
//   b = rho^2 omega^4 / (E kappa G) - rho A omega^2 / (E I),
// so w ~ exp(s x) with s^2 = (-a +- sqrt(a^2 - 4 b)) / 2. The "+" root changes sign at the
// cut-off omega_c = sqrt(kappa G A / (rho I)); above it both pairs are oscillatory (second
// spectrum).
#pragma once

#include <vector>

namespace mowersim::beam::testing {

struct TimoshenkoBeamData {
  double length = 0.0;             // L, m
  double youngs_modulus = 0.0;     // E, Pa
  double shear_modulus = 0.0;      // G, Pa
  double density = 0.0;            // rho, kg/m^3
  double area = 0.0;               // A, m^2
  double second_moment = 0.0;      // I of the bending plane, m^4
  double shear_coefficient = 0.0;  // kappa, 1

  double cutoff() const;  // omega_c, rad/s
};

enum class EndCondition {
  kFree,     // E I psi' = 0, kappa G A (w' - psi) = 0
  kClamped,  // w = 0, psi = 0
  kPinned,   // w = 0, E I psi' = 0
};

// Determinant of the 4 x 4 boundary-condition matrix at omega (rad/s). The general solution is
// written in a basis that stays regular through the cut-off: for each root s^2 of the
// characteristic equation, with C(x) = cosh(sqrt(s^2) x) and S(x) = sinh(sqrt(s^2) x)/sqrt(s^2)
// (cos and sin for s^2 < 0; 1 and x at s^2 = 0) and k = rho omega^2 / (kappa G):
//   w = C,      psi = (s^2 + k) S
//   w = s^2 S,  psi = (s^2 + k) C
// so the determinant vanishes exactly at the natural frequencies and nowhere else.
double frequency_determinant(const TimoshenkoBeamData& beam, EndCondition left, EndCondition right,
                             double omega);

// The lowest `count` non-zero natural frequencies (rad/s, ascending, both spectra) for the
// given end conditions: scans frequency_determinant for sign changes on a grid finer than the
// root spacing and refines each bracket by bisection to machine precision.
std::vector<double> exact_frequencies(const TimoshenkoBeamData& beam, EndCondition left,
                                      EndCondition right, int count);

// Simply supported (pinned-pinned) beam in closed form: w = sin(n pi x / L) turns the
// characteristic equation into a quadratic in omega^2 for each n,
//   (rho^2 / (E kappa G)) W^2 - (rho (1/(kappa G) + 1/E) q^2 + rho A / (E I)) W + q^4 = 0,
// q = n pi / L, W = omega^2; both roots for n >= 1 and the shear-only root W = omega_c^2 of
// n = 0 (w = 0, psi = const). Lowest `count`, rad/s, ascending.
std::vector<double> simply_supported_frequencies(const TimoshenkoBeamData& beam, int count);

}  // namespace mowersim::beam::testing
