// The energy extended SFA's first cycle generates (seed §VI, Fig. 7a): a
// press along k_de and a release along the k_v line to the shifted boundary
// of eq. (7) give the handle G = f_i^2/2 (1/k_v - 1/k_de) = f_i s / 2, with
// f_i the force where the first path ends and s the boundary shift. Checked
// against the simulated device's own bookkeeping (energy_actuator_J, the
// exact work of the applied force on the true position), docs/mechanisms.md,
// "The first cycle's energy".
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/metrics/pressing_paths.hpp"
#include "bench_run.hpp"
#include "stabilizer_log.hpp"

using namespace haptic;
using haptic::test::StabilizerLog;

namespace {

constexpr double kKv = 800.0, kQ = 0.03e-3;

const nlohmann::json kSettings = {
    {"extended_sfa", {{"kv", "0.8 N/mm"}}},
    {"extended_sfa_literal", {{"plugin", "extended_sfa"}, {"kv", "0.8 N/mm"}, {"energy_guard", false}}},
    {"extended_sfa_small_tank", {{"plugin", "extended_sfa"}, {"kv", "0.8 N/mm"}, {"tank_capacity", "0.2 mJ"}}},
};

// One dip into the floor and back, prescribed (the handle follows it whatever
// the force): a 1 Hz sinusoid of 3 mm amplitude from its top, 3 mm above the
// floor, down to `depth` inside and back up past any shifted boundary.
// Inside the floor it moves at under 10 mm/s, so the zero-order hold adds
// little (bounded below).
bench::RunOutcome dip(const std::string& label, double k_de, double depth_m) {
  const double amplitude = 3e-3;
  const nlohmann::json motion = {{"type", "prescribed_motion"},
                                 {"center", {0.0, amplitude - depth_m, 0.0}},
                                 {"amplitude", {0.0, amplitude, 0.0}},
                                 {"frequency", "1 Hz"},
                                 {"phase", std::numbers::pi / 2}};
  return test::bench_run("paper/flat_surface.json", label, k_de, 0, kSettings,
                         {"operator=" + motion.dump(), "device.friction=0 N", "duration=1 s"}, true);
}

}  // namespace

TEST_CASE("extended SFA's first cycle gives the handle f_i^2/2 (1/k_v - 1/k_de), as the device measures it",
          "[system][mechanisms]") {
  for (const std::string label : {"extended_sfa_literal", "extended_sfa"})
    for (const double k_de : {3000.0, 5000.0, 10000.0}) {
      INFO(label << " at " << k_de << " N/m");
      // To 1.2 N on the k_de line: within the default tank (1.2 mJ), so the
      // guarded form must not differ from the literal one.
      const bench::RunOutcome out = dip(label, k_de, 1.2 / k_de);
      const StabilizerLog g = test::stabilizer_log(out);
      const auto episodes = bench::contact_episodes(out.trace);
      REQUIRE(episodes.size() == 1);  // one contact from free space back to free space
      const bench::ContactEpisode& ep = episodes.front();
      REQUIRE(ep.exits);
      // Where the first path ended: the sample the phase leaves first_press.
      std::size_t sw = ep.begin;
      while (sw < ep.end && g.phase[sw] == 1.0) ++sw;
      REQUIRE(sw < ep.end);
      const double e_i = g.e[sw], f_i = k_de * e_i;
      CHECK(g.offset[sw] == Approx(f_i - kKv * e_i).margin(1e-9));  // the releasing line passes (e_i, f_i)
      const double G = 0.5 * f_i * f_i * (1.0 / kKv - 1.0 / k_de);
      // The device's exact work of the applied force over the contact.
      const double measured = out.trace.actuator_energy_J[ep.end - 1] - out.trace.actuator_energy_J[ep.begin - 1];
      // The zero-order hold: the force computed at tick n is held over the
      // sample after it, so when the handle crosses into another count
      // during a sample, the old force acts for the rest of that sample
      // (pressing: absorbs less; releasing: gives more). Each force step
      // |f(n) - f(n-1)| thus errs by at most itself times the true travel
      // over sample n-1. The half counts of the staircase cancel between
      // press and release to first order, leaving at most k_de q^2.
      double zoh = k_de * kQ * kQ;
      for (std::size_t i = ep.begin; i < ep.end; ++i)
        zoh += std::abs(g.f[i] - g.f[i - 1]) * std::abs(g.true_y[i] - g.true_y[i - 1]);
      INFO("f_i = " << f_i << " N, G = " << G * 1e3 << " mJ, device " << measured * 1e3 << " mJ, ZOH bound "
                    << zoh * 1e3 << " mJ");
      CHECK(std::abs(measured - G) <= zoh);
      CHECK(zoh < 0.06 * G);  // the bound is tight enough to test the formula
      // The shift of eq. (7), s = f_i (1/k_v - 1/k_de), where the benchmark
      // saw the force reach zero (within a count), and G = f_i s / 2.
      const double s = f_i * (1.0 / kKv - 1.0 / k_de);
      CHECK(out.metrics.boundary_shift == Approx(s).margin(kQ));
      CHECK(G == Approx(0.5 * f_i * s));
    }
}

TEST_CASE("with a tank smaller than G the guarded first cycle gives at most the tank", "[system][mechanisms]") {
  // 0.2 mJ against G = 0.58 mJ at 5 N/mm: the guard bends the release down,
  // so what the handle got is the capacity plus what the contact's b_m
  // dissipation refilled (the device's figure bounds the credit from above).
  const double k_de = 5000.0;
  const bench::RunOutcome out = dip("extended_sfa_small_tank", k_de, 1.2 / k_de);
  const auto episodes = bench::contact_episodes(out.trace);
  REQUIRE(!episodes.empty());
  const bench::ContactEpisode& ep = episodes.front();
  const double measured = out.trace.actuator_energy_J[ep.end - 1] - out.trace.actuator_energy_J[ep.begin - 1];
  const double dissipated = out.trace.dissipated_energy_J[ep.end - 1] - out.trace.dissipated_energy_J[ep.begin - 1];
  INFO("device " << measured * 1e3 << " mJ, dissipated " << dissipated * 1e3 << " mJ");
  CHECK(measured <= 0.2e-3 + dissipated);
  CHECK(measured >= 0.8 * 0.2e-3);  // and the tank is spent, not refused
}
