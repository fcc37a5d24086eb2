// The engine's tick as data flow, its lifecycle, faults that zero the force,
// blended stabilizer swaps, no allocation, exact replay.
#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "fakes.hpp"
#include "haptic/engine.hpp"

using haptic::Engine;
using haptic::test::FloorCollision;
using haptic::test::ScriptedDevice;
using haptic::test::SpringStabilizer;

namespace {
constexpr double kT = 1e-3;
constexpr double kK = 500.0;  // N/m

struct Rig {
  ScriptedDevice* device;
  SpringStabilizer* stabilizer;
  std::unique_ptr<Engine> engine;
};

Rig make_rig(double y0 = 0.001, double vy = -0.01, double stiffness = kK, haptic::EngineOptions o = {}) {
  auto device = std::make_unique<ScriptedDevice>(y0, vy);
  auto stabilizer = std::make_unique<SpringStabilizer>();
  Rig rig{device.get(), stabilizer.get(), nullptr};
  rig.engine = std::make_unique<Engine>(std::move(device), std::make_unique<FloorCollision>(stiffness),
                                        std::move(stabilizer), o);
  return rig;
}

void step(Engine& e) {
  REQUIRE(e.tick(kT));
  e.device().simulation()->advance(kT);
}
}  // namespace

TEST_CASE("a tick reads the device, queries collision, stabilizes and writes the force", "[engine]") {
  auto rig = make_rig();
  rig.engine->start();
  for (int i = 0; i < 300; ++i) {
    const double y = rig.device->y();
    step(*rig.engine);
    const double expected = y < 0 ? kK * -y : 0.0;
    REQUIRE(rig.device->last_force.y() == Approx(expected).margin(1e-12));
    REQUIRE(rig.engine->last().applied_force_N.y() == rig.device->last_force.y());
    REQUIRE(rig.engine->last().penetration_m == Approx(std::max(0.0, -y)).margin(1e-15));
    REQUIRE(rig.engine->last().contact_count == (y < 0 ? 1u : 0u));
  }
  // 300 ticks at 10 mm/s from 1 mm: 2 mm deep at the last tick (y read before advancing).
  CHECK(rig.engine->last().penetration_m == Approx(0.00199).margin(1e-9));
  CHECK(rig.engine->last().time_s == Approx(0.3));
}

TEST_CASE("record_row names and fills engine, device and stabilizer columns", "[engine]") {
  auto rig = make_rig(-0.002, 0.0);
  const auto columns = rig.engine->record_columns();
  REQUIRE(columns.size() == 19 + 2 + 1);
  CHECK(columns[0] == "time_s");
  CHECK(columns[19] == "device.true_y_m");
  CHECK(columns[21] == "stabilizer.last_depth_m");
  rig.engine->start();
  step(*rig.engine);
  std::vector<double> row(columns.size());
  rig.engine->record_row(row);
  auto col = [&](const std::string& n) {
    return row[static_cast<std::size_t>(std::find(columns.begin(), columns.end(), n) - columns.begin())];
  };
  CHECK(col("y_m") == -0.002);
  CHECK(col("fy_N") == Approx(kK * 0.002));
  CHECK(col("fy_cmd_N") == Approx(kK * 0.002));
  CHECK(col("penetration_m") == Approx(0.002));
  CHECK(col("contact") == 1.0);
  CHECK(col("stabilizer.last_depth_m") == Approx(0.002));
  CHECK(col("device.last_force_y_N") == Approx(kK * 0.002));
}

TEST_CASE("the engine runs the device lifecycle in order, once", "[engine]") {
  auto rig = make_rig();
  CHECK_FALSE(rig.engine->tick(kT));  // not started: no tick, no write
  CHECK(rig.device->writes == 0);
  rig.engine->start();
  rig.engine->start();
  CHECK(rig.device->opened == 1);
  CHECK(rig.device->enabled == 1);
  step(*rig.engine);
  rig.engine->stop();
  rig.engine->stop();
  CHECK(rig.device->last_force.isZero());
  CHECK(rig.device->disabled == 1);
  CHECK(rig.device->closed == 1);
  CHECK_FALSE(rig.engine->tick(kT));
}

