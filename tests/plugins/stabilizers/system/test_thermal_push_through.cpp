// A push above the device's continuous force is held by a wall only until
// the thermal model folds the force limit back (docs/operators.md, "The
// device"; docs/mechanisms.md, "Through the floor"): from then on a
// force-controlled hand or load goes through the floor whatever the
// stabilizer renders. The seed's ball on a floor (scenes/flat_wall.json) on
// the simulated Phantom Premium 1.5, the winding time constant shortened
// to 1 s so that the test is short.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_run.hpp"
#include "stabilizer_log.hpp"

using namespace haptic;

TEST_CASE("a push above the continuous force folds the limit back after tau ln(F^2/(F^2 - F_c^2)) and goes "
          "through the floor",
          "[system][mechanisms]") {
  // A constant 2 N push lands from 0.1 mm onto a damped 1 N/mm floor (the
  // plain spring: what renders it does not matter here) and settles at
  // F = 2 N. The winding heat theta' = (|F|^2 - theta)/tau crosses F_c^2
  // (1.4 N continuous) at tau ln(F^2/(F^2 - F_c^2)) = 0.67 s after contact;
  // then the device applies at most F_c, and the handle (m = 75 g, b_m =
  // 0.5 N*s/m, Coulomb f_c = 0.04 N) accelerates into the floor under
  // F - F_c - f_c: x(t) = v_inf (t - tau_m (1 - exp(-t/tau_m))), v_inf =
  // (F - F_c - f_c)/b_m, tau_m = m/b_m.
  const double tau = 1.0, push = 2.0, continuous = 1.4, m = 0.075, b = 0.5, friction = 0.04;
  const bench::RunOutcome out = test::bench_run(
      "flat_wall.json", "none", 1000.0, 0, nlohmann::json::object(),
      {"operator.force=[\"0 N\", \"-2 N\", \"0 N\"]", "device.thermal_time_constant=1 s",
       "device.initial_position=[\"0 mm\", \"0.1 mm\", \"0 mm\"]", "objects.0.material.damping=5 N*s/m",
       "duration=1 s"},
      true);
  const test::StabilizerLog g = test::stabilizer_log(out);
  const std::vector<double> applied = out.recorder->series("device.applied_force_y_N");  // over the last sample
  std::size_t contact = 0, fold = 0;
  while (contact < g.size() && !(g.e[contact] > 0.0)) ++contact;
  while (fold < g.size() && g.thermal_limited[fold] < 0.5) ++fold;
  REQUIRE(contact < g.size());
  REQUIRE(fold < g.size());
  // The floor holds the handle at F_s = the push to within the static
  // friction and a count of the floor's force (K q = 0.03 N).
  std::vector<double> held(applied.begin() + static_cast<std::ptrdiff_t>(contact + 50),
                           applied.begin() + static_cast<std::ptrdiff_t>(fold));
  std::nth_element(held.begin(), held.begin() + held.size() / 2, held.end());
  const double f_s = held[held.size() / 2];
  CHECK(std::abs(f_s - push) <= friction + 1000.0 * 0.03e-3 + 1e-9);
  const double predicted = g.t[contact] + tau * std::log(f_s * f_s / (f_s * f_s - continuous * continuous));
  // The landing (the ramp up to F_s and its overshoot) heats the winding
  // differently from a steady F_s: by dtheta = sum (F^2 - F_s^2) exp(-(t_f -
  // t)/tau) dt/tau at the fold, which moves the crossing of F_c^2 by
  // -dtheta tau/(F_s^2 - F_c^2) (first order; the rest is below a sample).
  double dtheta = 0.0;
  for (std::size_t i = contact; i < fold; ++i)
    dtheta += (applied[i] * applied[i] - f_s * f_s) * std::exp(-(g.t[fold] - g.t[i]) / tau) * 1e-3 / tau;
  const double correction = -dtheta * tau / (f_s * f_s - continuous * continuous);
  INFO("contact at " << g.t[contact] << " s, held at " << f_s << " N, folded back at " << g.t[fold]
                     << " s, predicted " << predicted << " s, landing correction " << correction << " s");
  CHECK(g.t[fold] == Approx(predicted + correction).margin(2e-3));  // a sample either side
  CHECK(std::abs(correction) < 0.1 * (predicted - g.t[contact]));    // the closed form is most of it
  // From then on the device applies at most F_c ...
  for (std::size_t i = fold + 2; i < g.size(); ++i) CHECK(std::abs(applied[i]) <= continuous + 1e-9);
  // ... and the handle goes into the floor as the capped force lets it.
  const double v_inf = (push - continuous - friction) / b, tau_m = m / b, t = 0.1;
  const double travel = v_inf * (t - tau_m * (1.0 - std::exp(-t / tau_m)));  // 30 mm
  const std::size_t later = fold + static_cast<std::size_t>(t / 1e-3);
  REQUIRE(later < g.size());
  // Tolerance: the fold happens within one sample, and the handle still
  // carries the landing's last few um/s: 5 %.
  CHECK(g.e[later] - g.e[fold] == Approx(travel).epsilon(0.05));
  CHECK(g.e[later] > 10.0 * g.e[fold]);  // far through a floor it rested 2 mm into
}
