// The felt-vibration band against the Butterworth response it is built from.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "haptic/bench/metrics/felt_vibration.hpp"

using namespace haptic::bench;

namespace {
// 3 s of f(t) = offset + A sin(2 pi f t) along y at 1 kHz.
ContactTrace sine(double A, double f, double offset = 0.0) {
  ContactTrace tr;
  tr.period_s = 1e-3;
  for (int i = 0; i < 3000; ++i) {
    const double t = i * 1e-3, v = offset + A * std::sin(2 * std::numbers::pi * f * t);
    tr.push_back(t, 1e-3, v, true, false, 0);
  }
  return tr;
}
double settled_rms(const ContactTrace& tr, const FeltVibrationOptions& o = {}) {
  const auto b = band_force(tr, o);
  return band_rms(b, 1000, 3000);
}
}  // namespace

TEST_CASE("felt vibration: in the band a sine keeps its rms, at the edge it is 3 dB down", "[bench][vibration]") {
  CHECK(settled_rms(sine(1.0, 100.0)) == Approx(1.0 / std::sqrt(2.0)).epsilon(0.01));
  // A 4th-order Butterworth is -3 dB at its cutoff, and rolls off 24 dB per octave below.
  CHECK(settled_rms(sine(1.0, 20.0)) == Approx(0.5).epsilon(0.02));
  CHECK(settled_rms(sine(1.0, 5.0)) == Approx(1.0 / std::sqrt(2.0) * std::pow(5.0 / 20.0, 4)).epsilon(0.05));
}

TEST_CASE("felt vibration: a slow press and a constant force are not felt as vibration", "[bench][vibration]") {
  CHECK(settled_rms(sine(1.5, 1.0, 1.5)) < 1e-4);
  CHECK(settled_rms(sine(0.0, 1.0, 2.0)) < 1e-9);
}

TEST_CASE("felt vibration: the force vector is used when present, and a low-pass applies below 0.45 of the rate",
          "[bench][vibration]") {
  ContactTrace tr = sine(0.0, 1.0);
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const double t = tr.time_s[i];
    tr.force_x_N.push_back(0.3 * std::sin(2 * std::numbers::pi * 80 * t));
    tr.force_y_N.push_back(0.4 * std::cos(2 * std::numbers::pi * 80 * t));
    tr.force_z_N.push_back(0.0);
  }
  // |(0.3 sin, 0.4 cos)| has rms sqrt((0.09 + 0.16) / 2).
  CHECK(settled_rms(tr) == Approx(std::sqrt(0.125)).epsilon(0.01));
  FeltVibrationOptions o;
  o.high_Hz = 40.0;  // 80 Hz is an octave above: -24 dB
  CHECK(settled_rms(tr, o) < 0.1 * std::sqrt(0.125));
}
