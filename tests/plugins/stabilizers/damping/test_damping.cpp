// Plugin "damping": f = K*e + (B_material + B)*de/dt.
#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "damping_stabilizer.hpp"
#include "haptic/errors.hpp"
#include "../scripted_wall.hpp"

using namespace haptic;
using haptic::test::ScriptedWall;

TEST_CASE("damping adds B to the spring; B defaults to the device's b_m", "[damping]") {
  DeviceInfo dev = test::phantom_like();
  dev.damping_N_s_per_m = 0.7;
  auto s = test::load_stabilizer("damping", nlohmann::json::object(), dev);
  ScriptedWall wall({2000.0, 0.1, 0.0});
  s->compute(wall.tick(1e-3));
  // Pressing at 10 mm/s: 2000*1.1e-3 + (0.1 + 0.7)*0.01.
  CHECK(s->compute(wall.tick(1.01e-3)).y() == Approx(2.02 + 0.8 * 0.01));
  CHECK(test::signal(*s, "damping_force_N") == Approx(0.7 * 0.01));

  auto t = test::load_stabilizer("damping", {{"damping", "2 N*s/m"}}, dev);
  ScriptedWall wall2({2000.0, 0.0, 0.0});
  t->compute(wall2.tick(1e-3));
  CHECK(t->compute(wall2.tick(0.99e-3)).y() == Approx(1.98 - 2.0 * 0.01));
}

TEST_CASE("damping needs the device's damping for its default", "[damping]") {
  DeviceInfo dev = test::phantom_like();
  dev.damping_N_s_per_m = NAN;
  CHECK_THROWS_WITH(test::load_stabilizer("damping", nlohmann::json::object(), dev),
                    Catch::Contains("stabilizer.damping") && Catch::Contains("set damping or the device's damping"));
  CHECK_NOTHROW(test::load_stabilizer("damping", {{"damping", "1 N*s/m"}}, dev));
  CHECK_THROWS_WITH(test::load_stabilizer("damping", {{"damping", "1 N/m"}}, dev),
                    Catch::Contains("stabilizer.damping"));
}

TEST_CASE("damping's compute does not allocate", "[damping][alloc]") {
  plugins::damping::DampingStabilizer s(1.0);
  ScriptedWall wall({5000.0, 0.0, 0.0});
  s.compute(wall.tick(1e-4));
  test::AllocationScope scope;
  for (int n = 0; n < 100; ++n) s.compute(wall.tick(1e-5 * n));
  CHECK(scope.allocations() == 0);
}
