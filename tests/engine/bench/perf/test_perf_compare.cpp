// `haptic perf --compare` (bench/perf/perf_compare.hpp): each figure of a
// saved run beside this run's as now/base and as a speed-up (> 1 faster,
// whichever way the figure points), and the errors for a base that cannot be
// compared, naming the file and what is wrong.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

#include "haptic/bench/perf/perf_compare.hpp"
#include "haptic/errors.hpp"

using namespace haptic;
using nlohmann::json;

namespace {

json simulation_run(double x_realtime, double ns_per_tick, double p50_us) {
  return {{"kind", bench::kPerfSimulationKind},
          {"simulation", json::array({{{"scene", "flat_wall_hand"},
                                       {"sim_speed_x_realtime", x_realtime},
                                       {"ns_per_tick", ns_per_tick},
                                       {"tick_compute_us", {{"p50", p50_us}}}}})},
          {"sim_speed_x_realtime", x_realtime}};
}

const bench::FigureRatio& row(const std::vector<bench::FigureRatio>& rows, const std::string& figure) {
  for (const auto& r : rows)
    if (r.figure == figure) return r;
  FAIL("no figure " << figure);
  return rows.front();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a figure is compared as now/base, and a time's speed-up is base/now", "[perf_compare]") {
  const auto rows = bench::compare_perf(simulation_run(1000.0, 1000.0, 0.2), simulation_run(3000.0, 400.0, 0.25), "b.json");
  REQUIRE(rows.size() == 4);  // counts and labels are no figures
  const auto& speed = row(rows, "simulation flat_wall_hand sim_speed_x_realtime");
  CHECK(speed.base == 1000.0);
  CHECK(speed.now == 3000.0);
  CHECK(speed.ratio == Approx(3.0));
  CHECK(speed.speedup == Approx(3.0));  // a speed: higher is faster
  const auto& tick = row(rows, "simulation flat_wall_hand ns_per_tick");
  CHECK(tick.ratio == Approx(0.4));
  CHECK(tick.speedup == Approx(2.5));  // a time: lower is faster
  const auto& p50 = row(rows, "simulation flat_wall_hand tick_compute_us.p50");
  CHECK(p50.ratio == Approx(1.25));
  CHECK(p50.speedup == Approx(0.8));  // slower
  CHECK(row(rows, "sim_speed_x_realtime").ratio == Approx(3.0));
  // A zero base has no ratio (not an infinity).
  const auto zero = bench::compare_perf(simulation_run(0.0, 500.0, 0.0), simulation_run(10.0, 500.0, 0.1), "b.json");
  CHECK(std::isnan(row(zero, "sim_speed_x_realtime").ratio));
  CHECK(row(zero, "simulation flat_wall_hand ns_per_tick").ratio == 1.0);
}

TEST_CASE("servo and collision figures are named by their rate and case", "[perf_compare]") {
  json servo = simulation_run(1000.0, 1000.0, 0.2);
  servo["servo"] = json::array({{{"rate_hz", 1000.0}, {"ticks", 10000}, {"overruns", 0},
                                  {"period_error_us", {{"p99", 4.0}}}}});
  const auto names = bench::perf_figures(servo);
  CHECK(std::find(names.begin(), names.end(), std::make_pair(std::string("servo 1000 Hz period_error_us.p99"), 4.0)) !=
        names.end());
  CHECK(names.size() == 5);  // ticks and overruns are counts
  const json collision = {{"cases", json::array({{{"name", "mesh 100k"}, {"p50_us", 2.0}, {"triangles", 100000}}})},
                          {"analytic_plane", {{"name", "plane"}, {"p50_us", 0.1}}},
                          {"timer_overhead_us", 0.02}};
  CHECK(bench::perf_kind(collision) == bench::kPerfCollisionKind);  // a file saved before "kind"
  const auto rows = bench::compare_perf(collision, collision, "c.json");
  REQUIRE(rows.size() == 3);
  CHECK(row(rows, "cases mesh 100k p50_us").ratio == 1.0);
  CHECK(row(rows, "analytic_plane.p50_us").speedup == 1.0);
}

TEST_CASE("a base of another kind or with figures this run lacks is refused, named", "[perf_compare]") {
  const json now = simulation_run(1000.0, 1000.0, 0.2);
  const json bench_report = {{"runs", json::array()}, {"cells", json::array()}};
  CHECK(error_of([&] { bench::compare_perf(bench_report, now, "bench.json"); }) ==
        "--compare bench.json: not a `haptic perf --json` file, and this run is a `haptic perf --json` file; "
        "compare like with like");
  CHECK(error_of([&] { bench::check_perf_base(bench_report, bench::kPerfSimulationKind, {"flat_wall_hand"}, false,
                                              "bench.json"); }) ==
        "--compare bench.json: not a `haptic perf --json` file (save one with `haptic perf --json bench.json`)");
  json collision = {{"kind", bench::kPerfCollisionKind}, {"cases", json::array()}, {"analytic_plane", json::object()}};
  CHECK(error_of([&] { bench::check_perf_base(collision, bench::kPerfSimulationKind, {"flat_wall_hand"}, false,
                                              "c.json"); }) ==
        "--compare c.json: a `haptic perf --collision --json` file, and this run is `haptic perf`; compare like with like");

  // Before the run: scenes or a servo part the base has and this run will not measure.
  json two = simulation_run(1000.0, 1000.0, 0.2);
  two["simulation"].push_back({{"scene", "flat_wall"}, {"ns_per_tick", 300.0}});
  CHECK(error_of([&] { bench::check_perf_base(two, bench::kPerfSimulationKind, {"flat_wall_hand"}, false, "b.json"); }) ==
        "--compare b.json: the base measured scene(s) flat_wall, which this run does not (it measures "
        "flat_wall_hand); give the base's scenes");
  json servo = now;
  servo["servo"] = json::array();
  CHECK(error_of([&] { bench::check_perf_base(servo, bench::kPerfSimulationKind, {"flat_wall_hand"}, false, "b.json"); }) ==
        "--compare b.json: the base has the servo loop's figures; this run does not measure them (add --servo)");
  CHECK(error_of([&] { bench::check_perf_base(servo, bench::kPerfSimulationKind, {"flat_wall_hand"}, true, "b.json"); }) ==
        "(no error)");

  // After the run: every figure of the base, named when missing.
  json richer = now;
  richer["simulation"][0]["tick_compute_us"]["p99"] = 0.5;
  richer["simulation"][0]["median_sim_speed_x_realtime"] = 900.0;
  CHECK(error_of([&] { bench::compare_perf(richer, now, "b.json"); }) ==
        "--compare b.json: the base has figures this run lacks: simulation flat_wall_hand median_sim_speed_x_realtime, "
        "simulation flat_wall_hand tick_compute_us.p99 (run with the base's scenes and options)");
  // Figures only this run has are left out, not an error.
  CHECK(bench::compare_perf(now, richer, "b.json").size() == 4);
}
