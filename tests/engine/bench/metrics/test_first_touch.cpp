// Seed eq. 6 on the first touch, the re-contacts apart, and the flags of a
// run the device's limits decided, each on a synthetic trace with a known
// answer.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "haptic/bench/metrics/run_metrics.hpp"

using namespace haptic::bench;

namespace {

constexpr double kT = 1e-3;

// Contacts one after another, each a 30 ms press at 20 mm/s into a spring of
// its own stiffness and out again, 50 ms of free space between them.
ContactTrace touches(std::initializer_list<double> stiffness) {
  ContactTrace tr;
  tr.period_s = kT;
  int i = 0;
  auto tick = [&](double e, double f) {
    ++i;
    tr.push_back(i * kT, e, f, e > 0 || f > 0, false, 0);
  };
  for (double k : stiffness) {
    for (int n = 0; n < 50; ++n) tick(-1e-3, 0.0);
    for (int n = 0; n < 30; ++n) tick(0.02 * (n + 1) * kT, k * 0.02 * (n + 1) * kT);
    for (int n = 29; n >= 0; --n) tick(0.02 * n * kT, k * 0.02 * n * kT);
  }
  for (int n = 0; n < 50; ++n) tick(-1e-3, 0.0);
  return tr;
}

}  // namespace

TEST_CASE("first-touch rate-hardness is the first contact's, the re-contacts are apart", "[metrics][claims]") {
  // Extended SFA's pattern after a rebound: k_de on the first touch, k_v after.
  const double k_de = 5000.0, k_v = 800.0;
  const auto m = compute_metrics(touches({k_de, k_v, k_v, k_v}), MetricsContext{{k_de}, {"wall"}, {}});
  CHECK(m.first_touch_rate_hardness == Approx(k_de).epsilon(1e-9));
  CHECK(m.recontacts == 3);
  CHECK(m.recontact_rate_hardness == Approx(k_v).epsilon(1e-9));
  // The mean over every contact mixes the two (the old figure: 1.85 N/mm).
  CHECK(m.rate_hardness == Approx((k_de + 3 * k_v) / 4).epsilon(1e-9));
  REQUIRE(m.rate_hardness_per_contact.size() == 4);
  CHECK(m.rate_hardness_per_contact[0] == Approx(k_de).epsilon(1e-9));
  CHECK(m.rate_hardness_per_contact[3] == Approx(k_v).epsilon(1e-9));
  REQUIRE(m.objects.size() == 1);
  CHECK(m.objects[0].first_touch_rate_hardness == Approx(k_de).epsilon(1e-9));

  const auto one = compute_metrics(touches({k_de}), MetricsContext{{k_de}, {"wall"}, {}});
  CHECK(one.recontacts == 0);
  CHECK(std::isnan(one.recontact_rate_hardness));
}

TEST_CASE("a run held at the force limit or pushed through the wall is flagged", "[metrics][claims]") {
  // The Phantom Premium profile's numbers: 8.5 N peak, b_m 0.5 N*s/m at 1 kHz
  // (k_p = 1 N/mm, the softest rendered line 0.8 N/mm).
  ContactTrace tr;
  tr.period_s = kT;
  tr.max_force_N = 8.5;
  tr.damping_N_s_per_m = 0.5;
  const double through = 8.5 / 800.0;  // 10.6 mm: min(5 N/mm, 0.8 N/mm) sets it
  auto run = [&](int limited_ticks, double deepest) {
    ContactTrace t = tr;
    for (int i = 0; i < 400; ++i) {
      const double e = deepest * std::min(1.0, (i + 1) / 100.0);
      t.push_back((i + 1) * kT, e, 1.4, true, i >= 400 - limited_ticks, 0);
    }
    return device_limits(t, std::vector<double>{5000.0});
  };
  const DeviceLimits clean = run(0, 2e-3);
  CHECK(clean.flags().empty());
  CHECK(clean.through_depth_m == Approx(through));
  // 0.19 s on the limit is a clipped press; 0.2 s is a wall that gives way.
  CHECK_FALSE(run(190, 2e-3).force_limited);
  CHECK(run(200, 2e-3).force_limited);
  CHECK(run(200, 2e-3).flags() == std::vector<std::string>{"force_limited"});
  CHECK_FALSE(run(0, 0.99 * through).through_object);
  const DeviceLimits deep = run(0, 1.01 * through);
  CHECK(deep.through_object);
  CHECK(deep.deepest_m == Approx(1.01 * through));
  // Without the device's damping, the wall's own stiffness sets the depth.
  ContactTrace unknown = tr;
  unknown.damping_N_s_per_m = 0.0;
  unknown.push_back(kT, 1e-3, 1.0, true, false, 0);
  CHECK(device_limits(unknown, std::vector<double>{5000.0}).through_depth_m == Approx(8.5 / 5000.0));
}
