// The shaker's excitation against closed forms: instantaneous frequency of linear and
// logarithmic sweeps, zero crossings, phase continuity of the stepped sine, the fades.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "components/core/model.hpp"
#include "components/shaker/signal.hpp"

namespace mowersim::shaker {
namespace {

SignalSpec sweep(SignalKind kind) {
  SignalSpec s;
  s.kind = kind;
  s.start_frequency_hz = 2.0;
  s.stop_frequency_hz = 48.0;
  s.duration = 20.0;
  s.amplitude = 25.0;
  s.fade_in = 0.5;
  s.fade_out = 1.0;
  s.start_time = 0.3;
  return s;
}

// Central difference of the phase, (phi(t + h) - phi(t - h)) / (2 h) / (2 pi). Its truncation
// error is h^2 phi''' / 6: zero for the linear sweep, (2 pi f (ln r / T)^2 h^2 / 6 ~ 1e-12 Hz for
// the log sweep at h = 1e-4 s; rounding of a phase up to ~3e3 rad gives ~ 1e-16 * 3e3 / 1e-4 /
// 2 pi ~ 5e-10 Hz. Hence 1e-8 Hz.
double phase_rate_hz(const SweepSignal& s, double t) {
  const double h = 1e-4;
  return (s.phase(t + h) - s.phase(t - h)) / (2 * h) / (2 * M_PI);
}
constexpr double kRateTolerance = 1e-8;  // Hz

TEST(ShakerSignal, LinearSweepInstantaneousFrequencyRisesLinearlyFromStartToStop) {
  const SignalSpec spec = sweep(SignalKind::linear_sweep);
  const SweepSignal s(spec);
  for (double tau : {0.5, 3.0, 10.0, 17.25, 19.5}) {
    const double expected = 2.0 + 46.0 * tau / 20.0;
    EXPECT_NEAR(phase_rate_hz(s, spec.start_time + tau), expected, kRateTolerance) << tau;
    EXPECT_NEAR(s.frequency_hz(spec.start_time + tau), expected, 1e-12) << tau;
  }
}

TEST(ShakerSignal, LogSweepInstantaneousFrequencyIsGeometric) {
  const SignalSpec spec = sweep(SignalKind::log_sweep);
  const SweepSignal s(spec);
  // f(tau) = f0 (f1 / f0)^(tau / T): constant octaves per second, f doubles every
  // T ln 2 / ln(f1 / f0) seconds.
  const double octave = 20.0 * std::log(2.0) / std::log(48.0 / 2.0);
  for (double tau : {0.5, 0.5 + octave, 0.5 + 2 * octave, 0.5 + 4 * octave}) {
    const double expected = 2.0 * std::pow(24.0, tau / 20.0);
    EXPECT_NEAR(phase_rate_hz(s, spec.start_time + tau), expected, kRateTolerance) << tau;
  }
  EXPECT_NEAR(phase_rate_hz(s, spec.start_time + 0.5 + octave),
              2.0 * phase_rate_hz(s, spec.start_time + 0.5), 1e-7);
}

TEST(ShakerSignal, LinearSweepCrossesZeroAtTheClosedFormTimesAndEndsAfterItsCycles) {
  const SignalSpec spec = sweep(SignalKind::linear_sweep);
  const SweepSignal s(spec);
  // phi(tau) = n pi  <=>  (f1 - f0) / (2 T) tau^2 + f0 tau - n / 2 = 0.
  const double a = 46.0 / 40.0, b = 2.0;
  for (int n : {7, 101, 500, 909}) {
    const double tau = (-b + std::sqrt(b * b + 2.0 * a * n)) / (2.0 * a);
    const double t = spec.start_time + tau;
    // F = A w sin(phi): near a root |F| <= A |phi'| |dt|; a root found to 1e-12 s gives
    // below 25 * 2 pi * 48 * 1e-12 ~ 1e-8 N.
    EXPECT_NEAR(s.force(t), 0.0, 1e-8) << n;
  }
  // The whole sweep holds (f0 + f1) T / 2 = 500 cycles.
  EXPECT_NEAR(s.phase(spec.start_time + 20.0), 2 * M_PI * 500.0, 1e-9);
}

TEST(ShakerSignal, FadesAreSinSquaredAndTheForceIsZeroOutsideTheWindow) {
  SignalSpec spec = sweep(SignalKind::linear_sweep);
  const SweepSignal s(spec);
  const double t0 = spec.start_time, len = s.length();
  EXPECT_EQ(s.force(t0 - 0.1), 0.0);
  EXPECT_EQ(s.force(t0 + len + 0.1), 0.0);
  EXPECT_EQ(s.envelope(t0), 0.0);
  EXPECT_NEAR(s.envelope(t0 + 0.25), 0.5, 1e-15);  // half of the 0.5 s fade-in
  EXPECT_NEAR(s.envelope(t0 + 0.125), std::pow(std::sin(M_PI / 8), 2), 1e-15);
  EXPECT_EQ(s.envelope(t0 + 0.5), 1.0);
  EXPECT_EQ(s.envelope(t0 + 10.0), 1.0);
  EXPECT_NEAR(s.envelope(t0 + len - 0.5), 0.5, 1e-15);  // half of the 1 s fade-out
  // C1 joins: the envelope's slope is zero where the fades meet the plateau and the ends.
  const double h = 1e-6;
  for (double tau : {0.5, len - 1.0}) {
    EXPECT_NEAR((s.envelope(t0 + tau + h) - s.envelope(t0 + tau - h)) / (2 * h), 0.0, 1e-5);
  }
  // On the plateau the force is A sin(phi).
  EXPECT_NEAR(s.force(t0 + 7.0), 25.0 * std::sin(s.phase(t0 + 7.0)), 1e-12);
}

TEST(ShakerSignal, SteppedSineHoldsEachLineForTheDwellWithContinuousPhase) {
  SignalSpec spec;
  spec.kind = SignalKind::stepped_sine;
  spec.start_frequency_hz = 5.0;
  spec.stop_frequency_hz = 9.0;
  spec.frequency_step_hz = 0.5;
  spec.dwell = 2.0;
  spec.fade_in = spec.fade_out = 0.0;
  spec.amplitude = 1.0;
  const SweepSignal s(spec);
  ASSERT_EQ(s.num_lines(), 9);  // 5, 5.5, ..., 9 Hz
  EXPECT_EQ(s.length(), 18.0);
  double accumulated = 0.0;  // cycles, closed form sum of f_i dwell
  for (int i = 0; i < 9; ++i) {
    const double f = 5.0 + 0.5 * i;
    EXPECT_NEAR(phase_rate_hz(s, 2.0 * i + 1.0), f, kRateTolerance) << i;
    EXPECT_NEAR(s.phase(2.0 * i), 2 * M_PI * accumulated, 1e-10) << i;
    accumulated += f * 2.0;
    if (i > 0) {
      // No phase jump at the step: the force changes by at most its slope A 2 pi f_max 2h.
      const double h = 1e-9;
      EXPECT_NEAR(s.force(2.0 * i + h), s.force(2.0 * i - h), 2 * M_PI * 9.0 * 2 * h) << i;
    }
  }
  EXPECT_NEAR(s.phase(18.0), 2 * M_PI * accumulated, 1e-10);
}

TEST(ShakerSignal, BadParametersAreNamedWithTheirValue) {
  using ::testing::HasSubstr;
  auto message = [](SignalSpec spec) {
    try {
      SweepSignal s(spec);
    } catch (const core::InvalidParameter& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SignalSpec a = sweep(SignalKind::log_sweep);
  a.start_frequency_hz = 0.0;
  EXPECT_THAT(message(a), HasSubstr("start_frequency must be positive for a log sweep"));
  SignalSpec b = sweep(SignalKind::linear_sweep);
  b.stop_frequency_hz = 1.0;
  EXPECT_THAT(message(b), HasSubstr("stop_frequency must not be below start_frequency, got 1 Hz"));
  SignalSpec c = sweep(SignalKind::linear_sweep);
  c.fade_in = 15.0;
  c.fade_out = 6.0;
  EXPECT_THAT(message(c), HasSubstr("fade_in + fade_out (15 + 6 s) must not exceed the signal "
                                    "length 20 s"));
  SignalSpec d = sweep(SignalKind::linear_sweep);
  d.duration = std::nan("");
  EXPECT_THAT(message(d), HasSubstr("duration must be finite"));
  EXPECT_THROW(signal_kind("chirp"), core::InvalidParameter);
}

}  // namespace
}  // namespace mowersim::shaker
