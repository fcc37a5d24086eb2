// Extended SFA when the first touch rebounds (docs/mechanisms.md, "The
// rebound", "Rate-hardness over episodes", and docs/stabilizers.md, "After a
// rebound"): when the releasing line throws the hand out, why the offset is
// lost with the contact, what the rate-hardness averaged over episodes then
// reads, and the form that comes back on the line it left on (`rebound:
// resume`). Through the whole engine on the simulated Phantom Premium 1.5.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/statistics.hpp"
#include "haptic/bench/metrics/pressing_paths.hpp"
#include "haptic/bench/metrics/rate_hardness.hpp"
#include "bench_run.hpp"
#include "stabilizer_log.hpp"

using namespace haptic;
using haptic::test::StabilizerLog;

namespace {

constexpr double kKv = 800.0, kKp = 1000.0, kQ = 0.03e-3, kT = 1e-3;
constexpr double kFreeSpaceTime_s = 0.1;  // extended_sfa's default

const nlohmann::json kSettings = {
    {"extended_sfa", {{"kv", "0.8 N/mm"}, {"rebound", "plain_sfa"}}},
    {"extended_sfa_literal",
     {{"plugin", "extended_sfa"}, {"kv", "0.8 N/mm"}, {"energy_guard", false}, {"rebound", "plain_sfa"}}},
    {"extended_sfa_rebound", {{"plugin", "extended_sfa"}, {"kv", "0.8 N/mm"}, {"rebound", "resume"}}},
};

bench::RunOutcome run(const std::string& scene, const std::string& label, double k_de,
                      const std::vector<std::string>& overrides = {}) {
  return test::bench_run(scene, label, k_de, 0, kSettings, overrides, true);
}

// The issue's hand: rigidly held, 0.25 kg, 500 N/m, 1.5 N*s/m, landing at
// 40 mm/s on the paper's flat surface, pressing 1.2 mm and cycling by 0.3 mm.
const std::vector<std::string> kIssueHand = {
    "operator.coupling=rigid", "operator.mass=0.25 kg", "operator.stiffness=500 N/m",
    "operator.damping=1.5 N*s/m", "operator.script.0.speed=40 mm/s",
    R"(operator.script.1={"type": "press", "depth": "1.2 mm", "speed": "20 mm/s"})",
    "operator.script.3.amplitude=0.3 mm"};

std::vector<bench::ContactEpisode> episodes_of(const bench::RunOutcome& out) {
  return bench::contact_episodes(out.trace);
}

// The tick where the first pressing path from free space ends (the phase
// leaves first_press), from `begin`.
std::size_t first_path_end(const StabilizerLog& g, std::size_t begin) {
  std::size_t i = begin;
  while (i < g.size() && g.phase[i] == 1.0) ++i;
  return i;
}

}  // namespace