TEST_CASE("NaN from the device zeroes the force and stops with a message", "[engine][safety]") {
  auto rig = make_rig(-0.001, 0.0);
  rig.device->nan_at_tick = 5;
  rig.engine->start();
  for (int i = 0; i < 5; ++i) step(*rig.engine);
  CHECK(rig.device->last_force.y() > 0.4);
  CHECK_FALSE(rig.engine->tick(kT));
  CHECK(rig.device->last_force.isZero());
  CHECK(rig.engine->fault() == "device: non-finite position or velocity (NaN or Inf) read from the device");
  CHECK(rig.device->disabled == 1);  // forces off at once
  CHECK(rig.device->closed == 0);    // closed by stop(), off the servo thread
  CHECK_FALSE(rig.engine->tick(kT));
  rig.engine->stop();
  CHECK(rig.device->closed == 1);
}

TEST_CASE("a device read fault zeroes the force and names the device's error", "[engine][safety]") {
  auto rig = make_rig(-0.001, 0.0);
  rig.engine->start();
  step(*rig.engine);
  rig.device->fail_read = true;
  CHECK_FALSE(rig.engine->tick(kT));
  CHECK(rig.device->last_force.isZero());
  CHECK(rig.engine->fault() == "device: encoder cable unplugged");
}

TEST_CASE("a stabilizer that returns NaN is stopped by the safety layer", "[engine][safety]") {
  auto rig = make_rig(-0.001, 0.0);
  rig.engine->start();
  step(*rig.engine);
  rig.stabilizer->produce_nan = true;
  CHECK_FALSE(rig.engine->tick(kT));
  CHECK(rig.device->last_force.isZero());
  CHECK(rig.engine->fault() == "safety: the commanded force is not finite (NaN or Inf)");
}

TEST_CASE("forces are clamped to the device's peak force", "[engine][safety]") {
  auto rig = make_rig(-0.01, 0.0, 1e5);  // 1000 N commanded
  rig.engine->start();
  step(*rig.engine);
  CHECK(rig.engine->last().commanded_force_N.y() == Approx(1000.0));
  CHECK(rig.device->last_force.norm() == Approx(8.5));
}

TEST_CASE("a stabilizer swap cross-fades the force within a bound", "[engine][swap]") {
  haptic::EngineOptions options;
  options.swap_blend_s = 0.05;
  auto rig = make_rig(-0.002, 0.0, kK, options);  // held 2 mm deep: 1 N from the spring
  rig.engine->start();
  for (int i = 0; i < 10; ++i) step(*rig.engine);
  const double before = rig.device->last_force.y();
  CHECK(before == Approx(1.0));
  CHECK(rig.engine->swap_stabilizer(std::make_unique<SpringStabilizer>(3.0)) == nullptr);
  double previous = before, largest_step = 0;
  for (int i = 0; i < 60; ++i) {
    step(*rig.engine);
    largest_step = std::max(largest_step, std::abs(rig.device->last_force.y() - previous));
    previous = rig.device->last_force.y();
  }
  // 1 N -> 3 N over 50 ticks: 0.04 N per tick, never the 2 N jump.
  CHECK(largest_step == Approx(0.04).margin(1e-9));
  CHECK(previous == Approx(3.0));
  auto retired = rig.engine->take_retired();
  REQUIRE(retired != nullptr);
  CHECK(rig.engine->take_retired() == nullptr);
}

TEST_CASE("a tick performs no heap allocation", "[engine][allocation]") {
  auto rig = make_rig(0.001, -0.01);
  rig.engine->start();
  std::vector<double> row(rig.engine->record_columns().size());
  step(*rig.engine);
  haptic::test::AllocationScope scope;
  for (int i = 0; i < 500; ++i) {
    step(*rig.engine);
    rig.engine->record_row(row);
  }
  CHECK(scope.allocations() == 0);
}

TEST_CASE("reset replays a run exactly", "[engine]") {
  auto rig = make_rig(0.001, -0.01);
  rig.engine->start();
  std::vector<double> first, second;
  for (int i = 0; i < 400; ++i) {
    step(*rig.engine);
    first.push_back(rig.device->last_force.y());
  }
  rig.engine->reset(1);
  for (int i = 0; i < 400; ++i) {
    step(*rig.engine);
    second.push_back(rig.device->last_force.y());
  }
  CHECK(first == second);
}
