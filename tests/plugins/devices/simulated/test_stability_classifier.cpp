// The stability classifier on synthetic signals with known answers.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "haptic/bench/stability.hpp"

using namespace haptic::bench;

namespace {
struct Signal {
  std::vector<double> t, y, c;
};
// y = drift*t + A*exp(sigma*t)*sin(2 pi f t), quantized to q when q > 0.
Signal make(double A, double sigma, double f, double q = 0.0, double drift = 0.0, double seconds = 2.0) {
  Signal s;
  for (int i = 0; i < static_cast<int>(seconds * 1000); ++i) {
    const double t = i * 1e-3;
    double y = -0.002 + drift * t + A * std::exp(sigma * t) * std::sin(2 * std::numbers::pi * f * t);
    if (q > 0) y = q * std::round(y / q);
    s.t.push_back(t);
    s.y.push_back(y);
    s.c.push_back(1.0);
  }
  return s;
}
StabilityResult classify(const Signal& s, double q = 0.0) {
  StabilityOptions o;
  o.encoder_step_m = q;
  return classify_stability(s.t, s.y, s.c, 0.0, 2.0, o);
}
}  // namespace

TEST_CASE("stability: a decaying oscillation is stable, a growing one unstable", "[bench][stability]") {
  const auto decaying = classify(make(0.5e-3, -1.0, 20.0));
  CHECK(decaying.verdict == StabilityVerdict::stable);
  CHECK(decaying.growth == Approx(std::exp(-1.0 * (2.0 - 2.0 / 3.0))).epsilon(0.1));
  const auto growing = classify(make(0.05e-3, 1.0, 20.0));
  CHECK(growing.verdict == StabilityVerdict::unstable);
  CHECK(growing.growth > 1.1);
  CHECK_THAT(growing.reason, Catch::Contains("growing"));
}

TEST_CASE("stability: sustained buzz above the limit is unstable, counts-level dither is not",
          "[bench][stability]") {
  const double q = 0.03e-3;
  const auto buzz = classify(make(0.3e-3, 0.0, 40.0, q), q);
  CHECK(buzz.verdict == StabilityVerdict::unstable);
  CHECK(buzz.peak_to_peak_counts == Approx(20.0).margin(1.0));
  CHECK_THAT(buzz.reason, Catch::Contains("sustained"));
  const auto dither = classify(make(1.2 * q, 0.0, 40.0, q), q);
  CHECK(dither.verdict == StabilityVerdict::stable);
  CHECK(dither.peak_to_peak_counts < 4.0);  // 1.2 q about -66.7 counts spans 4 levels
}

TEST_CASE("stability: slow operator drift is not oscillation", "[bench][stability]") {
  const auto r = classify(make(0.0, 0.0, 1.0, 0.0, -0.002));
  CHECK(r.verdict == StabilityVerdict::stable);
  CHECK(r.peak_to_peak_m < 1e-9);
}

TEST_CASE("stability: losing contact in the hold window is unstable", "[bench][stability]") {
  auto s = make(0.0, 0.0, 1.0);
  s.c[1500] = 0.0;
  const auto r = classify(s);
  CHECK(r.verdict == StabilityVerdict::unstable);
  CHECK(r.lost_contact);
  CHECK(r.samples_out_of_contact == 1);
  // Outside the window it does not count.
  StabilityOptions o;
  CHECK(classify_stability(s.t, s.y, s.c, 0.0, 1.4, o).verdict == StabilityVerdict::stable);
  CHECK(first_contact_time(s.t, s.c) == 0.0);
}

TEST_CASE("stability: bad input is refused", "[bench][stability]") {
  std::vector<double> t{0, 1, 2}, y{0, 1};
  CHECK_THROWS_AS(classify_stability(t, y, {}, 0, 2), std::invalid_argument);
  std::vector<double> y3{0, 1, 2};
  CHECK_THROWS_AS(classify_stability(t, y3, {}, 0, 2), std::invalid_argument);
}
