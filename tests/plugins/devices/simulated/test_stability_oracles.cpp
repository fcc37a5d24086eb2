// The oracles the simulated device must meet (issue 3): the sampled-spring
// stability boundary 2 b_m / T, its shift with one sample of delay, the
// energy a zero-order-hold spring generates under a prescribed sinusoid,
// and the seed's buzzing 5 N/mm wall under a light grasp.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "haptic/bench/verdicts/stability.hpp"
#include "sim_helpers.hpp"

using namespace haptic::test::sim;
using namespace haptic::bench;

namespace {

struct Pair {
  double b, T, q;
};

// Constant push of 1 N onto a wall at y = 0, starting 0.2 mm above the
// spring's equilibrium, at rest; no friction.
StabilityResult push_on_wall(const Pair& p, double K, int delay, double seconds = 2.0) {
  nlohmann::json section = {{"model", "oracle"},        {"mass", 0.075},  {"damping", p.b},
                            {"friction", 0.0},          {"rate", 1.0 / p.T}, {"encoder_resolution", p.q},
                            {"max_force", 8.5},         {"delay_samples", delay}};
  section["initial_position"] = {0.0, -1.0 / K + 0.2e-3, 0.0};
  auto d = make_device(section, {{"type", "constant_push"}, {"force", {"0 N", "-1 N", "0 N"}}});
  const auto r = run_wall(*d, K, seconds);
  StabilityOptions o;
  o.encoder_step_m = p.q;
  return classify_stability({r.t, r.y, r.contact, {}}, 0.1, seconds, o);
}

}  // namespace

TEST_CASE("oracle 1: plain spring stable at 0.8 k_p, unstable at 1.25 k_p, k_p = 2 b_m / T",
          "[simulated][oracle]") {
  const Pair pairs[] = {{0.5, 1e-3, 0.03e-3}, {1.0, 0.5e-3, 0.0}, {2.0, 1e-3, 0.01e-3}, {0.25, 0.25e-3, 0.0}};
  for (const auto& p : pairs) {
    const double kp = 2.0 * p.b / p.T;
    const auto below = push_on_wall(p, 0.8 * kp, 0);
    const auto above = push_on_wall(p, 1.25 * kp, 0);
    INFO("b_m = " << p.b << " N*s/m, T = " << p.T << " s, q = " << p.q << " m");
    INFO("0.8 k_p: " << below.reason << "; 1.25 k_p: " << above.reason);
    CHECK(below.stable());
    CHECK_FALSE(above.stable());
  }
}

TEST_CASE("oracle 2: one sample of delay moves the boundary to 2 b_m / (3 T)", "[simulated][oracle]") {
  const Pair pairs[] = {{0.5, 1e-3, 0.0}, {2.0, 1e-3, 0.0}, {1.0, 0.5e-3, 0.0}};
  for (const auto& p : pairs) {
    const double kd = 2.0 * p.b / (3.0 * p.T);
    const auto below = push_on_wall(p, 0.8 * kd, 1);
    const auto above = push_on_wall(p, 1.25 * kd, 1);
    // And the undelayed boundary is no longer safe: 0.8 k_p is unstable with the delay.
    const auto old = push_on_wall(p, 0.8 * 3.0 * kd, 1);
    INFO("b_m = " << p.b << ", T = " << p.T << ": " << below.reason << " | " << above.reason);
    CHECK(below.stable());
    CHECK_FALSE(above.stable());
    CHECK_FALSE(old.stable());
  }
}

TEST_CASE("oracle 3: the ZOH spring returns K A^2 (1 - cos wT)/(2T) per unit time under a sinusoid",
          "[simulated][oracle][energy]") {
  struct Case {
    double K, f, A, b;
  };
  const Case cases[] = {{900.0, 10.0, 1e-3, 0.5},
                        {1100.0, 10.0, 1e-3, 0.5},
                        {5000.0, 25.0, 0.5e-3, 0.5},
                        {800.0, 4.0, 2e-3, 2.0}};
  for (const auto& c : cases) {
    const double T = 1e-3, w = 2 * std::numbers::pi * c.f, period = 1.0 / c.f;
    nlohmann::json section = {{"model", "oracle"}, {"mass", 0.075},       {"damping", c.b},
                              {"friction", 0.0},   {"rate", 1.0 / T},     {"max_force", 100.0},
                              {"encoder_resolution", 0.0}};
    // Centre 3 A inside the wall so the unilateral spring never lets go.
    auto d = make_device(section, {{"type", "prescribed_motion"},
                                   {"center", {0.0, -3.0 * c.A, 0.0}},
                                   {"amplitude", {0.0, c.A, 0.0}},
                                   {"frequency", c.f}});
    const int periods = 4;
    run_wall(*d, c.K, periods * period);
    const double generated = d->energy().actuator_J / periods;
    const double expected = c.K * c.A * c.A * (1 - std::cos(w * T)) / (2 * T) * period;
    const double damper = c.b * w * w * c.A * c.A / 2 * period;
    INFO("K = " << c.K << ", f = " << c.f << ": generated " << generated << " J/period, expected "
                << expected << ", damper " << d->energy().damping_J / periods);
    CHECK(generated == Approx(expected).epsilon(0.01));
    CHECK(d->energy().damping_J / periods == Approx(damper).epsilon(0.01));
    // Net: the device's damping wins when K < 2 b / T (exactly: below
    // 2 b / T * (wT)^2 / (2 (1 - cos wT)), a hair above it).
    CHECK((damper > generated) == (c.K < 2 * c.b / T));
  }
}

namespace {
StabilityResult hand_on_wall(double K, double& hold_start) {
  auto section = load_profile("phantom_premium_1_5");
  section["initial_position"] = {"0 mm", "5 mm", "0 mm"};
  // A light grasp (the defaults, docs/operators.md) reaching the floor at
  // 50 mm/s: enough of a contact transient to start the buzz that the
  // device's friction (0.04 N) would absorb below about 0.1 mm.
  const nlohmann::json op = {{"type", "hand"},
                             {"script", {{{"type", "approach"}, {"distance", "5 mm"}, {"speed", "50 mm/s"}},
                                         {{"type", "press"}, {"force", "1 N"}, {"speed", "10 mm/s"}},
                                         {{"type", "hold"}, {"duration", "3 s"}}}}};
  auto d = make_device(section, op, 3);
  const auto r = run_wall(*d, K, 2.5);
  hold_start = first_contact_time(r.t, r.contact) + 0.5;
  StabilityOptions o;
  o.encoder_step_m = d->info().encoder_resolution_m;
  return classify_stability({r.t, r.y, r.contact, {}}, hold_start, 2.5, o);
}
}  // namespace

TEST_CASE("seed §V-B: a lightly held hand buzzes on a 5 N/mm wall and is stable at 0.8 N/mm",
          "[simulated][oracle][hand]") {
  double t0 = 0;
  const auto soft = hand_on_wall(800.0, t0);
  INFO("0.8 N/mm: " << soft.reason);
  CHECK(soft.stable());
  const auto hard = hand_on_wall(5000.0, t0);
  INFO("5 N/mm: " << hard.reason);
  CHECK_FALSE(hard.stable());
}

