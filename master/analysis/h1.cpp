#include "master/analysis/h1.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

namespace mowersim::analysis {

namespace {
using Complex = std::complex<double>;

[[noreturn]] void bad(const std::string& what) {
  throw std::invalid_argument("H1 estimate: " + what);
}

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// Hann window in its periodic (DFT-even) form, the one for spectral averaging: w[n] =
// 0.5 (1 - cos(2 pi n / N)); overlapped by 50 % the windows sum to a constant.
std::vector<double> hann(int n) {
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) w[i] = 0.5 * (1.0 - std::cos(2.0 * M_PI * i / n));
  return w;
}

// Spectrum of one block: mean removed, windowed, FFT (lines 0 .. N/2).
std::vector<Complex> block_spectrum(Eigen::FFT<double>& fft, const std::vector<double>& x,
                                    std::size_t start, const std::vector<double>& w) {
  const std::size_t n = w.size();
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean += x[start + i];
  mean /= static_cast<double>(n);
  std::vector<double> b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = (x[start + i] - mean) * w[i];
  std::vector<Complex> s;
  fft.fwd(s, b);  // half spectrum: N/2 + 1 lines
  s.resize(n / 2 + 1);
  return s;
}
}  // namespace

H1Estimate h1_estimate(const std::vector<double>& input,
                       const std::vector<std::vector<double>>& outputs, double sample_rate_hz,
                       const WelchOptions& options) {
  const int n = options.block_length;
  if (n < 8) bad("block length must be at least 8 samples, got " + std::to_string(n));
  if (!(options.overlap >= 0.0 && options.overlap < 1.0)) {
    std::ostringstream s;
    s << "overlap must be in [0, 1), got " << options.overlap;
    bad(s.str());
  }
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz)) {
    std::ostringstream s;
    s << "sample rate must be positive and finite, got " << sample_rate_hz << " Hz";
    bad(s.str());
  }
  if (input.size() < static_cast<std::size_t>(n)) {
    bad("the record has " + std::to_string(input.size()) + " samples, fewer than one block of " +
        std::to_string(n));
  }
  if (!all_finite(input)) bad("the input has non-finite samples");
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    if (outputs[o].size() != input.size()) {
      bad("output " + std::to_string(o) + " has " + std::to_string(outputs[o].size()) +
          " samples, the input " + std::to_string(input.size()));
    }
    if (!all_finite(outputs[o])) bad("output " + std::to_string(o) + " has non-finite samples");
  }
  const std::size_t hop =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(n * (1.0 - options.overlap))));
  const std::vector<double> w = hann(n);
  const std::size_t lines = n / 2 + 1;
  std::vector<double> gxx(lines, 0.0);
  std::vector<std::vector<double>> gyy(outputs.size(), std::vector<double>(lines, 0.0));
  std::vector<std::vector<Complex>> gxy(outputs.size(), std::vector<Complex>(lines, 0.0));
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  H1Estimate out;
  for (std::size_t start = 0; start + n <= input.size(); start += hop) {
    const std::vector<Complex> x = block_spectrum(fft, input, start, w);
    for (std::size_t k = 0; k < lines; ++k) gxx[k] += std::norm(x[k]);
    for (std::size_t o = 0; o < outputs.size(); ++o) {
      const std::vector<Complex> y = block_spectrum(fft, outputs[o], start, w);
      for (std::size_t k = 0; k < lines; ++k) {
        gyy[o][k] += std::norm(y[k]);
        gxy[o][k] += std::conj(x[k]) * y[k];
      }
    }
    ++out.averages;
  }
  out.frequency_hz.resize(lines);
  for (std::size_t k = 0; k < lines; ++k) out.frequency_hz[k] = k * sample_rate_hz / n;
  out.h.assign(outputs.size(), std::vector<Complex>(lines, 0.0));
  out.coherence.assign(outputs.size(), std::vector<double>(lines, 0.0));
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    for (std::size_t k = 0; k < lines; ++k) {
      if (gxx[k] <= 0.0) continue;
      out.h[o][k] = gxy[o][k] / gxx[k];
      if (gyy[o][k] > 0.0) out.coherence[o][k] = std::norm(gxy[o][k]) / (gxx[k] * gyy[o][k]);
    }
  }
  return out;
}

}  // namespace mowersim::analysis
