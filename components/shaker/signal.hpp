// The excitation of a shaker test: a linear or logarithmic swept sine or a stepped sine,
// F(t) = A w(t) sin(phi(t)), with a fade-in and fade-out envelope w and a continuous phase.
// Time tau = t - start_time runs over the signal window [0, length()]; outside it F = 0.
//   linear sweep:      f(tau) = f0 + (f1 - f0) tau / T,
//                      phi = 2 pi (f0 tau + (f1 - f0) tau^2 / (2 T))
//   logarithmic sweep: f(tau) = f0 r^(tau / T), r = f1 / f0,
//                      phi = 2 pi f0 T (r^(tau / T) - 1) / ln r
//   stepped sine:      line i = floor(tau / dwell) at f_i = f0 + i df (i = 0 .. n - 1,
//                      n = floor((f1 - f0) / df) + 1), each held for `dwell` seconds; the phase
//                      is carried over from line to line, so F is continuous at every step.
// Envelope (C1: the force and its rate are continuous at the joins):
//   w = sin^2(pi tau / (2 T_in)) for tau < T_in,  w = sin^2(pi (L - tau) / (2 T_out)) for
//   tau > L - T_out,  1 in between, L = length().
// The instantaneous frequency is dphi/dtau / (2 pi); a linear sweep's rate is (f1 - f0) / T
// in Hz/s, a logarithmic sweep's ln(f1 / f0) / (T ln 2) in octaves per second.
#pragma once

#include <string>

namespace mowersim::shaker {

enum class SignalKind { linear_sweep, log_sweep, stepped_sine };

// "linear_sweep", "log_sweep", "stepped_sine" -> the kind. Throws core::InvalidParameter naming
// the text and the accepted words.
SignalKind signal_kind(const std::string& text);

struct SignalSpec {
  SignalKind kind = SignalKind::linear_sweep;
  double start_frequency_hz = 1.0;
  double stop_frequency_hz = 50.0;
  double duration = 20.0;          // s, sweeps only (a stepped sine lasts n * dwell)
  double amplitude = 10.0;         // N
  double fade_in = 0.5;            // s
  double fade_out = 0.5;           // s
  double start_time = 0.0;         // s
  double dwell = 1.0;              // s per line, stepped sine
  double frequency_step_hz = 1.0;  // Hz between lines, stepped sine
};

class SweepSignal {
 public:
  SweepSignal() = default;
  // Throws core::InvalidParameter naming the parameter (by its FMU variable name) and value:
  // non-finite values, frequencies <= 0 (a log sweep and a stepped sine need f0 > 0; a linear
  // sweep accepts f0 = 0), stop < start, duration, dwell or step <= 0, amplitude < 0, negative
  // fades or fades longer than the signal together.
  explicit SweepSignal(const SignalSpec& spec);

  double length() const { return length_; }  // s, the signal window
  int num_lines() const { return lines_; }   // stepped sine: number of frequencies; else 0
  // At time t (s, simulation time).
  double force(double t) const;         // N
  double phase(double t) const;         // rad, 0 before the window, frozen after it
  double frequency_hz(double t) const;  // Hz, f0 before the window, f1 (last line) after it
  double envelope(double t) const;      // 1

 private:
  SignalSpec s_;
  double length_ = 0.0;
  int lines_ = 0;
};

}  // namespace mowersim::shaker