TEST_CASE("the first touch rebounds when the swing on the releasing line reaches the shifted boundary",
          "[system][mechanisms]") {
  // The seed's ball on a floor (scenes/flat_wall.json): a constant push F_h
  // on the handle alone (m = 75 g, b_m = 0.5 N*s/m, Coulomb f_c), dropped
  // from a height h onto 5 N/mm, literal extended SFA. From the end of the
  // first path (e_i, f_i, velocity v_i, outward) the handle moves on the line
  // k_v e + dO. While it moves out, friction pushes in with f_c, so the swing
  // is about e_eq = (F_h + f_c - dO)/k_v; w = sqrt(k_v/m); the damping is
  // b_m less the sampled spring's own k_v T/2 (the zero-order hold acts as a
  // negative damper, Colgate: the passivity bound b_m > K T/2),
  // zeta = (b_m - k_v T/2)/(2 m w); A = sqrt((e_i - e_eq)^2 + (v_i/w)^2).
  // The outermost point, after the phase phi (<= pi) it turns through, is
  // e_eq - A exp(-zeta phi); the force is zero at e~ = -dO/k_v, (F_h + f_c)/k_v
  // outside e_eq. So it leaves iff A exp(-zeta phi) > (F_h + f_c)/k_v: from
  // rest, without friction and damping, iff f_i > 2 F_h.
  const double m = 0.075, b = 0.5, push = 1.0, k_de = 5000.0;
  const double w = std::sqrt(kKv / m), zeta = (b - kKv * kT / 2.0) / (2.0 * m * w);
  int rebounds = 0, stays = 0;
  for (const double friction : {0.0, 0.04})  // frictionless, and the profile's
    for (const char* height : {"0.02 mm", "0.05 mm", "0.1 mm", "0.2 mm", "0.4 mm"}) {
      INFO("dropped from " << height << ", friction " << friction << " N");
      const bench::RunOutcome out = run(
          "flat_wall.json", "extended_sfa_literal", k_de,
          {std::string("device.initial_position=[\"0 mm\", \"") + height + "\", \"0 mm\"]", "duration=0.4 s",
           "device.friction=" + std::to_string(friction) + " N"});
      const StabilizerLog g = test::stabilizer_log(out);
      const auto episodes = episodes_of(out);
      REQUIRE(!episodes.empty());
      const std::size_t sw = first_path_end(g, episodes.front().begin);
      REQUIRE(sw < episodes.front().end);
      const double e_i = g.e[sw], f_i = k_de * e_i, d_o = g.offset[sw];
      const double v_i = -(g.true_y[sw] - g.true_y[sw - 1]) / kT;  // de/dt: the handle moves by -de
      REQUIRE(v_i < 0.0);                                          // moving out at the switch
      const double e_eq = (push + friction - d_o) / kKv;
      const double amplitude = std::hypot(e_i - e_eq, v_i / w);
      // The phase from the switch to the outermost point: the state (e - e_eq,
      // de/dt / w) turns from its angle at the switch to pi.
      const double phi = std::numbers::pi - std::atan2(-v_i / w, e_i - e_eq);
      const double reach = amplitude * std::exp(-zeta * phi);
      const bool predicted_leaves = reach > (push + friction) / kKv;
      const bool left = episodes.front().exits;
      INFO("f_i " << f_i << " N, v_i " << v_i << " m/s, swing " << reach << " m against "
                  << (push + friction) / kKv << " m");
      CHECK(left == predicted_leaves);
      if (!left) {
        // Where it turned, against the prediction, within 1.5 counts: half
        // a count each for the reading of the outermost point, for e_i (read
        // in counts) and for the staircase of the quantized line, whose
        // force is k_v times the reading, not the true position.
        double outermost = g.e[sw];
        for (std::size_t i = sw; i < std::min(g.size(), sw + 200); ++i) outermost = std::min(outermost, g.e[i]);
        CHECK(outermost == Approx(e_eq - reach).margin(1.5 * kQ));
      }
      (left ? rebounds : stays) += 1;
    }
  CHECK(rebounds >= 3);  // the heights straddle the condition
  CHECK(stays >= 3);
}

TEST_CASE("rate-hardness averaged over episodes reads (k_de + (N-1) k_v)/N when the first touch rebounds",
          "[system][mechanisms]") {
  // The paper's flat surface with its own hand: the first touch rebounds and
  // the hand comes back within free_space_time, so each re-contact is a
  // bounce rendered on the k_v line (seed §VI gives k_de to the first path
  // after free space only). The benchmark's rate_hardness is the mean over
  // the episodes that start from free space: k_de once, k_v N-1 times. On a
  // line f = k e (+ a constant) sampled at the same tick as e the
  // least-squares slope is k to rounding, hence the tight tolerance.
  for (const std::string label : {"extended_sfa", "extended_sfa_rebound"})
    for (const double k_de : {3000.0, 5000.0, 10000.0}) {
      INFO(label << " at " << k_de << " N/m");
      const bench::RunOutcome out = run("paper/flat_surface.json", label, k_de);
      const auto episodes = episodes_of(out);
      const auto paths = bench::pressing_paths(out.trace, episodes, bench::default_path_hysteresis(out.trace));
      const auto onsets = bench::contact_onsets(out.trace, episodes, paths);
      REQUIRE(onsets.size() >= 2);
      CHECK(onsets.front().rate_hardness_N_per_m == Approx(k_de).epsilon(1e-6));
      double sum = 0.0;
      for (std::size_t k = 0; k < onsets.size(); ++k) {
        sum += onsets[k].rate_hardness_N_per_m;
        if (k == 0) continue;
        const std::size_t ep = onsets[k].episode;
        REQUIRE(ep > 0);
        // A bounce: back within free_space_time of the last exit ...
        CHECK(out.trace.time_s[episodes[ep].begin] - out.trace.time_s[episodes[ep - 1].end - 1] <
              kFreeSpaceTime_s);
        // ... and so on the k_v line.
        CHECK(onsets[k].rate_hardness_N_per_m == Approx(kKv).epsilon(1e-6));
      }
      const double n = static_cast<double>(onsets.size());
      CHECK(out.metrics.rate_hardness == Approx(sum / n).epsilon(1e-9));
      CHECK(out.metrics.rate_hardness == Approx((k_de + (n - 1.0) * kKv) / n).epsilon(1e-6));
    }
}

