// The stability classifier on synthetic signals with known answers: each
// kind of instability, and the transients that are not one.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "haptic/bench/verdicts/stability.hpp"

using namespace haptic::bench;

namespace {
constexpr double kPi = std::numbers::pi;

struct Signal {
  std::vector<double> t, y, c, v;
  std::vector<int> segment;
  ContactSignals signals() const { return {t, y, c, v, segment}; }
};
// y = drift*t + A*exp(sigma*t)*sin(2 pi f t), quantized to q when q > 0; in contact throughout.
Signal make(double A, double sigma, double f, double q = 0.0, double drift = 0.0, double seconds = 2.0) {
  Signal s;
  for (int i = 0; i < static_cast<int>(seconds * 1000); ++i) {
    const double t = i * 1e-3;
    double y = -0.002 + drift * t + A * std::exp(sigma * t) * std::sin(2 * kPi * f * t);
    if (q > 0) y = q * std::round(y / q);
    s.t.push_back(t);
    s.y.push_back(y);
    s.c.push_back(1.0);
  }
  return s;
}
// A ball on a floor (penetration y > 0 inside): flights of the given heights
// (m), each a parabola of duration 2 sqrt(2 h / g) with g = 13 m/s^2 (1 N on
// 75 g), separated by 50 ms of contact, then contact to `seconds`.
Signal bounces(const std::vector<double>& heights, double seconds) {
  Signal s;
  const double g = 13.0, T = 1e-3;
  double t = 0;
  auto contact = [&](double until) {
    for (; t < until - 1e-12; t += T) {
      s.t.push_back(t);
      s.y.push_back(0.1e-3);
      s.c.push_back(1.0);
    }
  };
  for (double h : heights) {
    contact(t + 0.05);
    const double v = std::sqrt(2 * g * h), d = 2 * v / g, t0 = t;
    for (; t < t0 + d; t += T) {
      const double u = t - t0;
      s.t.push_back(t);
      s.y.push_back(-(v * u - 0.5 * g * u * u));
      s.c.push_back(0.0);
    }
  }
  contact(seconds);
  return s;
}
StabilityResult classify(const Signal& s, double q = 0.0, double end = 2.0) {
  StabilityOptions o;
  o.encoder_step_m = q;
  return classify_stability(s.signals(), 0.0, end, o);
}
}  // namespace

TEST_CASE("stability: a decaying oscillation is stable, a growing one is growing", "[bench][stability]") {
  const auto decaying = classify(make(0.5e-3, -1.0, 20.0));
  CHECK(decaying.kind == Instability::none);
  // The settled contact starts at settle_s = 0.3 s: thirds of 1.7 s.
  CHECK(decaying.growth == Approx(std::exp(-1.0 * (1.7 - 1.7 / 3.0))).epsilon(0.1));
  const auto growing = classify(make(0.05e-3, 1.0, 20.0));
  CHECK(growing.kind == Instability::growing);
  CHECK(growing.growth > 1.1);
  CHECK_THAT(growing.reason, Catch::Contains("growing"));
}

TEST_CASE("stability: a sustained buzz above the limit is a limit cycle, counts-level dither is not",
          "[bench][stability]") {
  const double q = 0.03e-3;
  const auto buzz = classify(make(0.3e-3, 0.0, 40.0, q), q);
  CHECK(buzz.kind == Instability::limit_cycle);
  // 0.6 mm peak to peak is 20 counts; the block's parabola takes up to 15 %
  // of a sine's extremes, depending on its phase in the block.
  CHECK(buzz.peak_to_peak_counts >= 19.0);
  CHECK(buzz.peak_to_peak_counts <= 23.5);
  CHECK(std::isnan(buzz.settling_time_s));
  CHECK_THAT(buzz.reason, Catch::Contains("limit cycle"));
  const auto dither = classify(make(1.2 * q, 0.0, 40.0, q), q);
  CHECK(dither.stable());
  CHECK(dither.peak_to_peak_counts < 4.0);  // 1.2 q about -66.7 counts spans 4 levels
  CHECK(dither.settling_time_s == 0.0);
}

TEST_CASE("stability: slow operator drift is not oscillation", "[bench][stability]") {
  const auto r = classify(make(0.0, 0.0, 1.0, 0.0, -0.002));
  CHECK(r.stable());
  CHECK(r.peak_to_peak_m < 1e-9);
}

