// Each benchmark metric on synthetic signals with a known answer.
#include <catch2/catch.hpp>

#include <cmath>

#include "haptic/bench/statistics.hpp"
#include "haptic/bench/metrics/run_metrics.hpp"

using namespace haptic::bench;

namespace {

constexpr double kT = 1e-3;
constexpr double kPi = 3.14159265358979323846;

// Free space for `free_s`, then e(t) from `penetration` with force from
// `force`; touching while e > 0 or f > 0.
template <class E, class F>
ContactTrace make_trace(double free_s, double contact_s, E penetration, F force, double q = 0.0) {
  ContactTrace tr;
  tr.period_s = kT;
  tr.encoder_step_m = q;
  const int n0 = static_cast<int>(std::lround(free_s / kT)), n1 = static_cast<int>(std::lround(contact_s / kT));
  for (int i = 0; i < n0 + n1; ++i) {
    const double t = (i + 1) * kT;
    if (i < n0) {
      tr.push_back(t, -1e-3, 0.0, false, false, 0);
      continue;
    }
    const double tc = (i - n0) * kT;
    const double e = penetration(tc);
    const double f = std::max(0.0, force(tc, e));
    tr.push_back(t, e, f, e > 0 || f > 0, false, 0);
  }
  return tr;
}

MetricsContext context(double k) { return MetricsContext{{k}, {"wall"}, {}}; }

}  // namespace

TEST_CASE("a ramp into a spring gives rate-hardness and displayed stiffness K") {
  const double K = 3000.0, v = 0.02;  // 3 N/mm at 20 mm/s
  // In at v for 50 ms, out at v for 50 ms, then free space.
  auto e = [&](double t) { return t < 0.05 ? v * (t + kT) : v * (0.1 - t); };
  const auto tr = make_trace(0.1, 0.12, e, [&](double, double x) { return K * x; });
  const auto m = compute_metrics(tr, context(K));
  CHECK(m.rate_hardness == Approx(K).epsilon(1e-9));
  CHECK(m.displayed_stiffness == Approx(K).epsilon(1e-9));
  CHECK(m.displayed_stiffness_slope == Approx(K).epsilon(1e-9));
  CHECK(m.pressing_paths == 1);
  CHECK(m.contacts == 1);
  REQUIRE(m.cycles_to_converge);
  CHECK(*m.cycles_to_converge == 1);
  // A sampled spring (force held over each sample) takes less on the way in
  // than it gives back on the way out: K * (v T) * e_max per contact.
  const double e_max = v * 0.05;
  CHECK(m.energy.max_contact_J == Approx(K * v * kT * e_max).epsilon(0.05));
}

TEST_CASE("rate-hardness is the initial slope, displayed stiffness the secant at the deepest point") {
  // SFA-like: the force rises at k_v = 800 N/m on top of an offset of 2 N
  // reached earlier; the path's deepest point has f/e = (2 + 800 e) / e.
  const double kv = 800.0, offset = 2.0, v = 0.01;
  auto e = [&](double t) { return t < 0.1 ? v * (t + kT) : v * (0.2 - t); };
  auto f = [&](double, double x) { return x > 0 ? kv * x + offset : 0.0; };
  const auto tr = make_trace(0.05, 0.25, e, f);
  const auto m = compute_metrics(tr, context(5000.0));
  CHECK(m.rate_hardness == Approx(kv).epsilon(1e-9));
  const double e_max = v * (0.1 - kT + kT);  // deepest sample
  // The kinesthetic low-pass (20 Hz, zero phase) rounds the triangle's sharp
  // corner: the secant is read about v / (2 pi 20 Hz) = 0.08 mm shallower,
  // where the offset line's f/e is 4 % higher. A spring's f/e is unaffected.
  CHECK(m.displayed_stiffness == Approx((kv * e_max + offset) / e_max).epsilon(0.05));
  CHECK(m.displayed_stiffness_slope == Approx(kv).epsilon(1e-9));
}