TEST_CASE("plain_sfa re-contacts: the offset is lost with the contact and every bounce starts on the original "
          "boundary without it",
          "[system][mechanisms]") {
  // The issue's hand (4-6 touches). At the first exit the offset goes with
  // the contact (extended SFA ends a contact where its force reaches zero at
  // the shifted boundary); a bounce starts on the k_v line from the original
  // boundary, f = k_v e, and grows its offset by alpha = q (k_p - k_v) per
  // pressing path, so the final contact displays k_v + n alpha / e.
  for (const std::string label : {"extended_sfa", "extended_sfa_literal"})
    for (const double k_de : {3000.0, 5000.0, 10000.0}) {
      INFO(label << " at " << k_de << " N/m");
      const bench::RunOutcome out = run("paper/flat_surface.json", label, k_de, kIssueHand);
      const StabilizerLog g = test::stabilizer_log(out);
      const auto episodes = episodes_of(out);
      REQUIRE(episodes.size() >= 3);
      // The first contact left on its releasing line with an offset.
      const std::size_t sw = first_path_end(g, episodes[0].begin);
      REQUIRE(sw < episodes[0].end);
      const double f_i = k_de * g.e[sw];
      if (label == "extended_sfa_literal") {
        // Unguarded, it carried the whole offset of eq. (7) out: f_i (1 - k_v/k_de).
        CHECK(g.offset[episodes[0].end - 1] == Approx(f_i * (1.0 - kKv / k_de)).margin(1e-9));
      }
      CHECK(g.offset[episodes[0].end - 1] > 0.0);
      for (std::size_t k = 1; k < episodes.size(); ++k) {
        const std::size_t i = episodes[k].begin;
        INFO("contact " << k << " at t = " << g.t[i] << " s");
        CHECK(g.offset[i] == 0.0);
        CHECK(g.f[i] == Approx(kKv * g.e[i]).margin(1e-9));
      }
      // What the final contact displays: its offset is its updates times
      // alpha, and the benchmark's k_d (median secant of the last 5 paths)
      // is the k_v line plus that offset, below 1.15 k_v.
      const std::size_t last = episodes.back().begin;
      double updates = 0.0;
      for (std::size_t i = last + 1; i < g.size(); ++i)
        if (g.updates[i] != g.updates[i - 1] && g.updates[i] > 0.0) updates += 1.0;
      const double alpha = kQ * (kKp - kKv);
      CHECK(g.offset[g.size() - 1] <= updates * alpha + 1e-9);
      CHECK(out.metrics.displayed_stiffness >= 0.95 * kKv);
      CHECK(out.metrics.displayed_stiffness <= 1.15 * kKv);
    }
}

