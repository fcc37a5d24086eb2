// Plugin "none": the plain spring K*e plus the material's damping.
#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "none_stabilizer.hpp"
#include "../scripted_wall.hpp"

using namespace haptic;
using haptic::test::ScriptedWall;

TEST_CASE("none renders K*e along the normal on a scripted penetration sequence", "[none]") {
  const DeviceInfo dev = test::phantom_like();
  auto s = test::load_stabilizer("none", nlohmann::json::object(), dev);
  ScriptedWall wall({5000.0, 0.0, 0.0});
  const double q = dev.encoder_resolution_m;
  for (int n = 0; n < 200; ++n) {
    const double e = test::quantize(2e-3 * std::sin(n * 0.05), q);
    const Eigen::Vector3d f = s->compute(wall.tick(e));
    CHECK(f.x() == 0.0);
    CHECK(f.z() == 0.0);
    CHECK(f.y() == Approx(e > 0 ? 5000.0 * e : 0.0).margin(1e-12));
  }
}

TEST_CASE("none adds the material damping and never pulls", "[none]") {
  plugins::none::NoneStabilizer s;
  ScriptedWall wall({1000.0, 2.0, 0.0});
  s.compute(wall.tick(1e-3));
  // Pressing at 1 mm/s: 1000*2e-3 + 2*1e-3.
  CHECK(s.compute(wall.tick(2e-3)).y() == Approx(2.0 + 2.0 * 1.0).epsilon(1e-9));
  CHECK(test::signal(s, "penetration_m") == Approx(2e-3));
  // Leaving fast: the damper would pull; the contact force stays >= 0.
  CHECK(s.compute(wall.tick(0.1e-3)).y() == 0.0);
}

TEST_CASE("none sums contacts along their own normals", "[none]") {
  plugins::none::NoneStabilizer s;
  DeviceState d;
  Contact c[2];
  c[0].object = 0; c[0].normal_world = {1, 0, 0}; c[0].depth_m = 1e-3; c[0].material.stiffness_N_per_m = 1000;
  c[1].object = 1; c[1].normal_world = {0, 0, 1}; c[1].depth_m = 2e-3; c[1].material.stiffness_N_per_m = 500;
  TickInput in;
  in.period_s = 1e-3;
  in.device = &d;
  in.contacts = c;
  const Eigen::Vector3d f = s.compute(in);
  CHECK(f.x() == Approx(1.0));
  CHECK(f.y() == 0.0);
  CHECK(f.z() == Approx(1.0));
}

TEST_CASE("none's compute does not allocate", "[none][alloc]") {
  plugins::none::NoneStabilizer s;
  ScriptedWall wall({5000.0, 0.5, 0.0});
  s.compute(wall.tick(1e-4));
  test::AllocationScope scope;
  for (int n = 0; n < 100; ++n) s.compute(wall.tick(1e-5 * n));
  CHECK(scope.allocations() == 0);
}
