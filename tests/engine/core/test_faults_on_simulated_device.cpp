// Fault injection through the real plugins: the flat-wall scene on the
// simulated device, with a stabilizer that throws or returns NaN swapped in
// mid-contact. The force the device actually applies goes to zero.
#include <catch2/catch.hpp>

#include "fakes.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/engine.hpp"
#include "test_paths.hpp"

namespace {
double applied_y(const haptic::Engine& engine) {
  auto& device = const_cast<haptic::Engine&>(engine).device();
  const auto& names = device.signal_names();
  std::vector<double> values(names.size());
  device.read_signals(values);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == "applied_force_y_N") return values[i];
  FAIL("the simulated device has no applied_force_y_N signal");
  return 0;
}

std::unique_ptr<haptic::Engine> pressed_flat_wall() {
  const auto scene = haptic::load_scene(haptic::test::scene_path("flat_wall.json"));
  auto engine = haptic::build_engine(scene, haptic::test::registry());
  engine->start();
  for (int i = 0; i < 1500; ++i) {  // settled on the floor: about 1 N
    REQUIRE(engine->tick(1e-3));
    engine->device().simulation()->advance(1e-3);
  }
  REQUIRE(applied_y(*engine) == Approx(1.0).margin(0.05));
  return engine;
}

void swap_now(haptic::Engine& engine, std::unique_ptr<haptic::Stabilizer> s) {
  engine.swap_stabilizer(std::move(s));
  // Finish the blend so the new stabilizer acts alone.
  for (int i = 0; i < 60 && engine.running(); ++i) {
    if (!engine.tick(1e-3)) break;
    engine.device().simulation()->advance(1e-3);
  }
}
}  // namespace

TEST_CASE("a stabilizer that throws on the simulated device: zero applied force", "[fault][end_to_end]") {
  auto engine = pressed_flat_wall();
  auto thrower = std::make_unique<haptic::test::SpringStabilizer>();
  thrower->throw_at_call = 5;
  swap_now(*engine, std::move(thrower));
  CHECK(engine->fault() == "stabilizer: threw in the servo tick: boom");
  engine->device().simulation()->advance(1e-3);
  CHECK(applied_y(*engine) == 0.0);
}

TEST_CASE("a stabilizer that returns NaN on the simulated device: zero applied force", "[fault][end_to_end]") {
  auto engine = pressed_flat_wall();
  auto nan = std::make_unique<haptic::test::SpringStabilizer>();
  nan->produce_nan = true;
  swap_now(*engine, std::move(nan));
  CHECK(engine->fault() == "safety: the commanded force is not finite (NaN or Inf)");
  engine->device().simulation()->advance(1e-3);
  CHECK(applied_y(*engine) == 0.0);
}
