#include "haptic/bench/metrics/felt_vibration.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace haptic::bench {
namespace {

// One direct-form-I biquad section.
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
  double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  double step(double x) {
    const double y = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1;
    x1 = x;
    y2 = y1;
    y1 = y;
    return y;
  }
};

// Bilinear transform with prewarping; q is the section's quality factor.
Biquad section(double cutoff_Hz, double rate_Hz, double q, bool high_pass) {
  const double k = std::tan(std::numbers::pi * cutoff_Hz / rate_Hz);
  const double norm = 1.0 / (1.0 + k / q + k * k);
  Biquad s;
  if (high_pass) {
    s.b0 = norm;
    s.b1 = -2.0 * norm;
  } else {
    s.b0 = k * k * norm;
    s.b1 = 2.0 * s.b0;
  }
  s.b2 = s.b0;
  s.a1 = 2.0 * (k * k - 1.0) * norm;
  s.a2 = (1.0 - k / q + k * k) * norm;
  return s;
}

// A 4th-order Butterworth band: two high-pass sections, two low-pass ones.
struct Band {
  std::array<Biquad, 4> s;
  bool low_pass = false;
  Band(const FeltVibrationOptions& o, double rate_Hz) {
    constexpr double q1 = 0.54119610, q2 = 1.30656296;  // 1 / (2 cos(pi/8)), 1 / (2 cos(3 pi/8))
    s[0] = section(o.low_Hz, rate_Hz, q1, true);
    s[1] = section(o.low_Hz, rate_Hz, q2, true);
    low_pass = o.high_Hz < 0.45 * rate_Hz;
    if (low_pass) {
      s[2] = section(o.high_Hz, rate_Hz, q1, false);
      s[3] = section(o.high_Hz, rate_Hz, q2, false);
    }
  }
  double step(double x) {
    x = s[1].step(s[0].step(x));
    return low_pass ? s[3].step(s[2].step(x)) : x;
  }
};

}  // namespace

std::vector<double> band_force(const ContactTrace& trace, const FeltVibrationOptions& o) {
  const std::size_t n = trace.size();
  std::vector<double> out(n, 0.0);
  if (n == 0) return out;
  const double rate = 1.0 / trace.period_s;
  const bool vector = trace.force_x_N.size() == n && trace.force_y_N.size() == n && trace.force_z_N.size() == n;
  const std::vector<double>* axes[3] = {&trace.force_x_N, &trace.force_y_N, &trace.force_z_N};
  const int count = vector ? 3 : 1;
  for (int a = 0; a < count; ++a) {
    const std::vector<double>& f = vector ? *axes[a] : trace.force_N;
    Band band(o, rate);
    for (std::size_t i = 0; i < n; ++i) {
      const double y = band.step(std::isfinite(f[i]) ? f[i] : 0.0);
      out[i] += y * y;
    }
  }
  for (double& v : out) v = std::sqrt(v);
  return out;
}

std::vector<double> kinesthetic_part(const std::vector<double>& values, double period_s, double cutoff_Hz) {
  std::vector<double> out = values;
  const double rate = 1.0 / period_s, q = 1.0 / std::sqrt(2.0);
  const auto run = [&](std::size_t a, std::size_t b) {
    for (int pass = 0; pass < 2; ++pass) {
      Biquad f = section(cutoff_Hz, rate, q, false);
      const double start = pass == 0 ? out[a] : out[b - 1];
      f.x1 = f.x2 = f.y1 = f.y2 = start;  // at rest on the first value (unit DC gain)
      if (pass == 0)
        for (std::size_t i = a; i < b; ++i) out[i] = f.step(out[i]);
      else
        for (std::size_t i = b; i-- > a;) out[i] = f.step(out[i]);
    }
  };
  for (std::size_t i = 0; i < out.size();) {
    if (!std::isfinite(out[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < out.size() && std::isfinite(out[j])) ++j;
    run(i, j);
    i = j;
  }
  return out;
}

double band_rms(std::span<const double> band_force_N, std::size_t begin, std::size_t end) {
  if (end <= begin || end > band_force_N.size()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (std::size_t i = begin; i < end; ++i) s += band_force_N[i] * band_force_N[i];
  return std::sqrt(s / static_cast<double>(end - begin));
}

}  // namespace haptic::bench
