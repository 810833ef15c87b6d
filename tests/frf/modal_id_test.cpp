// Modal identification (LSCF / PolyMAX poles, stabilisation, selection, LSFD residues) against
// the closed-form FRFs of 3-DOF mass-spring-damper chains with non-proportional damping:
//   H(w) = (K - w^2 M + j w C)^-1  (receptance, m/N),
// the reference poles, shapes and residues from a dense eigen-decomposition of the state matrix
// [0 I; -M^-1 K  -M^-1 C] (Eigen's ComplexEigenSolver), independent of the method under test.
#include "master/analysis/modal_id.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

namespace mowersim::analysis {
namespace {

using Complex = std::complex<double>;

// ground -k1,c1- m1 -k2,c2- m2 -k3,c3- m3 [-k4,c4- ground]: a chain with an optional spring to
// the ground at the free end.
struct Chain {
  Eigen::Vector3d m, k, c;
  double k4 = 0.0, c4 = 0.0;
  Eigen::Matrix3d mass() const { return m.asDiagonal(); }
  static Eigen::Matrix3d chain(const Eigen::Vector3d& s, double s4) {
    Eigen::Matrix3d a;
    a << s[0] + s[1], -s[1], 0, -s[1], s[1] + s[2], -s[2], 0, -s[2], s[2] + s4;
    return a;
  }
  Eigen::Matrix3d stiffness() const { return chain(k, k4); }
  Eigen::Matrix3d damping() const { return chain(c, c4); }
};

struct ReferenceMode {
  Complex pole;  // rad/s, Im > 0
  double frequency_hz, damping_ratio;
  Eigen::Vector3cd shape;    // displacement part of the state eigenvector
  Eigen::Vector3cd residue;  // of the receptance column of the input, at the 3 DOFs
};

// Dense reference: eigenvalues and eigenvectors of the state matrix; residue of
// [I 0] (sI - A)^-1 [0; M^-1 e_input] at lambda_r = [I 0] v_r (V^-1)_r [0; M^-1 e_input].
std::vector<ReferenceMode> reference_modes(const Chain& s, int input) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(6, 6);
  const Eigen::Matrix3d minv = s.mass().inverse();
  a.topRightCorner(3, 3).setIdentity();
  a.bottomLeftCorner(3, 3) = -minv * s.stiffness();
  a.bottomRightCorner(3, 3) = -minv * s.damping();
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(a.cast<Complex>());
  const Eigen::MatrixXcd v = es.eigenvectors(), vinv = v.inverse();
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(6);
  b.tail(3) = minv.col(input).cast<Complex>();
  std::vector<ReferenceMode> modes;
  for (int r = 0; r < 6; ++r) {
    const Complex l = es.eigenvalues()[r];
    if (l.imag() <= 0.0) continue;
    ReferenceMode m;
    m.pole = l;
    m.frequency_hz = std::abs(l) / (2 * M_PI);
    m.damping_ratio = -l.real() / std::abs(l);
    m.shape = v.col(r).head(3);
    m.residue = v.col(r).head(3) * (vinv.row(r) * b)(0, 0);
    modes.push_back(m);
  }
  std::sort(modes.begin(), modes.end(), [](const ReferenceMode& x, const ReferenceMode& y) {
    return x.frequency_hz < y.frequency_hz;
  });
  return modes;
}

// Closed-form FRFs at the lines f_min, f_min + df, ... <= f_max, outputs = obs * DOFs.
MeasuredFrf chain_frf(const Chain& s, const Eigen::MatrixXd& obs, const std::vector<int>& inputs,
                      FrfType type, double f_min = 0.5, double f_max = 60.0, double df = 0.05) {
  MeasuredFrf frf;
  frf.type = type;
  const int n = static_cast<int>(std::lround((f_max - f_min) / df)) + 1;
  for (int k = 0; k < n; ++k) {
    const double f = f_min + k * df, w = 2 * M_PI * f;
    const Eigen::Matrix3cd z = s.stiffness().cast<Complex>() - w * w * s.mass().cast<Complex>() +
                               Complex(0.0, w) * s.damping().cast<Complex>();
    const Eigen::Matrix3cd g = z.inverse();
    Eigen::MatrixXcd h(obs.rows(), inputs.size());
    for (std::size_t i = 0; i < inputs.size(); ++i)
      h.col(i) = obs.cast<Complex>() * g.col(inputs[i]);
    const Complex t = type == FrfType::receptance ? Complex(1.0)
                      : type == FrfType::mobility ? Complex(0.0, w)
                                                  : Complex(-w * w);
    frf.frequency_hz.push_back(f);
    frf.h.push_back(h * t);
  }
  return frf;
}

// Proportional complex Gaussian noise: H (1 + sigma (e1 + j e2) / sqrt 2), e ~ N(0, 1).
void add_noise(MeasuredFrf& frf, double sigma, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> e(0.0, 1.0);
  for (auto& h : frf.h)
    for (Eigen::Index o = 0; o < h.rows(); ++o)
      for (Eigen::Index i = 0; i < h.cols(); ++i) {
        const double a = e(gen), b = e(gen);
        h(o, i) *= 1.0 + sigma * Complex(a, b) / std::sqrt(2.0);
      }
}

// The main chain: about 9.6, 25.2 and 39.1 Hz (printed by the tests), damping 1.2 .. 3 %, the
// dampers on k1 and k3 only (not proportional to M or K: the shapes are complex).
Chain main_chain() {
  Chain s;
  s.m << 2.0, 1.5, 1.0;
  s.k << 2.0e4, 3.0e4, 2.5e4;
  s.c << 8.0, 0.0, 12.0;
  return s;
}

// Six probes from the three DOFs (like P1..P6 on a structure).
Eigen::MatrixXd six_probes() {
  Eigen::MatrixXd obs(6, 3);
  obs << 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.5, 0.5, 0, 0, 0.5, 0.5, 0.7, -0.4, 0.2;
  return obs;
}

const IdentifiedMode* find_mode(const ModalIdResult& r, double f_hz, double tol) {
  const IdentifiedMode* best = nullptr;
  for (const IdentifiedMode& m : r.modes)
    if (std::abs(m.frequency_hz - f_hz) <= tol * f_hz &&
        (!best || std::abs(m.frequency_hz - f_hz) < std::abs(best->frequency_hz - f_hz)))
      best = &m;
  return best;
}

struct Errors {
  double frequency = 0, damping = 0, mac = 1, residue = 0;  // worst over the modes
};

// Identified against reference: every reference mode found (within 5 %), no other.
Errors compare(const ModalIdResult& r, const std::vector<ReferenceMode>& ref,
               const Eigen::MatrixXd& obs, const char* label) {
  Errors e;
  EXPECT_EQ(r.modes.size(), ref.size()) << label;
  for (const ReferenceMode& m : ref) {
    const IdentifiedMode* id = find_mode(r, m.frequency_hz, 0.05);
    EXPECT_NE(id, nullptr) << label << ": no mode near " << m.frequency_hz << " Hz";
    if (!id) continue;
    const Eigen::VectorXcd shape = obs.cast<Complex>() * m.shape;
    const Eigen::VectorXcd residue = obs.cast<Complex>() * m.residue;
    const double ef = std::abs(id->frequency_hz - m.frequency_hz) / m.frequency_hz;
    const double ez = std::abs(id->damping_ratio - m.damping_ratio) / m.damping_ratio;
    const double mac = modal_assurance(id->shape, shape);
    const double er = (id->shape - residue).norm() / residue.norm();
    std::printf(
        "%s: %.4f Hz (ref %.4f, %.2e), zeta %.5f (ref %.5f, %.2e), MAC %.7f, residue %.2e, "
        "count %d\n",
        label, id->frequency_hz, m.frequency_hz, ef, id->damping_ratio, m.damping_ratio, ez, mac,
        er, id->stability_count);
    e.frequency = std::max(e.frequency, ef);
    e.damping = std::max(e.damping, ez);
    e.mac = std::min(e.mac, mac);
    e.residue = std::max(e.residue, er);
  }
  return e;
}

// Largest |synthesized - measured| over the band, relative to the largest |measured|.
double synthesis_error(const ModalIdResult& r, const MeasuredFrf& frf) {
  double worst = 0.0, hmax = 0.0;
  std::size_t j = 0;
  for (std::size_t k = 0; k < frf.frequency_hz.size() && j < r.frequency_hz.size(); ++k) {
    if (frf.frequency_hz[k] != r.frequency_hz[j]) continue;
    worst = std::max(worst, (r.synthesized[j] - frf.h[k]).cwiseAbs().maxCoeff());
    hmax = std::max(hmax, frf.h[k].cwiseAbs().maxCoeff());
    ++j;
  }
  return worst / hmax;
}

TEST(ModalId, NoiseFreeChainGivesFrequenciesDampingRatiosAndShapes) {
  const Chain s = main_chain();
  const auto ref = reference_modes(s, 1);
  const Eigen::MatrixXd obs = Eigen::MatrixXd::Identity(3, 3);
  const MeasuredFrf frf = chain_frf(s, obs, {1}, FrfType::receptance);
  const auto t0 = std::chrono::steady_clock::now();
  const ModalIdResult r = identify_modes(frf);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("3 outputs x %zu lines, orders 2..60: %.3f s\n", frf.frequency_hz.size(), seconds);
  const Errors e = compare(r, ref, obs, "noise-free receptance");
  EXPECT_LT(e.frequency, 1e-3);
  EXPECT_LT(e.damping, 0.02);
  EXPECT_GT(e.mac, 0.999);
  EXPECT_LT(e.residue, 0.01);
  const double es = synthesis_error(r, frf);
  std::printf("synthesis error %.2e of max |H|\n", es);
  EXPECT_LT(es, 0.01);
}

}  // namespace
}  // namespace mowersim::analysis
