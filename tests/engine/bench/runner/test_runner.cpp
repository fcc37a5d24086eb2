// The run matrix, shards and merge, and determinism of the report.
#include <catch2/catch.hpp>

#include <cmath>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/report/report.hpp"
#include "haptic/bench/runner/run_matrix.hpp"
#include "haptic/errors.hpp"
#include "bench_fixture.hpp"
#include "test_paths.hpp"

using namespace haptic::bench;

namespace {

using haptic::test::Bench;

Bench small_bench() {
  Bench b = haptic::test::flat_surface_bench({"duration=1.5 s"}, {"none", "sfa", "extended_sfa"}, {1000.0, 5000.0});
  b.matrix[0].seeds = 2;
  return b;
}

nlohmann::json run(const Bench& b, std::optional<Shard> shard, int jobs) { return haptic::test::run_bench(b, shard, jobs); }

}  // namespace

TEST_CASE("the matrix is scene x stiffness x stabilizer x seed, sliced round robin") {
  const Bench b = small_bench();
  const auto all = expand(b.matrix);
  REQUIRE(all.size() == 12);
  CHECK(all[0].stabilizer == "none");
  CHECK(all[1].seed_offset == 1);
  CHECK(all[2].stabilizer == "sfa");
  CHECK(all[6].stiffness == 5000.0);
  const auto s1 = slice(all, parse_shard("1/5")), s5 = slice(all, parse_shard("5/5"));
  CHECK(s1.size() == 3);
  CHECK(s5.size() == 2);
  CHECK(s1[1].index == 5);
  CHECK_THROWS_AS(parse_shard("0/4"), haptic::Error);
  CHECK_THROWS_AS(parse_shard("5/4"), haptic::Error);
  CHECK_THROWS_AS(parse_shard("2"), haptic::Error);
  const auto k = parse_stiffness_list("1,3.5,5 N/mm");
  REQUIRE(k.size() == 3);
  CHECK(k[1] == Approx(3500.0));
  CHECK(std::isnan(parse_stiffness_list("scene")[0]));
  // "scene" last: the unit written once is on the last number.
  const auto with_scene = parse_stiffness_list("1,5 N/mm,scene");
  REQUIRE(with_scene.size() == 3);
  CHECK(with_scene[0] == Approx(1000.0));
  CHECK(with_scene[1] == Approx(5000.0));
  CHECK(std::isnan(with_scene[2]));
  CHECK(parse_stiffness_list("1000,2000 N/m")[1] == 2000.0);
  CHECK_THROWS_AS(parse_stiffness_list("1000,2000"), haptic::Error);  // bare, they would silently be N/m
  CHECK_THROWS_AS(parse_stiffness_list("1,2 mm"), haptic::Error);
}

TEST_CASE("shards merged equal a single run, and the same seeds give identical JSON") {
  const Bench b = small_bench();
  const nlohmann::json single = run(b, std::nullopt, 2);
  REQUIRE(single["runs"].size() == 12);
  for (const auto& r : single["runs"]) REQUIRE_FALSE(r.contains("error"));
  // Operator seeds differ between the two seeds of a cell.
  CHECK(single["runs"][0]["seed"] != single["runs"][1]["seed"]);

  const nlohmann::json again = run(b, std::nullopt, 1);
  CHECK(again.dump() == single.dump());

  const auto a = run(b, Shard{1, 3}, 2), c = run(b, Shard{2, 3}, 1), d = run(b, Shard{3, 3}, 2);
  CHECK(a["bench"]["shard"] == "1/3");
  const nlohmann::json merged = merge_reports({c, a, d});
  CHECK(merged.dump() == single.dump());

  CHECK_THROWS_WITH(merge_reports({a, c}), Catch::Contains("missing"));
  CHECK_THROWS_WITH(merge_reports({a, a, c, d}), Catch::Contains("more than one"));
  Bench other = small_bench();
  other.matrix[0].seeds = 1;
  const auto foreign = run(other, Shard{1, 1}, 2);
  CHECK_THROWS_WITH(merge_reports({a, foreign}), Catch::Contains("another benchmark matrix"));
}

TEST_CASE("a run's stabilizer keys the plugin does not declare are dropped") {
  const Bench b = small_bench();
  SharedRegistry shared{haptic::test::registry(), {}};
  RunSpec spec{0, 0, "none", 2000.0, 1};
  haptic::Scene base = b.scenes[0].scene;
  base.devices[0].stabilizer.plugin = "sfa";
  base.devices[0].stabilizer.config = {{"kv", "0.8 N/mm"}};
  std::vector<std::string> dropped;
  const auto s = scene_for_run(base, spec, b.matrix[0].settings, shared, &dropped);
  CHECK(s.devices[0].stabilizer.plugin == "none");
  CHECK(dropped == std::vector<std::string>{"kv"});
  CHECK(s.objects[0].material.stiffness_N_per_m == 2000.0);
  CHECK(s.seed == base.seed + 1);
}
