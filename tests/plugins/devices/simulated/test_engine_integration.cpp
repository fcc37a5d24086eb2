// The simulated device loaded as a plugin and run by the engine on scenes.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "haptic/scene_builder.hpp"
#include "haptic/bench/perf/simulation_speed.hpp"
#include "haptic/bench/verdicts/stability.hpp"
#include "haptic/engine.hpp"
#include "haptic/recorder.hpp"
#include "haptic/scene.hpp"
#include "haptic/simulator.hpp"
#include "test_paths.hpp"

namespace {
std::filesystem::path here() { return haptic::test::source_dir() / "tests/plugins/devices/simulated"; }
}  // namespace

TEST_CASE("engine: flat_wall's constant push settles on the floor at F/K", "[simulated][engine]") {
  const auto scene = haptic::load_scene(haptic::test::scene_path("flat_wall.json"));
  auto engine = haptic::build_engine(scene, haptic::test::registry());
  haptic::Simulator sim(*engine);
  const haptic::Recorder& recorder = sim.record(2000);
  haptic::RunOptions options;
  options.duration_s = 2.0;
  const auto report = sim.run(options);
  CHECK(report.stop_reason.empty());
  // 1 N on 0.8 N/mm: 1.25 mm in, within an encoder count or two.
  const auto y = recorder.series("device.true_y_m");
  CHECK(y.back() == Approx(-1.25e-3).margin(0.07e-3));
  const auto op = recorder.series("device.operator_force_y_N");
  CHECK(op.back() == Approx(-1.0));
  const auto e_act = recorder.series("device.energy_actuator_J");
  const auto e_op = recorder.series("device.energy_operator_J");
  const auto e_d = recorder.series("device.energy_damping_J");
  const auto e_f = recorder.series("device.energy_friction_J");
  const auto e_k = recorder.series("device.energy_kinetic_J");
  CHECK(e_k.back() == Approx(e_act.back() + e_op.back() - e_d.back() - e_f.back()).margin(1e-12));
}

TEST_CASE("engine: the hand scene runs, is stable and replays bit-identically", "[simulated][engine]") {
  const auto scene = haptic::load_scene(here() / "scenes/flat_wall_hand.json");
  auto run = [&] {
    auto engine = haptic::build_engine(scene, haptic::test::registry());
    haptic::Simulator sim(*engine);
    sim.record(4000);
    haptic::RunOptions options;
    options.duration_s = 3.0;
    sim.run(options);
    return *sim.take_recorder();
  };
  const auto a = run(), b = run();
  const auto ya = a.series("device.true_y_m"), yb = b.series("device.true_y_m");
  REQUIRE(ya.size() == 3000);
  CHECK(std::equal(ya.begin(), ya.end(), yb.begin()));
  const auto t = a.series("time_s");
  std::vector<double> contact;
  for (double y : a.series("device.true_y_m")) contact.push_back(y < 0 ? 1.0 : 0.0);
  const double t0 = haptic::bench::first_contact_time(t, contact);
  CHECK(t0 == Approx(0.1).margin(0.02));
  haptic::bench::StabilityOptions o;
  o.encoder_step_m = 0.03e-3;
  const auto r = haptic::bench::classify_stability({t, ya, contact, {}}, t0, 3.0, o);
  INFO(r.reason);
  CHECK(r.stable());
}

TEST_CASE("bench: simulation speed of the flat wall with a hand operator", "[.bench]") {
  const auto scene = haptic::load_scene(here() / "scenes/flat_wall_hand.json");
  haptic::bench::SimulationSpeedOptions o;
  o.repeats = 5;
  const auto s = haptic::bench::measure_simulation_speed(scene, haptic::test::registry(), o);
  std::printf("flat_wall_hand: %.0fx real time (median %.0fx), %.0f ns per tick, %zu ticks; "
              "thread CPU time: %.0fx, %.0f ns per tick\n",
              s.x_realtime, s.median_x_realtime, s.ns_per_tick, s.ticks, s.cpu_x_realtime, s.cpu_ns_per_tick);
  CHECK(s.x_realtime > 0.0);
}

TEST_CASE("simulation speed with the recorder on: a row for every tick, none dropped, the rig's columns") {
  const auto scene = haptic::load_scene(here() / "scenes/flat_wall_hand.json");
  haptic::bench::SimulationSpeedOptions o;
  o.repeats = 1;
  o.simulated_s = 0.5;
  const auto off = haptic::bench::measure_simulation_speed(scene, haptic::test::registry(), o);
  CHECK(off.recorded_columns == 0);
  CHECK(off.recorded_rows == 0);
  o.record = true;
  const auto on = haptic::bench::measure_simulation_speed(scene, haptic::test::registry(), o);
  haptic::Simulator sim(haptic::build_rig(scene, haptic::test::registry()));
  CHECK(on.recorded_columns == sim.rig().record_columns().size());
  CHECK(on.ticks == off.ticks);
  CHECK(on.recorded_rows == on.ticks);
  CHECK(on.dropped_rows == 0);
}
