// How fast SFA's offset grows per pressing path under each update rule, and
// what that leaves of the seed's "within a few in-contact cycles" (Fig. 6c),
// checked on the simulated Phantom Premium 1.5 through the whole engine
// (docs/mechanisms.md, "Offset growth" and "The most favourable hand").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_run.hpp"
#include "stabilizer_log.hpp"

using namespace haptic;
using haptic::test::CountedPath;
using haptic::test::StabilizerLog;

namespace {

// The Phantom Premium 1.5 profile: k_p = 2 b_m / T = 1 N/mm, q = 0.03 mm;
// every label below renders k_v = 0.8 N/mm.
constexpr double kKp = 1000.0, kKv = 800.0, kQ = 0.03e-3;

const nlohmann::json kSettings = {
    {"sfa", {{"kv", "0.8 N/mm"}}},
    {"sfa_every_sample", {{"plugin", "sfa"}, {"kv", "0.8 N/mm"}, {"offset_update", "every_sample"}}},
    {"sfa_budget", {{"plugin", "sfa"}, {"kv", "0.8 N/mm"}, {"offset_update", "energy_budget"}}},
};

StabilizerLog run(const std::string& label, double k_de, const std::vector<std::string>& overrides) {
  return test::stabilizer_log(test::bench_run("paper/flat_surface.json", label, k_de, 0, kSettings, overrides, true));
}

// A stiff, rigidly held hand without tremor on a frictionless device, so
// that the pressing paths are the hand's own (no dither paths): it lands at
// a few mm/s and then runs `cycles` (script segments, JSON).
std::vector<std::string> steady_hand(const nlohmann::json& cycles, const char* duration) {
  nlohmann::json script = nlohmann::json::array(
      {{{"type", "approach"}, {"distance", "4.5 mm"}, {"speed", "20 mm/s"}},
       {{"type", "press"}, {"force", "1.2 N"}, {"speed", "2 mm/s"}}});
  for (const auto& c : cycles) script.push_back(c);
  const nlohmann::json hand = {{"type", "hand"},          {"coupling", "rigid"}, {"mass", "0.3 kg"},
                               {"stiffness", "1000 N/m"}, {"damping", "10 N*s/m"}, {"script", script}};
  return {"operator=" + hand.dump(), "device.friction=0 N", std::string("duration=") + duration};
}

nlohmann::json force_cycles(double high_N, double low_N, int count, const char* speed = "2 mm/s") {
  return {{"type", "force_cycles"}, {"high", std::to_string(high_N) + " N"}, {"low", std::to_string(low_N) + " N"},
          {"speed", speed}, {"count", count}};
}

// The shallowest e between the previous path's deepest tick and this path's
// start: where this path began (the stabilizer credits from there).
double path_origin(const StabilizerLog& g, const CountedPath& previous, const CountedPath& p) {
  double low = g.e[p.begin];
  for (std::size_t i = previous.peak; i < p.begin; ++i) low = std::min(low, g.e[i]);
  return low;
}

}  // namespace