TEST_CASE("stability: a slowly decaying ring is stable and its settling time says how long it rang",
          "[bench][stability]") {
  // 1 mm at 15 Hz decaying with a 1 s time constant: below the 0.1 mm limit
  // (peak-to-peak 2 A e^{-t}) after ln(20) = 3.0 s.
  const auto r = classify(make(1e-3, -1.0, 15.0, 0.0, 0.0, 6.0), 0.0, 6.0);
  CHECK(r.stable());
  CHECK(r.settling_time_s == Approx(std::log(20.0)).margin(0.15));
  // Cut at 2 s it still rings: stable (it decays) but not settled.
  const auto short_run = classify(make(1e-3, -1.0, 15.0), 0.0, 2.0);
  CHECK(short_run.stable());
  CHECK(std::isnan(short_run.settling_time_s));
}

TEST_CASE("stability: bounces that die out are stable, bounces that do not are bouncing", "[bench][stability]") {
  SECTION("decaying heights, then contact held to the end") {
    const auto s = bounces({4e-3, 3e-3, 2e-3, 1.2e-3, 0.6e-3, 0.3e-3}, 3.0);
    const auto r = classify(s, 0.0, 3.0);
    CHECK(r.stable());
    CHECK(r.flights.size() == 6);
    CHECK(r.bounces_ended);
    CHECK(r.bounce_height_ratio < 0.3);
    // Lift-off speed over the previous landing speed: sqrt of the height ratio (0.5 to 0.87).
    CHECK(r.bounce_restitution > 0.5);
    CHECK(r.bounce_restitution < 0.9);
    CHECK(r.settled_begin_s == Approx(r.flights.back().end_s + 0.3).margin(2e-3));
    CHECK(r.settling_time_s >= r.flights.back().end_s - 0.1);
    CHECK_THAT(r.reason, Catch::Contains("died out"));
  }
  SECTION("decaying heights, cut before they end: still stable") {
    const auto s = bounces({4e-3, 3e-3, 2e-3, 1.2e-3, 0.6e-3, 0.3e-3}, 3.0);
    const double last_back = classify(s, 0.0, 3.0).flights.back().end_s;
    const auto r = classify(s, 0.0, last_back + 0.1);
    CHECK_FALSE(r.bounces_ended);
    CHECK(r.stable());
    CHECK(std::isnan(r.settling_time_s));
  }
  SECTION("equal heights to the end: bouncing") {
    const auto s = bounces(std::vector<double>(10, 2e-3), 2.5);
    const double end = classify(s, 0.0, 2.5).flights.back().end_s + 0.2;
    const auto r = classify(s, 0.0, end);
    CHECK(r.kind == Instability::bouncing);
    CHECK(r.bounce_height_ratio == Approx(1.0).epsilon(0.05));
    // Each contact returns the landing speed: restitution 1.
    CHECK(r.bounce_restitution == Approx(1.0).epsilon(0.03));
    CHECK_THAT(r.reason, Catch::Contains("gives back the speed"));
  }
  SECTION("a sustained bounce after a larger impact, stopped when the operator pressed: bouncing") {
    auto s = bounces({4e-3, 3e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3}, 3.0);
    const double stop = classify(s, 0.0, 3.0).flights.back().end_s;
    for (double t : s.t) s.segment.push_back(t < stop ? 1 : 2);  // hold, then press harder
    const auto r = classify(s, 0.0, 3.0);
    CHECK(r.bounces_ended);
    CHECK_FALSE(r.bounces_ended_unaided);
    CHECK(r.kind == Instability::bouncing);
    CHECK_THAT(r.reason, Catch::Contains("until the operator changed"));
    // The same bounces dying out while the operator keeps holding: stable.
    s.segment.assign(s.t.size(), 1);
    CHECK(classify(s, 0.0, 3.0).stable());
  }
  SECTION("growing heights: bouncing") {
    const auto s = bounces({0.5e-3, 1e-3, 2e-3, 3e-3}, 1.0);
    const double end = classify(s, 0.0, 1.0).flights.back().end_s + 0.1;
    CHECK(classify(s, 0.0, end).kind == Instability::bouncing);
  }
  SECTION("still in the air at the end: bouncing") {
    const auto s = bounces({3e-3}, 0.0);
    const auto r = classify(s, 0.0, s.t.back());
    CHECK(r.kind == Instability::bouncing);
    CHECK_FALSE(r.flights.back().returned);
  }
}

