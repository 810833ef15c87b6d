// Natural frequency and damping ratio of a free decay, identified from uniformly sampled
// values by second-order linear prediction with a constant term (Prony's method):
//   x[k+2] = a1 x[k+1] + a0 x[k] + c,
// least squares over all samples. The roots z of z^2 - a1 z - a0 are e^(lambda h), so
// lambda = ln(z) / h, w_n = |lambda|, zeta = -Re(lambda) / |lambda|. Exact (to rounding) for
// a noise-free damped sinusoid about any constant offset, whatever the sampling rate below
// Nyquist.
#pragma once

#include <vector>

namespace mowersim::analysis {

struct DecayEstimate {
  double natural_frequency_hz = 0.0;  // undamped, w_n / (2 pi)
  double damping_ratio = 0.0;
  double offset = 0.0;                // equilibrium value the signal decays to
};

// Throws std::invalid_argument if fewer than 8 samples, h <= 0, or the signal is not an
// oscillatory decay (real roots).
DecayEstimate identify_free_decay(const std::vector<double>& samples, double h);

}  // namespace mowersim::analysis