TEST_CASE("first_sample: every offset update is one encoder count of k_p - k_v (seed eq. 5)",
          "[system][mechanisms]") {
  // The paper's flat surface with its own hand (tremor, noise, the profile's
  // friction) at 10 N/mm. Eq. (5) takes the change of e over the one sample
  // where the path start is detected; near a reversal the handle moves less
  // than a count per sample (30 mm/s), so that change is one count:
  // alpha = q (k_p - k_v) = 6 mN, whatever the hand does.
  const StabilizerLog g = run("sfa", 10000.0, {});
  const double alpha = kQ * (kKp - kKv);
  int updates = 0;
  double raised = 0.0;
  for (std::size_t i = 1; i < g.size(); ++i) {
    if (g.updates[i] == g.updates[i - 1] || g.updates[i] == 0.0) continue;
    ++updates;
    INFO("t = " << g.t[i] << " s");
    // k_d stays below k_de, so every update is +alpha (to rounding).
    CHECK(g.alpha[i] == Approx(alpha).margin(1e-12));
    raised += g.alpha[i];
  }
  REQUIRE(updates >= 5);
  // Between updates the offset does not move: the last contact's offset is
  // its updates times alpha, and it is all the offset there is.
  const std::size_t last = g.size() - 1;
  double in_last_contact = 0.0;
  for (std::size_t i = last; i > 0 && g.paths[i] > 0.0; --i)
    if (g.updates[i] != g.updates[i - 1] && g.updates[i] > 0.0) in_last_contact += g.alpha[i];
  CHECK(g.offset[last] == Approx(in_last_contact).margin(1e-9));
  CHECK(raised >= in_last_contact - 1e-12);
  // To display k_de at the scene's 1.5 N the offset must reach
  // F (1 - k_v/k_de) = 1.38 N: 230 paths at 6 mN; the scene gives ~10.
  const double needed = 1.5 * (1.0 - kKv / 10000.0) / alpha;
  CHECK(needed == Approx(230.0).epsilon(0.01));
  CHECK(updates < 0.1 * needed);
}

TEST_CASE("every_sample: a press adds (1 - k_v/k_p) of its force rise; the offset lasts while it stays below "
          "the ease-off force",
          "[system][mechanisms]") {
  // Force cycles between 1.2 N and F_lo = 0.85 N on a 10 N/mm floor. Each
  // press rises along k_p, so it adds (k_p - k_v)(e_peak - e_start) = (1 -
  // k_v/k_p) (F_hi - F_lo) = 0.07 N. Plain SFA keeps the offset only while
  // the ease-off stays inside the original boundary, where the force is
  // still dO: once dO > F_lo the next ease-off leaves the wall and the offset
  // is dropped (eq. 3). So the contact survives ceil(F_lo / 0.07) = 13
  // presses, and the last one displays at most k_p F_hi/(F_hi - F_lo).
  const double hi = 1.2, lo = 0.85;
  const StabilizerLog g = run("sfa_every_sample", 10000.0,
                              steady_hand(nlohmann::json::array({force_cycles(hi, lo, 20)}), "14 s"));
  const std::vector<CountedPath> paths = test::counted_paths(g);
  REQUIRE(paths.size() >= 10);
  const double gain = (1.0 - kKv / kKp) * (hi - lo);
  int in_contact_presses = 0, first_contact_presses = -1;
  double largest_kd = 0.0;
  for (std::size_t k = 1; k < paths.size(); ++k) {
    const CountedPath &p = paths[k], &prev = paths[k - 1];
    if (g.paths[p.begin] < 2.0) {  // a new contact: its first path gets no update
      INFO("a new contact at t = " << g.t[p.begin] << " s");
      CHECK(g.offset[p.peak] == 0.0);  // the offset was dropped with the contact
      if (first_contact_presses < 0) first_contact_presses = in_contact_presses;
      continue;
    }
    if (first_contact_presses >= 0) continue;  // the landings after a loss are no presses of the hand
    ++in_contact_presses;
    INFO("path at t = " << g.t[p.begin] << " s");
    // The whole rise of the path, credited from where it began (exact: the
    // positions are whole counts).
    CHECK(g.offset[p.peak] - g.offset[prev.peak] ==
          Approx((kKp - kKv) * (g.e[p.peak] - path_origin(g, prev, p))).margin(1e-9));
    // The hand turns within a count of force of its targets, so each press
    // adds the gain to within two counts of the k_p line (0.012 N).
    CHECK(g.offset[p.peak] - g.offset[prev.peak] == Approx(gain).margin((kKp - kKv) * 2.0 * kQ));
    largest_kd = std::max(largest_kd, g.f[p.peak] / g.e[p.peak]);
  }
  // The contact was lost once, after the predicted number of presses
  // (+-1 for the +-2 counts per press above, summed over 13 presses).
  const int predicted = static_cast<int>(std::ceil(lo / gain));
  INFO("in-contact presses before the first contact loss: " << first_contact_presses);
  CHECK(first_contact_presses >= predicted - 1);
  CHECK(first_contact_presses <= predicted + 1);
  // k_d at the last press: F_hi over (F_hi - dO)/k_v with dO < F_lo + gain,
  // below k_p F_hi/(F_hi - F_lo) (4 N/mm, far from 10): one count of
  // penetration of tolerance.
  const double bound = kKp * hi / (hi - lo);
  CHECK(largest_kd <= hi / (hi / bound - kQ));
  CHECK(largest_kd < 0.5 * 10000.0);
}