TEST_CASE("stability: one-count flicker at the boundary is not a bounce", "[bench][stability]") {
  const double q = 0.03e-3;
  auto s = make(0.0, 0.0, 1.0, q);
  for (std::size_t i = 100; i < s.c.size(); i += 7) {
    s.c[i] = 0.0;
    s.y[i] -= q;
  }
  const auto r = classify(s, q);
  CHECK(r.stable());
  CHECK(r.flights.empty());
  CHECK(r.samples_out_of_contact > 200);
}

TEST_CASE("stability: a buzzing force on a still handle is force chatter", "[bench][stability]") {
  auto s = make(0.0, 0.0, 1.0);
  s.v.resize(s.t.size());
  auto fill = [&](auto rms_at) {
    for (std::size_t i = 0; i < s.v.size(); ++i)
      s.v[i] = rms_at(s.t[i]) * std::sqrt(2.0) * std::abs(std::sin(2 * kPi * 60 * s.t[i]));
  };
  SECTION("0.5 N rms throughout") {
    fill([](double) { return 0.5; });
    const auto r = classify(s);
    CHECK(r.kind == Instability::force_chatter);
    CHECK(r.felt_vibration_N == Approx(0.5).epsilon(0.02));
    CHECK(std::isnan(r.settling_time_s));
    CHECK_THAT(r.reason, Catch::Contains("force chatter"));
  }
  SECTION("a buzz in the middle of the contact (while the hand moves), quiet before and after") {
    fill([](double t) { return t > 0.8 && t < 1.5 ? 1.0 : 0.001; });
    const auto r = classify(s);
    CHECK(r.kind == Instability::force_chatter);
    CHECK(r.chatter_begin_s == Approx(0.8).margin(0.11));
    CHECK(r.chatter_end_s == Approx(1.5).margin(0.11));
    CHECK(r.felt_vibration_N == Approx(1.0).epsilon(0.05));
  }
  SECTION("a buzz shorter than chatter_min_s is felt, not chatter") {
    fill([](double t) { return t > 0.8 && t < 1.1 ? 1.0 : 0.001; });
    const auto r = classify(s);
    CHECK(r.stable());
    CHECK(r.felt_vibration_N > 0.5);
  }
  SECTION("the impact ringing down from the settled contact's start is not chatter, however loud") {
    fill([](double t) { return 2.0 * std::exp(-(t - 0.3) / 0.15); });
    const auto r = classify(s);
    CHECK(r.stable());
    CHECK(r.felt_vibration_N > 0.5);
    // Below the 0.01 N detection threshold after 0.15 ln(200) = 0.8 s.
    CHECK(r.settling_time_s == Approx(0.3 + 0.8).margin(0.11));
  }
  SECTION("the same ring going on once the operator does something else is chatter") {
    fill([](double t) { return 2.0 * std::exp(-(t - 0.3) / 1.0); });
    for (double t : s.t) s.segment.push_back(t < 1.0 ? 1 : 2);  // the hand starts dragging at 1 s
    const auto r = classify(s);
    CHECK(r.kind == Instability::force_chatter);
  }
  SECTION("below the chatter threshold, above detection: stable, never settled") {
    const double rms = 0.5 * (StabilityOptions{}.chatter_N + StabilityOptions{}.settle_N);
    for (std::size_t i = 0; i < s.v.size(); ++i) s.v[i] = rms;
    const auto r = classify(s);
    CHECK(r.stable());
    CHECK(r.felt_vibration_N == Approx(rms));
    CHECK(std::isnan(r.settling_time_s));
  }
}

TEST_CASE("stability: bad input is refused", "[bench][stability]") {
  std::vector<double> t{0, 1, 2}, y{0, 1};
  CHECK_THROWS_AS(classify_stability({t, y, {}, {}}, 0, 2), std::invalid_argument);
  std::vector<double> y3{0, 1, 2};
  CHECK_THROWS_AS(classify_stability({t, y3, {}, {}}, 0, 2), std::invalid_argument);
  // Ten samples, so that only the lengths are wrong.
  std::vector<double> t10(10), y10(10), c9(9, 1.0);
  for (int i = 0; i < 10; ++i) t10[i] = i * 1e-3;
  CHECK_THROWS_WITH(classify_stability({t10, y10, c9, {}}, 0, 1), Catch::Contains("differ in length"));
  std::vector<int> s9(9, 0);
  CHECK_THROWS_WITH(classify_stability({t10, y10, {}, {}, s9}, 0, 1), Catch::Contains("differ in length"));
}
