// H1 estimator with coherence against a known linear filter: white noise through an FIR filter,
// without and with uncorrelated output noise; the tolerances are the estimator's random
// errors from Bendat & Piersol (Random Data, 4th ed., table 9.6).
#include "master/analysis/h1.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <random>

namespace mowersim::analysis {
namespace {

using Complex = std::complex<double>;
constexpr double kFs = 1000.0;  // Hz

// y[n] = 0.5 x[n] - 0.3 x[n-1] + 0.2 x[n-3]:  H(f) = 0.5 - 0.3 z^-1 + 0.2 z^-3, z = e^(j w / fs).
Complex fir_response(double f) {
  const Complex z1 = std::polar(1.0, -2 * M_PI * f / kFs);
  return 0.5 - 0.3 * z1 + 0.2 * z1 * z1 * z1;
}

struct Signals {
  std::vector<double> x, y;
};

Signals filtered_noise(std::size_t n, double noise_rms, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> d(0.0, 1.0);
  Signals s;
  s.x.resize(n);
  s.y.resize(n);
  for (double& v : s.x) v = d(gen);
  for (std::size_t i = 0; i < n; ++i) {
    const double x1 = i >= 1 ? s.x[i - 1] : 0.0, x3 = i >= 3 ? s.x[i - 3] : 0.0;
    s.y[i] = 0.5 * s.x[i] - 0.3 * x1 + 0.2 * x3 + noise_rms * d(gen);
  }
  return s;
}

TEST(H1Estimate, NoiseFreeFilterIsRecoveredWithUnitCoherence) {
  const Signals s = filtered_noise(1 << 17, 0.0, 7);
  const H1Estimate e = h1_estimate(s.x, {s.y}, kFs, {512, 0.5});
  ASSERT_EQ(e.frequency_hz.size(), 257u);
  EXPECT_EQ(e.averages, 511);  // (131072 - 512) / 256 + 1
  EXPECT_DOUBLE_EQ(e.frequency_hz[1], kFs / 512);
  // Without noise the only error is the filter's memory (D = 3 samples) reaching across block
  // edges, where the Hann window is nearly zero. That part of a block's y acts as output noise
  // of about (pi D / N)^2 = 3.4e-4 of y's power (the window's correlation at a lag of D
  // samples); y's power is sum b_i^2 = 0.38 spread evenly over the lines (white input). So at
  // a line 1 - coherence ~ 3.4e-4 x 0.38 / |H|^2, and the H1 error is that noise's random
  // error, |H| sqrt(1 - g^2) / sqrt(2 n_d) = sqrt(3.4e-4 x 0.38 / 510) = 5e-4 absolute with
  // n_d ~ 255: allowed 5x.
  const double noise = std::pow(M_PI * 3.0 / 512.0, 2) * 0.38;
  double worst_h = 0.0, worst_g = 0.0;  // absolute H1 error; 1 - coherence over its estimate
  for (std::size_t k = 1; k + 1 < e.frequency_hz.size(); ++k) {
    const Complex h = fir_response(e.frequency_hz[k]);
    worst_h = std::max(worst_h, std::abs(e.h[0][k] - h));
    worst_g = std::max(worst_g, (1.0 - e.coherence[0][k]) / (noise / std::norm(h)));
  }
  EXPECT_LT(worst_h, 5.0 * std::sqrt(noise) / std::sqrt(2.0 * 255.0));
  EXPECT_LT(worst_g, 1.0);
  std::printf("noise-free FIR: worst H1 error %.2e, worst (1 - coherence) / estimate %.2f\n",
              worst_h, worst_g);
}

TEST(H1Estimate, OutputNoiseLeavesH1UnbiasedAndTheCoherenceAtItsClosedForm) {
  const double sigma_n = 0.3;
  const Signals s = filtered_noise(1 << 17, sigma_n, 11);
  const H1Estimate e = h1_estimate(s.x, {s.y}, kFs, {512, 0.5});
  // Effective independent averages: 511 Hann blocks overlapped 50 % count as about 0.95 x 511
  // (Welch 1967); half of that, 255, is taken to be safe.
  const double nd = 255.0;
  double worst_h = 0.0, worst_g = 0.0;  // in units of the per-line random error
  for (std::size_t k = 1; k + 1 < e.frequency_hz.size(); ++k) {
    const Complex h = fir_response(e.frequency_hz[k]);
    // White input (variance 1) and white noise: g^2 = |H|^2 / (|H|^2 + sigma_n^2).
    const double g2 = std::norm(h) / (std::norm(h) + sigma_n * sigma_n);
    const double g = std::sqrt(g2);
    const double eps_h = std::sqrt(1.0 - g2) / (g * std::sqrt(2.0 * nd));
    const double eps_g = std::sqrt(2.0) * (1.0 - g2) / (g * std::sqrt(nd));
    worst_h = std::max(worst_h, std::abs(e.h[0][k] - h) / (std::abs(h) * eps_h));
    worst_g = std::max(worst_g, std::abs(e.coherence[0][k] - g2) / (g2 * eps_g));
  }
  // 255 lines: the largest of them stays within 4.5 random errors (a normal deviate exceeds
  // 4.5 sigma with probability 7e-6 per line); the seed is fixed, so the test is repeatable.
  EXPECT_LT(worst_h, 4.5);
  EXPECT_LT(worst_g, 4.5);
  EXPECT_GT(worst_h, 0.5);  // the errors are noise-sized, not zero: the noise is really there
  std::printf("FIR + noise: worst H1 and coherence errors %.2f and %.2f random errors\n", worst_h,
              worst_g);
}

TEST(H1Estimate, BadArgumentsAreNamed) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(h1_estimate(x, {x}, kFs, {4, 0.5}), std::invalid_argument);
  EXPECT_THROW(h1_estimate(x, {x}, kFs, {64, 1.0}), std::invalid_argument);
  EXPECT_THROW(h1_estimate(x, {x}, 0.0, {64, 0.5}), std::invalid_argument);
  try {
    h1_estimate(x, {std::vector<double>(99, 0.0)}, kFs, {64, 0.5});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("output 0 has 99 samples, the input 100"));
  }
  try {
    h1_estimate(x, {x}, kFs, {128, 0.5});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("100 samples, fewer than one block of 128"));
  }
}

}  // namespace
}  // namespace mowersim::analysis