TEST_CASE("energy_budget: the offset ramps at offset_rate toward f_last (1 - k_v/k_de), only while pressing",
          "[system][mechanisms]") {
  // sfa with offset_update = energy_budget (docs/stabilizers.md): at a path
  // start with k_d <= k_de the target is min(f (1 - k_v/k_de), f - k_v m)
  // with f the last path's peak force and m = 3 counts; the offset climbs at
  // offset_rate T = 20 mN per sample while the path presses, and the guard
  // caps it. A force-controlled hand gently cycling 1.2/1.1 N on 10 N/mm.
  const StabilizerLog g = run("sfa_budget", 10000.0,
                              steady_hand(nlohmann::json::array({force_cycles(1.2, 1.1, 10, "1 mm/s")}), "8 s"));
  const std::vector<CountedPath> paths = test::counted_paths(g);
  REQUIRE(paths.size() >= 5);
  const double step = 20.0 * 1e-3, margin = 3.0 * kQ;
  double largest_rise = 0.0;
  for (std::size_t k = 1; k < paths.size(); ++k) {
    const CountedPath &p = paths[k], &prev = paths[k - 1];
    const double f_last = g.f[prev.peak];
    const double target = std::min(f_last * (1.0 - kKv / 10000.0), f_last - kKv * margin);
    for (std::size_t i = p.begin; i < p.end; ++i) {
      const double rise = g.offset[i] - g.offset[i - 1];
      largest_rise = std::max(largest_rise, rise);
      INFO("t = " << g.t[i] << " s, path from " << g.t[p.begin] << " s");
      if (rise > 1e-12) {
        CHECK(rise <= step + 1e-12);              // the ramp, never a step
        CHECK(g.offset[i] <= target + 1e-9);      // never past this path's target
        CHECK(g.phase[i] == 2.0);                 // only while pressing
      }
    }
  }
  CHECK(largest_rise == Approx(step).margin(1e-12));
}

namespace {

// One run of the most favourable hand with the ease-off forces found so far
// (`lows`): it presses to F each cycle and eases off to the force the wall
// has two counts inside the original boundary, low_j = dO_j + 2 q k_v, with
// the offset dO_j the stabilizer has after press j.
StabilizerLog favourable(double k_de, double force_N, const std::vector<double>& lows, double e_lo_m) {
  nlohmann::json cycles = nlohmann::json::array();
  cycles.push_back(force_cycles(force_N, kKv * e_lo_m, 1));  // the first ease-off: no offset yet
  for (double low : lows) cycles.push_back(force_cycles(force_N, low, 1));
  cycles.push_back(force_cycles(force_N, 0.0, 1));  // the press being scheduled; its low comes next
  const int seconds = 4 + 3 * static_cast<int>(lows.size() + 1);
  return run("sfa_every_sample", k_de, steady_hand(cycles, (std::to_string(seconds) + " s").c_str()));
}

}  // namespace

