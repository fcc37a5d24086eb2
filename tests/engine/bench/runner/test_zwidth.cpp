// Z-width over an operator population: a bracket around the plain spring's
// limit, the displayed stiffness the population felt there, and the stable
// fraction's role.
#include <catch2/catch.hpp>

#include <cmath>

#include "haptic/bench/runner/zwidth.hpp"
#include "test_paths.hpp"

using namespace haptic::bench;

namespace {
ZWidthOptions options(double fraction) {
  ZWidthOptions o;
  o.stabilizers = {"none"};
  o.operators = 4;
  o.min_stable_fraction = fraction;
  o.k_min_N_per_m = 500.0;
  o.k_max_N_per_m = 20000.0;
  o.steps = 4;
  o.duration_s = 3.0;
  o.jobs = 1;
  return o;
}
}  // namespace

TEST_CASE("zwidth: the plain spring's K_max is bracketed, and the population felt K there", "[bench][zwidth]") {
  const auto file = haptic::test::scene_path("paper/flat_surface.json");
  const auto cells = zwidth(file, haptic::test::registry(), options(1.0));
  REQUIRE(cells.size() == 1);
  const auto& c = cells[0];
  INFO(c.note);
  REQUIRE(std::isfinite(c.k_stable_N_per_m));
  REQUIRE(std::isfinite(c.k_unstable_N_per_m));
  CHECK(c.k_stable_N_per_m < c.k_unstable_N_per_m);
  // Four bisection steps in log K between 0.5 and 20 N/mm: a bracket ratio of (40)^(1/16).
  CHECK(c.k_unstable_N_per_m / c.k_stable_N_per_m == Approx(std::pow(40.0, 1.0 / 16.0)).epsilon(1e-9));
  CHECK(c.passivity_bound_N_per_m == Approx(1000.0));
  CHECK_THAT(c.note, Catch::Contains("operator sample"));
  // A plain spring displays what it renders.
  CHECK(c.displayed_median_N_per_m == Approx(c.k_stable_N_per_m).epsilon(0.05));
  CHECK(c.displayed_q1_N_per_m <= c.displayed_median_N_per_m);
  CHECK(c.displayed_q3_N_per_m >= c.displayed_median_N_per_m);

  // Asking for none of the population to be stable finds every K stable.
  const auto lenient = zwidth(file, haptic::test::registry(), options(0.0));
  CHECK(lenient[0].k_stable_N_per_m == 20000.0);
  CHECK(std::isnan(lenient[0].k_unstable_N_per_m));
}
