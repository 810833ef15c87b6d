// H1 estimate of a frequency response from measured time signals, with the ordinary
// coherence, by Welch's method (Bendat & Piersol, Random Data, 4th ed., sections 9.2-9.3):
// the records are cut into blocks of `block_length` samples overlapping by `overlap`, each
// block has its mean removed and is multiplied by a Hann window, and the auto and cross
// spectra of the blocks are averaged:
//   G_xx = <|X|^2>,  G_yy = <|Y|^2>,  G_xy = <conj(X) Y>,
//   H1 = G_xy / G_xx,   coherence = |G_xy|^2 / (G_xx G_yy)
// (the window's and the FFT's scale factors cancel in both). H1 is unbiased by noise on the
// output y; the coherence says how much of y is linearly explained by x at each line.
// FFT: Eigen's unsupported FFT module (kissfft, header-only, part of libeigen3-dev).
#pragma once

#include <complex>
#include <vector>

namespace mowersim::analysis {

struct WelchOptions {
  int block_length = 4096;  // samples per block (the line spacing is fs / block_length)
  double overlap = 0.5;     // fraction of a block shared with the next, 0 <= overlap < 1
};

struct H1Estimate {
  std::vector<double> frequency_hz;                  // lines k fs / N, k = 0 .. N/2
  std::vector<std::vector<std::complex<double>>> h;  // per output, per line: y / x
  std::vector<std::vector<double>> coherence;        // per output, per line, 0 .. 1
  int averages = 0;                                  // blocks averaged
};

// `input` (e.g. the force-cell signal) and every output sampled at `sample_rate_hz`, all of
// the same length. Throws std::invalid_argument naming the value for a block length below 8,
// an overlap outside [0, 1), a non-positive rate, outputs of another length, non-finite
// samples, or records shorter than one block. Lines where G_xx = 0 (no input power) have
// H1 = 0 and coherence 0.
H1Estimate h1_estimate(const std::vector<double>& input,
                       const std::vector<std::vector<double>>& outputs, double sample_rate_hz,
                       const WelchOptions& options = {});

}  // namespace mowersim::analysis
