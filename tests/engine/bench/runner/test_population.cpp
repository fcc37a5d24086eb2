// Operator populations in the benchmark and per-cell statistics: the Wilson
// interval against known values, a population of one equal to the plain
// run, and population shards merged into the single run. (The sampler
// itself is the simulated device's: tests/plugins/devices/simulated.)
#include <catch2/catch.hpp>

#include <cmath>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/runner/cell_statistics.hpp"
#include "haptic/bench/report/report.hpp"
#include "haptic/bench/runner/run_matrix.hpp"
#include "haptic/errors.hpp"
#include "bench_fixture.hpp"
#include "test_paths.hpp"

using namespace haptic::bench;

namespace {

using haptic::test::Bench;

Bench population_bench(int operators) {
  Bench b = haptic::test::flat_surface_bench({"duration=2 s"}, {"none", "sfa"}, {1000.0, 5000.0});
  b.matrix[0].operators = operators;
  return b;
}

nlohmann::json run(const Bench& b, std::optional<Shard> shard, int jobs) { return haptic::test::run_bench(b, shard, jobs); }

}  // namespace

TEST_CASE("population: the Wilson interval matches the closed form's known values") {
  // p = 8/10 at 95 %: [0.4902, 0.9433] (Wilson 1927; Newcombe 1998, method 3).
  auto ci = wilson_interval(8, 10);
  CHECK(ci.first == Approx(0.4902).margin(1e-4));
  CHECK(ci.second == Approx(0.9433).margin(1e-4));
  // All or none: one side at the bound, the other at z^2 / (n + z^2).
  ci = wilson_interval(10, 10);
  CHECK(ci.second == 1.0);
  CHECK(ci.first == Approx(10.0 / (10.0 + 1.959964 * 1.959964)).margin(1e-5));
  ci = wilson_interval(0, 20);
  CHECK(ci.first == 0.0);
  CHECK(ci.second == Approx(0.1611).margin(1e-4));
  ci = wilson_interval(0, 0);
  CHECK(ci.first == 0.0);
  CHECK(ci.second == 1.0);
}

TEST_CASE("population: median and interquartile range interpolate between order statistics") {
  const auto m = median_iqr({4.0, 1.0, 3.0, 2.0, NAN});
  CHECK(m["median"].get<double>() == Approx(2.5));
  CHECK(m["iqr"][0].get<double>() == Approx(1.75));
  CHECK(m["iqr"][1].get<double>() == Approx(3.25));
  CHECK(median_iqr({})["median"].is_null());
}

TEST_CASE("population: a population of one is the plain run, and population shards merge into the single run") {
  const nlohmann::json plain = run(population_bench(1), std::nullopt, 2);
  Bench one = population_bench(1);
  one.matrix[0].operators = 0;  // treated as 1
  CHECK(run(one, std::nullopt, 1)["runs"] == plain["runs"]);
  for (const auto& cell : plain["cells"]) CHECK(cell["operators"] == 1);

  const Bench b = population_bench(3);
  const nlohmann::json single = run(b, std::nullopt, 2);
  REQUIRE(single["runs"].size() == 12);
  // Sample 0 of each cell is the plain run.
  for (std::size_t i = 0; i < 4; ++i) {
    nlohmann::json r = single["runs"][3 * i], p = plain["runs"][i];
    r.erase("run_index");
    p.erase("run_index");
    CHECK(r == p);
  }
  REQUIRE(single["cells"].size() == 4);
  // Each cell counts its own three runs: stable ones, the Wilson interval of
  // that count, and the failing samples by index.
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& cell = single["cells"][k];
    CHECK(cell["operators"] == 3);
    std::size_t stable = 0;
    std::vector<int> failing;
    for (std::size_t r = 3 * k; r < 3 * k + 3; ++r) {
      const auto& run = single["runs"][r];
      CHECK(run["stabilizer"] == cell["stabilizer"]);
      if (run["stable"].get<bool>()) ++stable;
      else failing.push_back(run["operator_sample"].get<int>());
    }
    CHECK(cell["stable_fraction"].get<double>() == Approx(stable / 3.0));
    const auto ci = wilson_interval(stable, 3);
    CHECK(cell["stable_fraction_ci95"][0].get<double>() == Approx(ci.first));
    CHECK(cell["stable_fraction_ci95"][1].get<double>() == Approx(ci.second));
    REQUIRE(cell["failing"].size() == failing.size());
    for (std::size_t i = 0; i < failing.size(); ++i) CHECK(cell["failing"][i]["operator_sample"] == failing[i]);
  }
  const auto a = run(b, Shard{1, 2}, 1), c = run(b, Shard{2, 2}, 2);
  CHECK(merge_reports({c, a}).dump() == single.dump());
  Bench other = population_bench(2);
  CHECK_THROWS_WITH(merge_reports({a, run(other, Shard{2, 2}, 2)}), Catch::Contains("another benchmark matrix"));
}
