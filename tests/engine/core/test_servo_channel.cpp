// Application threads and the servo thread: swaps, material changes and
// stops go in through the channel and apply at tick boundaries; the latest
// tick comes out without blocking the servo thread.
#include <thread>

#include <catch2/catch.hpp>

#include "alloc_counter.hpp"
#include "fakes.hpp"
#include "haptic/simulator.hpp"

using namespace haptic;
using haptic::test::FloorCollision;
using haptic::test::ScriptedDevice;
using haptic::test::SpringStabilizer;

TEST_CASE("commands from another thread reach the running servo loop", "[servo][channel]") {
  auto device = std::make_unique<ScriptedDevice>(-0.002, 0.0);  // 2 mm deep
  auto* d = device.get();
  EngineOptions eo;
  eo.swap_blend_s = 0.01;
  Engine engine(std::move(device), std::make_unique<FloorCollision>(500.0),
                std::make_unique<SpringStabilizer>(), eo);
  Simulator sim(engine);
  ServoChannel& channel = sim.channel();
  RunOptions o;
  o.duration_s = 3.0;
  o.realtime = true;
  const Recorder& recorder = sim.record(4000);

  std::thread application([&] {
    auto wait_for = [&](double t) {
      while (channel.latest().time_s < t) std::this_thread::sleep_for(std::chrono::microseconds(200));
    };
    wait_for(0.05);
    const TickRecord seen = channel.latest();
    CHECK(seen.applied_force_N.y() == Approx(1.0));  // 500 N/m * 2 mm
    REQUIRE(channel.request_swap(std::make_unique<SpringStabilizer>(2.0)));
    wait_for(0.10);
    std::uint64_t sequence_at_100ms = 0;
    CHECK(channel.latest(&sequence_at_100ms).applied_force_N.y() == Approx(2.0));
    CHECK(channel.collect() == 1);  // the old stabilizer, deleted here, off the servo thread
    Material stiffer;
    stiffer.stiffness_N_per_m = 1000.0;
    REQUIRE(channel.request_material(0, stiffer));
    wait_for(0.15);
    CHECK(channel.latest().applied_force_N.y() == Approx(4.0));
    // One publication per tick: more after 50 ms more, never more than the
    // 1 kHz clock allows (a loaded machine skips missed periods, so fewer is
    // allowed).
    std::uint64_t sequence = 0;
    const double now_s = channel.latest(&sequence).time_s;
    CHECK(sequence > sequence_at_100ms);
    CHECK(sequence <= static_cast<std::uint64_t>(now_s * 1000.0) + 2);
    channel.request_stop();
  });
  const RunReport report = sim.run(o);
  application.join();
  CHECK(report.stop_reason == "emergency stop: stop requested (signal or application)");
  CHECK(report.ticks < 1000);
  CHECK(d->last_force.isZero());
  // The swap blended 1 N -> 2 N over 10 ms: each tick moves the force by
  // 1 N * (its measured period / 10 ms), never the whole 1 N step.
  const auto fy = recorder.series("fy_N");
  const auto t = recorder.series("time_s");
  double largest = 0, bound = 0;
  for (std::size_t i = 1; i < fy.size(); ++i)
    if (fy[i - 1] > 0.5 && fy[i] < 2.5 && std::abs(fy[i] - fy[i - 1]) > 1e-12) {
      largest = std::max(largest, std::abs(fy[i] - fy[i - 1]));
      bound = std::max(bound, 1.0 * (t[i] - t[i - 1]) / 0.01);
    }
  CHECK(largest > 0.0);
  CHECK(largest <= bound + 1e-9);
  CHECK(largest < 0.5);
}

TEST_CASE("applying commands and publishing do not allocate on the servo thread", "[servo][channel][allocation]") {
  Engine engine(std::make_unique<ScriptedDevice>(-0.001, 0.0), std::make_unique<FloorCollision>(500.0),
                std::make_unique<SpringStabilizer>());
  Simulator sim(engine);
  ServoChannel& channel = sim.channel();
  sim.start();
  auto next = std::make_unique<SpringStabilizer>(3.0);  // built off the servo thread
  REQUIRE(channel.request_swap(std::move(next)));
  Material m;
  m.stiffness_N_per_m = 800;
  REQUIRE(channel.request_material(0, m));
  haptic::test::AllocationScope scope;
  // Each step applies the commands, ticks, publishes and advances the device.
  for (int i = 0; i < 200; ++i) REQUIRE(sim.step(1e-3));
  CHECK(scope.allocations() == 0);
  CHECK(channel.latest().applied_force_N.y() == Approx(3.0 * 800 * 0.001));
}

