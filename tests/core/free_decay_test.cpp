// Prony identification of a free decay against a closed-form damped sinusoid.
#include <gtest/gtest.h>

#include <cmath>

#include "master/analysis/free_decay.hpp"

namespace mowersim::analysis {
namespace {

TEST(FreeDecay, RecoversFrequencyDampingAndOffsetOfAClosedFormDecay) {
  const double fn = 17.3, zeta = 0.04, offset = -2.5e-3, h = 2e-3;
  const double wn = 2 * M_PI * fn, wd = wn * std::sqrt(1 - zeta * zeta);
  std::vector<double> x;
  for (int k = 0; k < 300; ++k) {
    const double t = k * h;
    x.push_back(offset + 1e-3 * std::exp(-zeta * wn * t) * std::cos(wd * t + 0.3));
  }
  const DecayEstimate e = identify_free_decay(x, h);
  EXPECT_NEAR(e.natural_frequency_hz, fn, 1e-9 * fn);
  EXPECT_NEAR(e.damping_ratio, zeta, 1e-8 * zeta);
  EXPECT_NEAR(e.offset, offset, 1e-10);
}

TEST(FreeDecay, RefusesANonOscillatingSignal) {
  std::vector<double> x;
  for (int k = 0; k < 20; ++k) x.push_back(std::exp(-0.1 * k) + std::exp(-0.3 * k));
  EXPECT_THROW(identify_free_decay(x, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace mowersim::analysis
