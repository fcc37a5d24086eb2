// Z-width over an operator population: a bracket around the plain spring's
// limit, the displayed stiffness the population felt there, the stable
// fraction's role, and the search (early stops, helping threads) equal to its definition.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/runner/cell_statistics.hpp"
#include "haptic/bench/runner/zwidth.hpp"
#include "haptic/scene.hpp"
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

namespace {

// The search as defined (haptic/bench/runner/zwidth.hpp), one run after the
// other and every run to its end: bisection in log K of "at most `allowed`
// of samples 1 .. operators unstable", read from the sample found unstable
// at the lowest K so far up (ties and samples never found unstable in index
// order), stopping at the first sample past `allowed` that fails.
ZWidthCell reference_search(const std::filesystem::path& file, const ZWidthOptions& o) {
  SharedRegistry shared{haptic::test::registry(), {}};
  const haptic::Scene base = haptic::load_scene(file, {});
  ZWidthCell c;
  const int allowed = o.operators - static_cast<int>(std::ceil(o.min_stable_fraction * o.operators - 1e-9));
  std::vector<double> displayed;
  std::string first_failure;
  // Per sample 1 .. operators (index 0 unused): the lowest K it failed at so far.
  std::vector<double> failed_at(static_cast<std::size_t>(o.operators) + 1, std::numeric_limits<double>::infinity());
  const auto stable = [&](double k) {
    int failed = 0;
    first_failure.clear();
    std::vector<std::pair<double, int>> by_failure;
    for (int op = 1; op <= o.operators; ++op) by_failure.emplace_back(failed_at[static_cast<std::size_t>(op)], op);
    std::sort(by_failure.begin(), by_failure.end());  // (K, index): ties by index
    std::vector<double> kd;
    for (const auto& [unused, op] : by_failure) {
      const auto scene = scene_for_run(base, RunSpec{0, 0, o.stabilizers[0], k, 0, op}, o.settings, shared);
      const RunOutcome out = simulate(scene, shared, false, {}, o.duration_s);
      ++c.runs;
      kd.push_back(out.metrics.displayed_stiffness);
      if (!out.metrics.stable) {
        if (failed == 0) first_failure = "operator sample " + std::to_string(op) + ": " + out.metrics.stability_reason;
        failed_at[static_cast<std::size_t>(op)] = std::min(failed_at[static_cast<std::size_t>(op)], k);
        if (++failed > allowed) return false;
      }
    }
    displayed = kd;
    return true;
  };
  double lo = o.k_min_N_per_m, hi = o.k_max_N_per_m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.k_stable_N_per_m = c.k_unstable_N_per_m = nan;
  if (stable(hi)) {
    c.k_stable_N_per_m = hi;
  } else if (c.note = first_failure; !stable(lo)) {
    c.k_unstable_N_per_m = lo;
    c.note = first_failure;
  } else {
    for (int step = 0; step < o.steps; ++step) {
      const double mid = std::sqrt(lo * hi);
      if (stable(mid)) lo = mid;
      else {
        hi = mid;
        c.note = first_failure;
      }
    }
    c.k_stable_N_per_m = lo;
    c.k_unstable_N_per_m = hi;
  }
  const auto kd = median_iqr(displayed);
  c.displayed_median_N_per_m = kd["median"].is_number() ? kd["median"].get<double>() : nan;
  c.displayed_q1_N_per_m = kd["iqr"][0].is_number() ? kd["iqr"][0].get<double>() : nan;
  c.displayed_q3_N_per_m = kd["iqr"][1].is_number() ? kd["iqr"][1].get<double>() : nan;
  return c;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

TEST_CASE("zwidth: stopped runs and helping threads give the search as defined", "[bench][zwidth]") {
  // 20 s, so that the population's scripts leave the wall and unstable runs
  // stop early at the end of their contact phase; one failure in three
  // allowed, so that a stable K can hold a stopped run whose felt stiffness is read.
  const auto file = haptic::test::scene_path("paper/flat_surface.json");
  ZWidthOptions o = options(0.6);
  o.operators = 3;
  o.k_min_N_per_m = 500.0;
  o.k_max_N_per_m = 20000.0;
  o.steps = 3;
  o.duration_s = 20.0;
  const ZWidthCell want = reference_search(file, o);
  INFO(want.note);
  REQUIRE(std::isfinite(want.k_stable_N_per_m));
  REQUIRE(std::isfinite(want.k_unstable_N_per_m));
  for (const int jobs : {1, 2}) {
    o.jobs = jobs;
    const auto got = zwidth(file, haptic::test::registry(), o);
    INFO("jobs " << jobs);
    REQUIRE(got.size() == 1);
    CHECK(got[0].k_stable_N_per_m == want.k_stable_N_per_m);
    CHECK(same(got[0].k_unstable_N_per_m, want.k_unstable_N_per_m));
    CHECK(got[0].note == want.note);
    CHECK(got[0].runs == want.runs);
    CHECK(same(got[0].displayed_median_N_per_m, want.displayed_median_N_per_m));
    CHECK(same(got[0].displayed_q1_N_per_m, want.displayed_q1_N_per_m));
    CHECK(same(got[0].displayed_q3_N_per_m, want.displayed_q3_N_per_m));
  }
}