TEST_CASE("a snapshot carries the contacts, the signals and the stabilizer's label through a swap",
          "[servo][channel][snapshot]") {
  EngineOptions eo;
  eo.swap_blend_s = 0.01;  // 10 ticks
  Engine engine(std::make_unique<ScriptedDevice>(-0.002, 0.0), std::make_unique<FloorCollision>(500.0),
                std::make_unique<SpringStabilizer>(), eo);
  Simulator sim(engine);
  ServoChannel& channel = sim.channel();
  channel.set_label("spring");
  auto step = [&] { REQUIRE(sim.step(1e-3)); };
  step();
  ServoSnapshot s = channel.snapshot();
  CHECK(s.stabilizer == "spring");
  CHECK(s.swaps == 0);
  CHECK(s.blend == 1.0);
  CHECK(s.running);
  CHECK(s.sequence == 1);
  REQUIRE(s.contacts_shown == 1);
  CHECK(s.contacts[0].object == 0);
  CHECK(s.contacts[0].normal_world.isApprox(Eigen::Vector3d::UnitY()));
  CHECK(s.contacts[0].depth_m == Approx(0.002));
  REQUIRE(s.signal_count == 1);  // SpringStabilizer's last_depth_m
  CHECK(s.signals[0] == Approx(0.002));
  CHECK(s.tick.applied_force_N.y() == Approx(1.0));

  REQUIRE(channel.request_swap(std::make_unique<SpringStabilizer>(2.0), "double spring"));
  step();  // applied at this tick boundary: the blend starts
  s = channel.snapshot();
  CHECK(s.stabilizer == "double spring");
  CHECK(s.swaps == 1);
  CHECK(s.blend == Approx(0.1));
  CHECK(s.tick.applied_force_N.y() == Approx(1.1));  // 10 % of the way from 1 N to 2 N
  for (int i = 0; i < 9; ++i) step();
  s = channel.snapshot();
  CHECK(s.blend == 1.0);
  CHECK(s.tick.applied_force_N.y() == Approx(2.0));
  CHECK(s.sequence == 11);

  // A label longer than the channel keeps is cut, never overrun.
  REQUIRE(channel.request_swap(std::make_unique<SpringStabilizer>(1.0), std::string(200, 'x')));
  step();
  CHECK(channel.snapshot().stabilizer == std::string(ServoChannel::kLabelBytes - 1, 'x'));
  engine.stop();
  channel.publish(engine);
  CHECK_FALSE(channel.snapshot().running);
}

TEST_CASE("a material change with its old value is ramped over the blend time, never stepped",
          "[servo][channel][material]") {
  EngineOptions eo;
  eo.swap_blend_s = 0.01;  // 10 ticks at 1 kHz
  Engine engine(std::make_unique<ScriptedDevice>(-0.002, 0.0), std::make_unique<FloorCollision>(500.0),
                std::make_unique<SpringStabilizer>(), eo);
  Simulator sim(engine);
  ServoChannel& channel = sim.channel();
  auto step = [&] {
    REQUIRE(sim.step(1e-3));
    return engine.last().applied_force_N.y();
  };
  CHECK(step() == Approx(1.0));  // 500 N/m * 2 mm
  Material before, after;
  before.stiffness_N_per_m = 500;
  after.stiffness_N_per_m = 1000;
  REQUIRE(channel.request_material(0, after, &before));
  // F = k e with k going 500 -> 1000 N/m in ten equal steps: 1.1, 1.2, ... 2.0 N.
  for (int i = 1; i <= 10; ++i) CHECK(step() == Approx(1.0 + 0.1 * i));
  CHECK(step() == Approx(2.0));

  // A new target while a ramp is under way starts from where it has got to.
  before.stiffness_N_per_m = 1000;
  after.stiffness_N_per_m = 2000;
  REQUIRE(channel.request_material(0, after, &before));
  for (int i = 0; i < 5; ++i) step();  // 5 of 10 ticks: 1500 N/m
  after.stiffness_N_per_m = 0;
  REQUIRE(channel.request_material(0, after, &before));  // `before` is stale: the ramp's 1500 N/m wins
  CHECK(step() == Approx(0.002 * (1500 - 150)));  // 1500 -> 0 N/m, one tenth of the way

  // Without the old value the change is the next tick's.
  after.stiffness_N_per_m = 800;
  REQUIRE(channel.request_material(0, after));
  CHECK(step() == Approx(1.6));
}
