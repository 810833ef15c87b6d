#include "tests/beam/timoshenko_exact.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mowersim::beam::testing {
namespace {

// State of one basis solution at a point: w, psi, psi' and the shear strain w' - psi divided
// by -k (computed analytically: w' and psi nearly cancel when kappa G A is large).
struct State {
  double w, psi, dpsi, shear;
};

// C(x) and S(x) for signed s2 (see header); continuous in s2 through zero.
void cosine_sine(double s2, double x, double& c, double& s) {
  if (s2 > 0.0) {
    const double r = std::sqrt(s2);
    c = std::cosh(r * x);
    s = std::sinh(r * x) / r;
  } else if (s2 < 0.0) {
    const double r = std::sqrt(-s2);
    c = std::cos(r * x);
    s = std::sin(r * x) / r;
  } else {
    c = 1.0;
    s = x;
  }
}

// The two basis solutions belonging to the root s2, evaluated at x. C' = s2 S, S' = C, so
//   first:  w' - psi = s2 S - (s2 + k) S = -k S
//   second: w' - psi = s2 C - (s2 + k) C = -k C.
void basis_pair(double s2, double k, double x, State& first, State& second) {
  double c = 0.0, s = 0.0;
  cosine_sine(s2, x, c, s);
  first = {c, (s2 + k) * s, (s2 + k) * c, s};
  second = {s2 * s, (s2 + k) * c, (s2 + k) * s2 * s, c};
}

// Two boundary-condition rows of one basis solution at one end. Free-end rows are the moment
// E I psi' and shear force kappa G A (w' - psi) divided by the constant factors E I and
// -k kappa G A: only the zeros of the determinant matter.
void boundary_rows(EndCondition end, const State& state, double& row0, double& row1) {
  switch (end) {
    case EndCondition::kFree:
      row0 = state.dpsi;
      row1 = state.shear;
      return;
    case EndCondition::kClamped:
      row0 = state.w;
      row1 = state.psi;
      return;
    case EndCondition::kPinned:
      row0 = state.w;
      row1 = state.dpsi;
      return;
  }
}

}  // namespace

double TimoshenkoBeamData::cutoff() const {
  return std::sqrt(shear_coefficient * shear_modulus * area / (density * second_moment));
}

double frequency_determinant(const TimoshenkoBeamData& beam, EndCondition left, EndCondition right,
                             double omega) {
  const double rho = beam.density;
  const double e = beam.youngs_modulus;
  const double kg = beam.shear_coefficient * beam.shear_modulus;
  const double w2 = omega * omega;
  const double a = rho * w2 * (1.0 / kg + 1.0 / e);
  const double b = rho * rho * w2 * w2 / (e * kg) - rho * beam.area * w2 / (e * beam.second_moment);
  const double root = std::sqrt(a * a - 4.0 * b);  // a^2 - 4b > 0 for omega > 0
  // s2_plus = (-a + root) / 2 computed without cancellation: s2_plus * s2_minus = b.
  const double s2_minus = 0.5 * (-a - root);
  const double s2_plus = b / s2_minus;
  const double k = rho * w2 / kg;

  Eigen::Matrix4d matrix;
  State states[4];
  for (int end = 0; end < 2; ++end) {
    const double x = end == 0 ? 0.0 : beam.length;
    basis_pair(s2_plus, k, x, states[0], states[1]);
    basis_pair(s2_minus, k, x, states[2], states[3]);
    for (int j = 0; j < 4; ++j) {
      boundary_rows(end == 0 ? left : right, states[j], matrix(2 * end, j), matrix(2 * end + 1, j));
    }
  }
  // Equilibrate columns so the sign test is insensitive to the growth of cosh.
  for (int j = 0; j < 4; ++j) {
    const double norm = matrix.col(j).norm();
    if (norm > 0.0) matrix.col(j) /= norm;
  }
  return matrix.determinant();
}

std::vector<double> exact_frequencies(const TimoshenkoBeamData& beam, EndCondition left,
                                      EndCondition right, int count) {
  // Frequency scale: first clamped-free Euler-Bernoulli frequency, 1.8751^2 sqrt(EI/(rho A))/L^2.
  // Timoshenko frequencies lie below their Euler-Bernoulli counterparts, and the first
  // non-zero frequency of any of these end conditions is above 0.05 of this scale.
  const double scale =
      1.8751 * 1.8751 *
      std::sqrt(beam.youngs_modulus * beam.second_moment / (beam.density * beam.area)) /
      (beam.length * beam.length);
  // Grid step: 1/2000 of the scale; the spacing of successive roots (both spectra) of the
  // beams tested is at least two orders of magnitude wider.
  const double step = scale / 2000.0;
  std::vector<double> roots;
  double lower = 0.05 * scale;
  double f_lower = frequency_determinant(beam, left, right, lower);
  while (static_cast<int>(roots.size()) < count) {
    const double upper = lower + step;
    const double f_upper = frequency_determinant(beam, left, right, upper);
    if (f_lower == 0.0) {
      roots.push_back(lower);
    } else if ((f_lower < 0.0) != (f_upper < 0.0) && f_upper != 0.0) {
      double a = lower, b = upper, fa = f_lower;
      for (int i = 0; i < 200 && b - a > 4e-16 * b; ++i) {
        const double m = 0.5 * (a + b);
        const double fm = frequency_determinant(beam, left, right, m);
        if ((fm < 0.0) == (fa < 0.0)) {
          a = m;
          fa = fm;
        } else {
          b = m;
        }
      }
      roots.push_back(0.5 * (a + b));
    }
    lower = upper;
    f_lower = f_upper;
    if (lower > 1e4 * scale) throw std::runtime_error("exact_frequencies: roots not found");
  }
  return roots;
}

std::vector<double> simply_supported_frequencies(const TimoshenkoBeamData& beam, int count) {
  const double rho = beam.density;
  const double e = beam.youngs_modulus;
  const double kg = beam.shear_coefficient * beam.shear_modulus;
  const double pi = std::acos(-1.0);
  std::vector<double> omegas = {beam.cutoff()};  // n = 0: w = 0, psi = const
  for (int n = 1; n <= count; ++n) {
    const double q = n * pi / beam.length;
    const double qa = rho * rho / (e * kg);
    const double qb =
        -(rho * (1.0 / kg + 1.0 / e) * q * q + rho * beam.area / (e * beam.second_moment));
    const double qc = q * q * q * q;
    const double disc = std::sqrt(qb * qb - 4.0 * qa * qc);
    // Larger root directly, smaller one from the product of the roots (no cancellation).
    const double w_high = (-qb + disc) / (2.0 * qa);
    const double w_low = qc / (qa * w_high);
    omegas.push_back(std::sqrt(w_low));
    omegas.push_back(std::sqrt(w_high));
  }
  std::sort(omegas.begin(), omegas.end());
  omegas.resize(count);
  return omegas;
}

}  // namespace mowersim::beam::testing
