// Plugin "tdpa": the observer against the exact sampled energy, and the
// controller on an active (sampled, stiff) wall driven by a scripted motion.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "alloc_counter.hpp"
#include "haptic/errors.hpp"
#include "tdpa_stabilizer.hpp"
#include "../scripted_wall.hpp"

using namespace haptic;
using namespace haptic::plugins::tdpa;
using haptic::test::ScriptedWall;

namespace {
// Constant-speed triangle between 0.5 and 2.5 mm at 50 mm/s (not quantized):
// the device's velocity is exactly the one predicted, except at reversals.
double triangle(int n) {
  const double step = 50e-3 * 1e-3, lo = 0.5e-3, span = 2e-3;
  const int per = static_cast<int>(std::lround(span / step));
  const int k = n % (2 * per);
  return lo + step * (k < per ? k : 2 * per - k);
}
}  // namespace

TEST_CASE("tdpa's observed energy is the exact sampled energy of the applied force", "[tdpa]") {
  const DeviceInfo dev = test::phantom_like();
  auto s = test::load_stabilizer("tdpa", {{"reset_in_free_space", false}}, dev);
  ScriptedWall wall({3000.0, 0.0, 0.0});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> force(-2.0, 4.0), move(-0.2e-3, 0.25e-3);
  double e = 0.5e-3, e_prev = 0.0, exact = 0.0;
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  for (int n = 0; n < 500; ++n) {
    // The displacement that followed the applied force: position y = -e.
    if (n > 0) exact += -applied.y() * (-(e - e_prev));
    s->compute(wall.tick(e, applied, true));
    CHECK(test::signal(*s, "observed_energy_J") == Approx(exact).margin(1e-15));
    applied = Eigen::Vector3d(0.0, force(rng), 0.0);  // whatever the device really applied
    e_prev = e;
    e = test::quantize(e + move(rng), dev.encoder_resolution_m);
  }
}

TEST_CASE("tdpa's observer sees a sampled stiff spring as active", "[tdpa]") {
  const DeviceInfo dev = test::phantom_like();
  // Controller off (alpha clamped to 0): the observer alone.
  auto s = test::load_stabilizer("tdpa", {{"max_damping", "0 N*s/m"}}, dev);
  ScriptedWall wall({5000.0, 0.0, 0.0});
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  double exact = 0.0;
  for (int n = 0; n < 4 * 80; ++n) {
    if (n > 0) exact += 5000.0 * triangle(n - 1) * (triangle(n) - triangle(n - 1));
    applied = s->compute(wall.tick(triangle(n), applied));
  }
  // The held spring pushes with K*e(n-1): a lower sum on pressing, an upper
  // sum on releasing, K*step^2 per cycle sample pair lost: 5e-4 J per cycle.
  CHECK(test::signal(*s, "observed_energy_J") == Approx(exact).epsilon(1e-9));
  CHECK(exact < -3 * 5e-4);
}

TEST_CASE("tdpa's predictive controller keeps the observed energy non-negative on an active wall", "[tdpa]") {
  const DeviceInfo dev = test::phantom_like();
  auto s = test::load_stabilizer("tdpa", {{"max_damping", "10000 N*s/m"}}, dev);
  ScriptedWall wall({5000.0, 0.0, 0.0});
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  double least = 0.0, most_damping = 0.0;
  for (int n = 0; n < 10 * 80; ++n) {
    applied = s->compute(wall.tick(triangle(n), applied));
    least = std::min(least, test::signal(*s, "observed_energy_J"));
    most_damping = std::max(most_damping, test::signal(*s, "pc_damping_N_s_per_m"));
  }
  CHECK(least >= -1e-12);
  CHECK(most_damping > 0.0);  // it had to act
}

TEST_CASE("tdpa's reactive controller holds the deficit to one sample of the wall", "[tdpa]") {
  const DeviceInfo dev = test::phantom_like();
  auto s = test::load_stabilizer("tdpa", {{"controller", "reactive"}, {"max_damping", "10000 N*s/m"}}, dev);
  ScriptedWall wall({5000.0, 0.0, 0.0});
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  double least = 0.0;
  for (int n = 0; n < 10 * 80; ++n) {
    applied = s->compute(wall.tick(triangle(n), applied));
    least = std::min(least, test::signal(*s, "observed_energy_J"));
  }
  // At most what the spring releases in one sample at its deepest.
  CHECK(least < 0.0);
  CHECK(least >= -5000.0 * 2.5e-3 * 50e-6 * 1.01);
}

TEST_CASE("tdpa clamps alpha, floors v^2 and keeps a negative energy", "[tdpa]") {
  const DeviceInfo dev = test::phantom_like();  // max_damping auto = m/T = 75 N*s/m
  auto s = test::load_stabilizer("tdpa", nlohmann::json::object(), dev);
  ScriptedWall wall({20000.0, 0.0, 0.0});
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  double most = 0.0;
  for (int n = 0; n < 10 * 80; ++n) {
    applied = s->compute(wall.tick(triangle(n), applied));
    most = std::max(most, test::signal(*s, "pc_damping_N_s_per_m"));
  }
  CHECK(most == Approx(75.0));
  const double deficit = test::signal(*s, "observed_energy_J");
  // Out of contact a negative energy stays (never reset while negative),
  // and the controller adds no drag on the free hand.
  REQUIRE(deficit < 0);
  applied = s->compute(wall.tick(-1e-3, applied));
  applied = s->compute(wall.tick(-2e-3, applied));
  CHECK(test::signal(*s, "observed_energy_J") < 0.0);
  CHECK(applied.isZero());
  CHECK(test::signal(*s, "pc_damping_N_s_per_m") == 0.0);

  // v^2 floor: at rest with a deficit, alpha = -E/(T*v_min^2), v_min = 30 mm/s.
  auto r = test::load_stabilizer("tdpa", {{"controller", "reactive"}, {"max_damping", "1e6 N*s/m"}}, dev);
  ScriptedWall w2({5000.0, 0.0, 0.0});
  r->compute(w2.tick(1e-3));
  r->compute(w2.tick(1e-3 - 1e-6, Eigen::Vector3d(0, 2.0, 0)));  // released 2 N * 1 um = 2 uJ
  CHECK(test::signal(*r, "observed_energy_J") == Approx(-2e-6));
  CHECK(test::signal(*r, "pc_damping_N_s_per_m") == Approx(2e-6 / (1e-3 * 0.03 * 0.03)));
}

TEST_CASE("tdpa refuses an unknown mass for its default clamp", "[tdpa]") {
  DeviceInfo dev = test::phantom_like();
  dev.mass_kg = NAN;
  CHECK_THROWS_WITH(test::load_stabilizer("tdpa", nlohmann::json::object(), dev),
                    Catch::Contains("stabilizer.max_damping") && Catch::Contains("mass"));
  CHECK_NOTHROW(test::load_stabilizer("tdpa", {{"max_damping", "50 N*s/m"}}, dev));
}

TEST_CASE("tdpa's compute does not allocate", "[tdpa][alloc]") {
  TdpaStabilizer s(TdpaParameters{});
  ScriptedWall wall({5000.0, 0.0, 0.0});
  Eigen::Vector3d applied = s.compute(wall.tick(1e-4));
  test::AllocationScope scope;
  for (int n = 0; n < 200; ++n) applied = s.compute(wall.tick(triangle(n), applied));
  CHECK(scope.allocations() == 0);
}
