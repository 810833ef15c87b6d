#include "components/shaker/signal.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "components/core/model.hpp"

namespace mowersim::shaker {

namespace {
constexpr double kTwoPi = 2.0 * M_PI;

[[noreturn]] void bad(const char* name, double value, const char* unit, const char* why) {
  std::ostringstream s;
  s.precision(17);
  s << name << " " << why << ", got " << value << " " << unit;
  throw core::InvalidParameter(s.str());
}

void require_finite(const char* name, double value, const char* unit) {
  if (!std::isfinite(value)) bad(name, value, unit, "must be finite");
}

double sin2(double x) {
  const double s = std::sin(x);
  return s * s;
}
}  // namespace

SignalKind signal_kind(const std::string& text) {
  if (text == "linear_sweep") return SignalKind::linear_sweep;
  if (text == "log_sweep") return SignalKind::log_sweep;
  if (text == "stepped_sine") return SignalKind::stepped_sine;
  throw core::InvalidParameter(
      "signal must be one of linear_sweep, log_sweep, stepped_sine, got '" + text + "'");
}

SweepSignal::SweepSignal(const SignalSpec& spec) : s_(spec) {
  require_finite("start_frequency", s_.start_frequency_hz, "Hz");
  require_finite("stop_frequency", s_.stop_frequency_hz, "Hz");
  require_finite("duration", s_.duration, "s");
  require_finite("amplitude", s_.amplitude, "N");
  require_finite("fade_in", s_.fade_in, "s");
  require_finite("fade_out", s_.fade_out, "s");
  require_finite("start_time", s_.start_time, "s");
  require_finite("dwell", s_.dwell, "s");
  require_finite("frequency_step", s_.frequency_step_hz, "Hz");
  const bool linear = s_.kind == SignalKind::linear_sweep;
  if (linear ? s_.start_frequency_hz < 0.0 : s_.start_frequency_hz <= 0.0) {
    bad("start_frequency", s_.start_frequency_hz, "Hz",
        linear ? "must not be negative" : "must be positive for a log sweep or a stepped sine");
  }
  if (s_.stop_frequency_hz < s_.start_frequency_hz) {
    bad("stop_frequency", s_.stop_frequency_hz, "Hz", "must not be below start_frequency");
  }
  if (s_.amplitude < 0.0) bad("amplitude", s_.amplitude, "N", "must not be negative");
  if (s_.fade_in < 0.0) bad("fade_in", s_.fade_in, "s", "must not be negative");
  if (s_.fade_out < 0.0) bad("fade_out", s_.fade_out, "s", "must not be negative");
  if (s_.kind == SignalKind::stepped_sine) {
    if (s_.dwell <= 0.0) bad("dwell", s_.dwell, "s", "must be positive");
    if (s_.frequency_step_hz <= 0.0) {
      bad("frequency_step", s_.frequency_step_hz, "Hz", "must be positive");
    }
    // The stop frequency is a line when (f1 - f0) / df is an integer up to rounding.
    const double span = (s_.stop_frequency_hz - s_.start_frequency_hz) / s_.frequency_step_hz;
    if (span > 1e6) bad("frequency_step", s_.frequency_step_hz, "Hz", "gives over 1e6 lines");
    lines_ = static_cast<int>(std::floor(span + 1e-9)) + 1;
    length_ = lines_ * s_.dwell;
  } else {
    if (s_.duration <= 0.0) bad("duration", s_.duration, "s", "must be positive");
    length_ = s_.duration;
  }
  if (s_.fade_in + s_.fade_out > length_) {
    std::ostringstream m;
    m.precision(17);
    m << "fade_in + fade_out (" << s_.fade_in << " + " << s_.fade_out
      << " s) must not exceed the signal length " << length_ << " s";
    throw core::InvalidParameter(m.str());
  }
}

double SweepSignal::phase(double t) const {
  const double tau = std::clamp(t - s_.start_time, 0.0, length_);
  const double f0 = s_.start_frequency_hz, f1 = s_.stop_frequency_hz;
  switch (s_.kind) {
    case SignalKind::linear_sweep:
      return kTwoPi * (f0 * tau + (f1 - f0) * tau * tau / (2.0 * s_.duration));
    case SignalKind::log_sweep: {
      const double log_ratio = std::log(f1 / f0);
      if (log_ratio == 0.0) return kTwoPi * f0 * tau;
      // expm1 keeps the phase accurate near tau = 0.
      return kTwoPi * f0 * s_.duration * std::expm1(log_ratio * tau / s_.duration) / log_ratio;
    }
    case SignalKind::stepped_sine: {
      const int i = std::min(static_cast<int>(std::floor(tau / s_.dwell)), lines_ - 1);
      const double df = s_.frequency_step_hz;
      // Phase accumulated over the lines 0 .. i-1, then the current line.
      const double before = s_.dwell * (i * f0 + df * 0.5 * i * (i - 1.0));
      return kTwoPi * (before + (f0 + i * df) * (tau - i * s_.dwell));
    }
  }
  return 0.0;
}

double SweepSignal::frequency_hz(double t) const {
  const double tau = std::clamp(t - s_.start_time, 0.0, length_);
  const double f0 = s_.start_frequency_hz, f1 = s_.stop_frequency_hz;
  switch (s_.kind) {
    case SignalKind::linear_sweep:
      return f0 + (f1 - f0) * tau / s_.duration;
    case SignalKind::log_sweep:
      return f0 * std::pow(f1 / f0, tau / s_.duration);
    case SignalKind::stepped_sine: {
      const int i = std::min(static_cast<int>(std::floor(tau / s_.dwell)), lines_ - 1);
      return f0 + i * s_.frequency_step_hz;
    }
  }
  return 0.0;
}

double SweepSignal::envelope(double t) const {
  const double tau = t - s_.start_time;
  if (tau <= 0.0 || tau >= length_) return 0.0;
  if (tau < s_.fade_in) return sin2(M_PI * tau / (2.0 * s_.fade_in));
  if (tau > length_ - s_.fade_out) return sin2(M_PI * (length_ - tau) / (2.0 * s_.fade_out));
  return 1.0;
}

double SweepSignal::force(double t) const {
  const double w = envelope(t);
  return w == 0.0 ? 0.0 : s_.amplitude * w * std::sin(phase(t));
}

}  // namespace mowersim::shaker