TEST_CASE("a force step at exit is the exit force jump; a shifted zero-force point is the boundary shift") {
  const double kv = 800.0, v = 0.01;
  SECTION("plain SFA drops its offset when e crosses 0") {
    const double offset = 1.5;
    auto e = [&](double t) { return t < 0.1 ? v * (t + kT) : v * (0.2 - t); };
    auto f = [&](double, double x) { return x >= 0 ? kv * x + offset : 0.0; };
    const auto tr = make_trace(0.05, 0.3, e, f);
    const auto m = compute_metrics(tr, context(5000.0));
    // Last touching sample is at e = 0 (or one step above): the force there is about the offset.
    CHECK(m.exit_force_jump == Approx(offset).margin(kv * v * kT + 1e-9));
    CHECK(m.boundary_shift == Approx(0.0).margin(v * kT));
  }
  SECTION("a releasing line extended to its x-intercept leaves smoothly, shifted out by offset / k_v") {
    const double offset = 0.8;  // shift 1 mm
    auto e = [&](double t) { return t < 0.1 ? v * (t + kT) : v * (0.1 - t); };
    auto f = [&](double, double x) { return kv * x + offset; };
    const auto tr = make_trace(0.05, 0.3, e, f);
    const auto m = compute_metrics(tr, context(5000.0));
    CHECK(m.boundary_shift == Approx(offset / kv).margin(v * kT));
    CHECK(m.exit_force_jump < kv * v * kT + 1e-9);
  }
}

TEST_CASE("a decaying oscillation in a hold is stable, a growing one is not") {
  const double q = 0.03e-3, e0 = 1e-3;
  auto stiff = [](double, double x) { return 1000.0 * x; };
  SECTION("decaying") {
    auto e = [&](double t) { return e0 + 0.3e-3 * std::exp(-t / 0.2) * std::sin(2 * kPi * 30 * t); };
    const auto tr = make_trace(0.01, 3.0, e, stiff, q);
    const auto m = compute_metrics(tr, context(1000.0));
    CHECK(m.contact_phases == 1);
    CHECK(m.stable);
  }
  SECTION("growing") {
    // 2 um e^{t / 0.5 s}: 0.8 mm at 3 s, still inside the 1 mm press.
    auto e = [&](double t) { return e0 + 2e-6 * std::exp(t / 0.5) * std::sin(2 * kPi * 30 * t); };
    const auto tr = make_trace(0.01, 3.0, e, stiff, q);
    const auto m = compute_metrics(tr, context(1000.0));
    CHECK_FALSE(m.stable);
    CHECK(m.instability == Instability::growing);
    CHECK(m.oscillation_peak_to_peak > 4 * q);
  }
  SECTION("growing until it leaves the wall: bouncing") {
    auto e = [&](double t) { return e0 + 5e-6 * std::exp(t / 0.5) * std::sin(2 * kPi * 30 * t); };
    const auto m = compute_metrics(make_trace(0.01, 3.0, e, stiff, q), context(1000.0));
    CHECK(m.instability == Instability::bouncing);
    CHECK(m.contact_losses > 5);
  }
}

TEST_CASE("phases combine: the worst kind, the loudest felt vibration, a phase without a settled contact changes neither") {
  // Two holds (segments 0 and 2) around a lift (segment 1); the first hold
  // buzzes in the felt band, the second has one rebound that lands 0.15 s
  // before its end (nothing settled to judge the force on).
  ContactTrace tr;
  tr.period_s = kT;
  for (int i = 0; i < 4000; ++i) {
    const double t = i * kT;
    const int seg = t < 1.5 ? 0 : t < 2.0 ? 1 : 2;
    const bool in = seg == 0 || (seg == 2 && (t < 3.0 || t >= 3.85));
    const double e = in ? 1e-3 : -1e-3;
    const double buzz = seg == 0 && t > 0.5 ? 0.02 * std::sin(2 * kPi * 100 * t) : 0.0;
    tr.push_back(t, e, in ? 1.0 + buzz : 0.0, in, false, 0);
    tr.operator_segment.push_back(seg);
  }
  MetricsContext c = context(1000.0);
  c.hold_segments = {0, 2};
  const auto m = compute_metrics(tr, c);
  CHECK(m.contact_phases == 2);
  CHECK(m.stable);  // 0.014 N rms is below the chatter threshold
  CHECK(m.felt_vibration == Approx(0.02 / std::sqrt(2.0)).epsilon(0.05));
}

