// Stability maps: axis parsing and a small grid whose corners are known.
#include <catch2/catch.hpp>

#include <cmath>

#include "haptic/bench/runner/stability_map.hpp"
#include "haptic/errors.hpp"
#include "test_paths.hpp"

using namespace haptic::bench;

TEST_CASE("map: axes are PATH=LO:HI[:N], log-spaced over a decade or more", "[bench][map]") {
  const auto lin = parse_map_axis("operator.grip_damping=0.1:5:8", "--x");
  CHECK(lin.path == "operator.grip_damping");
  REQUIRE(lin.values.size() == 8);
  CHECK(lin.values[1] / lin.values[0] == Approx(std::pow(50.0, 1.0 / 7.0)));  // 5 / 0.1 >= 10: log
  const auto units = parse_map_axis("objects.0.material.stiffness=1 N/mm:3 N/mm:3", "--y");
  REQUIRE(units.values.size() == 3);
  CHECK(units.values[1] == Approx(2000.0));  // linear: 3 / 1 < 10
  CHECK_THROWS_WITH(parse_map_axis("stiffness", "--x"), Catch::Contains("--x: expected PATH=LO:HI"));
  CHECK_THROWS_WITH(parse_map_axis("a=3:1", "--y"), Catch::Contains("LO < HI"));
  CHECK_THROWS_WITH(parse_map_axis("a=1:2:x", "--y"), Catch::Contains("--y a=1:2:x"));
}

TEST_CASE("map: the plain spring is stable on a soft wall and not on a stiff one, whatever the grip", "[bench][map]") {
  MapOptions o;
  o.stabilizers = {"none"};
  o.duration_s = 4.0;
  const auto x = parse_map_axis("operator.grip_damping=0.2:0.4:2", "--x");
  const auto y = parse_map_axis("objects.0.material.stiffness=500:20000:2", "--y");
  const auto grid = stability_map(haptic::test::scene_path("paper/flat_surface.json"), x, y, haptic::test::registry(), o);
  REQUIRE(grid["points"].size() == 4);
  for (const auto& p : grid["points"]) {
    INFO(p.dump());
    REQUIRE_FALSE(p.contains("error"));
    CHECK(p["stable"].get<bool>() == (p["y"].get<double>() < 1000.0));
  }
  // A key no plugin takes fails the map, naming it.
  const auto bad = parse_map_axis("operator.nonsense=1:2:2", "--x");
  CHECK_THROWS_WITH(stability_map(haptic::test::scene_path("paper/flat_surface.json"), bad, y, haptic::test::registry(), o),
                    Catch::Contains("nonsense"));
}