TEST_CASE("rebound = resume: a bounce comes back on the line it left on and keeps its offset",
          "[system][rebound]") {
  // The same hand, extended SFA with rebound = resume (the energy guard on).
  // The first contact ends where its releasing line k_v e + dO reaches zero,
  // e~ = -dO/k_v (the guard may have bent it down first). The bounce comes
  // back across e~ onto that line: its first force is at most k_v times one
  // sample's travel, and the hand then holds on it, at e = (F - dO)/k_v,
  // where plain_sfa holds it on the k_v line from the original boundary.
  for (const double k_de : {3000.0, 5000.0, 10000.0}) {
    INFO("k_de = " << k_de << " N/m");
    const bench::RunOutcome out = run("paper/flat_surface.json", "extended_sfa_rebound", k_de, kIssueHand);
    const bench::RunOutcome plain = run("paper/flat_surface.json", "extended_sfa", k_de, kIssueHand);
    const StabilizerLog g = test::stabilizer_log(out);
    const auto episodes = episodes_of(out);
    REQUIRE(episodes.size() >= 2);
    const std::size_t last_touch = episodes[0].end - 1, back = episodes[1].begin;
    const double alpha = kQ * (kKp - kKv);
    INFO("left at e = " << g.e[last_touch] << " m with " << g.offset[last_touch] << " N, back at t = " << g.t[back]
                        << " s, e = " << g.e[back] << " m with " << g.offset[back] << " N");
    CHECK(out.trace.time_s[back] - out.trace.time_s[last_touch] < kFreeSpaceTime_s);
    // The line it comes back on reaches zero where the contact ended: between
    // the last touching sample and the next one (the guard's last bend, or
    // one alpha of eq. (4) at the new path's start, shift it by less).
    const double zero_at = -g.offset[back] / kKv;
    CHECK(zero_at <= g.e[last_touch] + alpha / kKv + 1e-12);
    CHECK(zero_at >= g.e[last_touch + 1] - alpha / kKv - 1e-12);
    CHECK(g.e[back] < 0.0);  // outside the original boundary, past the shifted one
    CHECK(g.e[back] >= zero_at - 1e-12);
    const double travel = std::abs(g.true_y[back] - g.true_y[back - 1]);
    CHECK(g.f[back] <= kKv * travel + alpha + 1e-9);
    // Where the hand holds (the script's hold after the cycles, segment 4):
    // on the line of its offset then, e = (F - dO)/k_v within a count; that
    // offset is mostly the kept one (the seed's -alpha per path and the
    // guard's cuts of raises take little), where plain_sfa has rebuilt at
    // most one alpha per pressing path.
    const auto hold = [](const StabilizerLog& h) {
      std::vector<double> e, f, o;
      for (std::size_t i = 0; i < h.size(); ++i)
        if (h.segment[i] == 4.0) e.push_back(h.e[i]), f.push_back(h.f[i]), o.push_back(h.offset[i]);
      REQUIRE(e.size() > 100);
      const auto median = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
      };
      return std::array<double, 3>{median(e), median(f), median(o)};
    };
    const StabilizerLog gp = test::stabilizer_log(plain);
    const auto [e_r, f_r, o_r] = hold(g);
    const auto [e_p, f_p, o_p] = hold(gp);
    double plain_paths = 0.0;  // pressing paths of plain_sfa's contact by the hold's end
    for (std::size_t i = 0; i < gp.size(); ++i)
      if (gp.segment[i] == 4.0) plain_paths = std::max(plain_paths, gp.paths[i]);
    INFO("hold: resume e " << e_r << " m at " << f_r << " N, offset " << o_r << " N; plain_sfa e " << e_p
                           << " m at " << f_p << " N, offset " << o_p << " N; k_de would hold at "
                           << f_r / k_de << " m");
    CHECK(e_r == Approx((f_r - o_r) / kKv).margin(kQ));
    CHECK(e_p == Approx((f_p - o_p) / kKv).margin(kQ));
    CHECK(o_r > 0.5 * g.offset[back]);
    CHECK(o_p <= plain_paths * alpha + 1e-9);  // at most one alpha per path since its start
    // The benchmark's displayed stiffness is no longer the k_v line's.
    CHECK(out.metrics.displayed_stiffness > 2.0 * plain.metrics.displayed_stiffness);
    // The first touch is untouched: rate-hardness k_de.
    const auto paths = bench::pressing_paths(out.trace, episodes, bench::default_path_hysteresis(out.trace));
    const auto onsets = bench::contact_onsets(out.trace, episodes, paths);
    REQUIRE(!onsets.empty());
    CHECK(onsets.front().rate_hardness_N_per_m == Approx(k_de).epsilon(1e-6));
  }
}
