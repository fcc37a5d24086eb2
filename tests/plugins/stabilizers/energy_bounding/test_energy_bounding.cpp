// Plugin "energy_bounding": the reservoir never goes negative and bounds the
// force by sqrt(4*E*b_m/T).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "alloc_counter.hpp"
#include "energy_bounding_stabilizer.hpp"
#include "haptic/errors.hpp"
#include "../scripted_wall.hpp"

using namespace haptic;
using namespace haptic::plugins::energy_bounding;
using haptic::test::ScriptedWall;

TEST_CASE("energy_bounding's reservoir never goes negative", "[energy_bounding]") {
  const DeviceInfo dev = test::phantom_like();
  auto s = test::load_stabilizer("energy_bounding", {{"max_reservoir", "1 J"}}, dev);
  ScriptedWall wall({10000.0, 0.0, 0.0});
  const double b = 0.5, T = 1e-3;
  std::mt19937 rng(3);
  std::normal_distribution<double> move(0.0, 0.06e-3);
  double e = -0.5e-3, reservoir = 0.0;
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  int bounded = 0;
  for (int n = 0; n < 20000; ++n) {
    applied = s->compute(wall.tick(e, applied));
    reservoir = test::signal(*s, "reservoir_J");
    REQUIRE(reservoir >= 0.0);
    CHECK(applied.norm() <= std::sqrt(4.0 * reservoir * b / T) * (1 + 1e-12) + 1e-15);
    bounded += test::signal(*s, "bounded") > 0 ? 1 : 0;
    e = test::quantize(std::clamp(e + move(rng), -1e-3, 3e-3), dev.encoder_resolution_m);
  }
  CHECK(bounded > 100);
}

TEST_CASE("energy_bounding's reservoir update keeps E >= 0 without its floor", "[energy_bounding]") {
  // E(n) = E(n-1) + b*dx^2/T - u(n-1)*dx computed here from the signals:
  // with |u(n-1)| <= sqrt(4*E(n-1)*b/T) it is >= 0 for any dx.
  const DeviceInfo dev = test::phantom_like();
  auto s = test::load_stabilizer("energy_bounding", {{"max_reservoir", "1 J"}}, dev);
  ScriptedWall wall({10000.0, 0.0, 0.0});
  const double b = 0.5, T = 1e-3;
  std::mt19937 rng(11);
  std::normal_distribution<double> move(0.0, 0.05e-3);
  double e = 0.1e-3, e_prev = e, reservoir = 0.0;
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  for (int n = 0; n < 20000; ++n) {
    const Eigen::Vector3d u_prev = applied;
    applied = s->compute(wall.tick(e, applied));
    if (n > 0) {
      const double dx = -(e - e_prev);
      const double unclamped = reservoir + b * dx * dx / T - u_prev.y() * dx;
      REQUIRE(unclamped >= -1e-15);
      CHECK(test::signal(*s, "reservoir_J") == Approx(std::min(unclamped, 1.0)).margin(1e-15));
    }
    reservoir = test::signal(*s, "reservoir_J");
    e_prev = e;
    e = test::quantize(std::clamp(e + move(rng), 0.03e-3, 3e-3), dev.encoder_resolution_m);
  }
}

TEST_CASE("energy_bounding derives b_m and the cap from the device", "[energy_bounding]") {
  DeviceInfo dev = test::phantom_like();
  auto s = test::load_stabilizer("energy_bounding", nlohmann::json::object(), dev);
  // Free motion fills the reservoir up to the cap max_force^2*T/(4*b_m).
  ScriptedWall wall({1000.0, 0.0, 0.0});
  for (int n = 0; n < 2000; ++n) s->compute(wall.tick(-10e-3 + (n % 2) * 1e-3));
  CHECK(test::signal(*s, "reservoir_J") == Approx(8.5 * 8.5 * 1e-3 / (4 * 0.5)));
  dev.damping_N_s_per_m = NAN;
  CHECK_THROWS_WITH(test::load_stabilizer("energy_bounding", nlohmann::json::object(), dev),
                    Catch::Contains("stabilizer.device_damping") && Catch::Contains("damping"));
}

TEST_CASE("energy_bounding's compute does not allocate", "[energy_bounding][alloc]") {
  EnergyBoundingStabilizer s({0.5, 0.04});
  ScriptedWall wall({5000.0, 0.0, 0.0});
  Eigen::Vector3d applied = s.compute(wall.tick(1e-4));
  test::AllocationScope scope;
  for (int n = 0; n < 200; ++n) applied = s.compute(wall.tick(1e-3 * std::sin(n * 0.05), applied));
  CHECK(scope.allocations() == 0);
}