TEST_CASE("scripted holds are the judged windows") {
  ContactTrace tr = make_trace(0.0, 2.0, [](double t) { return 1e-3 + (t > 1.0 ? 0.4e-3 * std::sin(2 * kPi * 40 * t) : 0.0); },
                               [](double, double x) { return 1000.0 * x; });
  tr.operator_segment.assign(tr.size(), 0);
  for (std::size_t i = tr.size() / 2; i < tr.size(); ++i) tr.operator_segment[i] = 1;
  MetricsContext c = context(1000.0);
  c.hold_segments = {0};  // the quiet first half is the hold: stable
  CHECK(compute_metrics(tr, c).stable);
  c.hold_segments = {1};  // the oscillating second half: unstable
  CHECK_FALSE(compute_metrics(tr, c).stable);
}

TEST_CASE("cycles to converge counts pressing paths until k_d stays within 10 %") {
  std::vector<PathStiffness> paths;
  const double K = 10000.0;
  const double kd[] = {800, 2000, 4000, 6000, 8000, 9500, 10200, 9800, 10100, 9900};
  for (std::size_t i = 0; i < std::size(kd); ++i) paths.push_back({i, i, 0, kd[i], 800, {0, 0, 0}});
  // Running median of 3: index 5 (9500) has neighbours 8000, 10200 -> 9500 within 10 %;
  // index 4: median(6000, 8000, 9500) = 8000 outside.
  auto c = cycles_to_converge(paths, K);
  REQUIRE(c);
  CHECK(*c == 6);
  ConvergenceOptions raw;
  raw.smoothing = 1;
  CHECK(*cycles_to_converge(paths, K, -1, raw) == 6);
  paths.push_back({10, 10, 0, 5000, 800, {0, 0, 0}});
  paths.push_back({11, 11, 0, 5000, 800, {0, 0, 0}});
  CHECK_FALSE(cycles_to_converge(paths, K));  // ends outside: never converged
}

TEST_CASE("pressing paths follow reversals beyond the hysteresis only") {
  // A triangle wave of 0.3 mm amplitude with a 1-count dither on top.
  const double q = 0.03e-3;
  auto e = [&](double t) {
    const double phase = std::fmod(t, 0.2) / 0.2;
    const double tri = phase < 0.5 ? phase * 2 : 2 - phase * 2;
    const double dither = (static_cast<int>(t / kT) % 2) ? q : 0.0;
    return 0.2e-3 + 0.3e-3 * tri + dither;
  };
  const auto tr = make_trace(0.01, 1.0, e, [](double, double x) { return 1000 * x; }, q);
  const auto episodes = contact_episodes(tr);
  REQUIRE(episodes.size() == 1);
  CHECK(pressing_paths(tr, episodes, 2 * q).size() == 5);
}

TEST_CASE("energy generated: a loop pressed at K1 and released at K2 < K1 generates (K1 - K2) e^2 / 2") {
  // Exact for the zero-order hold sum without a device energy signal:
  // dE = -f(n) (e(n+1) - e(n)); with e on a fine ramp the sum tends to the area.
  const double K1 = 5000, K2 = 800, v = 0.001, depth = 1e-3;
  const double t_in = depth / v;
  auto e = [&](double t) { return t < t_in ? v * t : depth - v * (t - t_in); };
  auto f = [&](double t, double x) { return t < t_in ? K1 * std::max(x, 0.0) : K2 * x + (K1 - K2) * depth; };
  const auto tr = make_trace(0.01, 8 * t_in, e, f);
  const auto m = compute_metrics(tr, context(K1));
  // Released along K2 from (depth, K1 depth): it leaves at e = -(K1-K2) depth / K2 (outside).
  // Work on the device = area under release - area under press.
  const double exit_e = depth - K1 * depth / K2;
  const double release = 0.5 * K1 * depth * (depth - exit_e);
  const double press = 0.5 * K1 * depth * depth;
  CHECK(m.energy.total_J == Approx(release - press).epsilon(0.01));
  CHECK(m.boundary_shift == Approx(-exit_e).epsilon(0.01));
}