TEST_CASE("every_sample: the most favourable hand needs ln(k_de/k_v)/ln(k_p/k_v) in-contact presses",
          "[system][mechanisms][long]") {
  // The hand presses to F = 1.2 N and eases off each time to just above the
  // offset (two counts inside the original boundary: closer, and a count of
  // quantization could end the contact). A press from e_lo rises along k_p,
  // so the force above the offset at the peak, u = F - dO, shrinks by k_v/k_p
  // per press: u_{j+1} = (k_v/k_p) u_j + (1 - k_v/k_p) k_v e_lo, and
  //   e_peak,j = e_lo + (k_v/k_p)^(j-1) (F - k_v e_lo)/k_p,  k_d,j = F/e_peak,j.
  // With e_lo -> 0, k_d,j = k_v (k_p/k_v)^j: k_de after ln(k_de/k_v)/ln(k_p/k_v)
  // presses (11.3, 8.2, 5.9 at 10, 5, 3 N/mm), independent of F.
  const double force = 1.2, e_lo = 2.0 * kQ, r = kKv / kKp;
  for (const double k_de : {3000.0, 5000.0, 10000.0}) {
    INFO("k_de = " << k_de << " N/m");
    // Predicted: the first press with k_d >= 0.9 k_de (the benchmark's 10 %).
    int predicted = 0;
    for (int j = 1; predicted == 0 && j < 60; ++j)
      if (force / (e_lo + std::pow(r, j - 1) * (force - kKv * e_lo) / kKp) >= 0.9 * k_de) predicted = j;
    const double ideal = std::log(0.9 * k_de / kKv) / std::log(kKp / kKv);  // e_lo -> 0
    CHECK(predicted >= std::ceil(ideal));
    // Schedule the hand press by press: the prefix of each run is the same
    // simulation (deterministic), so the offset read after press j sets the
    // ease-off of press j.
    std::vector<double> lows;
    int measured = 0;
    StabilizerLog g;
    std::size_t left = 0;
    for (int j = 1; measured == 0 && j <= predicted + 2; ++j) {
      g = favourable(k_de, force, lows, e_lo);
      const std::vector<CountedPath> paths = test::counted_paths(g);
      // Press j: the deepest path of its segment (2 + j) before the
      // placeholder ease-off leaves the wall.
      left = g.size();
      for (std::size_t i = 0; i < g.size() && left == g.size(); ++i)
        if (g.segment[i] == 2.0 + j && g.touching[i] != 1.0) left = i;
      const CountedPath* press = nullptr;
      for (const CountedPath& p : paths)
        if (g.segment[p.peak] == 2.0 + j && p.peak < left && (press == nullptr || g.e[p.peak] > g.e[press->peak]))
          press = &p;
      REQUIRE(press != nullptr);
      const double kd = g.f[press->peak] / g.e[press->peak];
      const double e_pred = e_lo + std::pow(r, j - 1) * (force - kKv * e_lo) / kKp;
      INFO("press " << j << ": k_d " << kd << " N/m, e_peak " << g.e[press->peak] << " m (predicted " << e_pred
                    << " m), offset " << g.offset[press->peak] << " N");
      // The hand turns within one count of force (k_p q = 0.03 N) of F, and
      // the penetration is read in whole counts: e_peak within 1.5 counts.
      CHECK(std::abs(g.e[press->peak] - e_pred) <= 1.5 * kQ);
      if (kd >= 0.9 * k_de) measured = j;
      // The offset the ease-off of press j will meet: dither paths at the
      // turn may still add a count after the peak, so the largest the
      // stabilizer had in that segment while in contact.
      double offset = 0.0;
      for (std::size_t i = press->peak; i < left; ++i) offset = std::max(offset, g.offset[i]);
      lows.push_back(offset + kKv * e_lo);
    }
    // Never out of contact from the first ease-off to the last press.
    for (std::size_t i = 0; i < left; ++i)
      if (g.segment[i] >= 2.0) REQUIRE(g.touching[i] == 1.0);
    INFO("presses to 0.9 k_de: measured " << measured << ", predicted " << predicted << ", ideal " << ideal);
    // One count at e_peak (4-13 counts near the end) moves k_d by about one
    // factor k_p/k_v, so the count may differ by one press.
    CHECK(measured >= predicted - 1);
    CHECK(measured <= predicted + 1);
  }
}