TEST_CASE("peak force and saturated samples") {
  auto tr = make_trace(0.01, 0.1, [](double t) { return 0.01 * t; }, [](double, double x) { return 8000 * x; });
  tr.max_force_N = 8.5;
  tr.saturated.back() = 1.0;
  const auto p = peak_force(tr);
  CHECK(p.peak_N == Approx(8000 * 0.01 * (0.1 - kT)));
  CHECK(p.saturated_ticks == 1);
  CHECK(p.fraction_of_max == Approx(p.peak_N / 8.5));
}

TEST_CASE("a passivity controller's spikes cannot double the displayed stiffness or the rate-hardness") {
  // A 5 N/mm spring reached at 50 mm/s, pressed to 1 mm, then in 1 mm / 1 Hz
  // cycles, quantized to 0.03 mm, plus TDPA-like spikes: +2.25 N then -2.55 N on every fifth pair
  // of samples, and +2.55 N on the deepest sample of every cycle (the
  // one-count jump there is what the passivity controller damps).
  const double K = 5000.0, q = 0.03e-3;
  auto e = [](double t) { return t < 0.02 ? 0.05 * (t + kT) : 1.05e-3 + 0.5e-3 * std::sin(2 * kPi * (t - 0.02)); };
  ContactTrace tr = make_trace(0.05, 4.0, e, [&](double, double x) { return K * x; }, q);
  std::size_t deepest_spiked = 0;
  for (std::size_t i = 1; i + 1 < tr.size(); ++i) {
    if (tr.touching[i] < 0.5) continue;
    if (i % 10 == 0) tr.force_N[i] += 2.25;
    if (i % 10 == 1) tr.force_N[i] -= 2.55;
    if (tr.penetration_m[i] > tr.penetration_m[i - 1] && tr.penetration_m[i] > tr.penetration_m[i + 1]) {
      tr.force_N[i] += 2.55;
      ++deepest_spiked;
    }
  }
  REQUIRE(deepest_spiked >= 3);
  const auto m = compute_metrics(tr, context(K));
  // The raw secant at a spiked deepest sample would read K + 2.55 N / 1.55 mm = 6.6 N/mm.
  CHECK(m.displayed_stiffness == Approx(K).epsilon(0.1));
  // The onset (from free space, 20 ms) carries spikes too.
  CHECK(m.rate_hardness == Approx(K).epsilon(0.1));
}

TEST_CASE("a contact onset whose force is the controller's noise has no rate-hardness, and says why") {
  // Touches at 0.03-0.06 mm with forces of +-7 N: no rise to read.
  ContactTrace tr;
  tr.period_s = kT;
  tr.encoder_step_m = 0.03e-3;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * kT;
    const bool in = i >= 100 && i < 1900;
    const double e = in ? (i % 3 == 0 ? 0.06e-3 : 0.03e-3) + 0.5e-6 * (i - 100) : -0.1e-3;
    const double f = in ? (i % 2 == 0 ? 7.0 : -2.0) : 0.0;
    tr.push_back(t, e, f, in, false, 0);
  }
  const auto m = compute_metrics(tr, context(5000.0));
  CHECK(std::isnan(m.rate_hardness));
  REQUIRE(m.null_reasons.count("rate_hardness") == 1);
  CHECK_THAT(m.null_reasons.at("rate_hardness"), Catch::Contains("scatters"));
}
