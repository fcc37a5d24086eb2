// haptic::run in its three modes, with fault injection: overrun bursts, a
// stuck device, a plugin that throws, a stop request, a device scheduler.
#include <atomic>
#include <thread>

#include <catch2/catch.hpp>

#include "fakes.hpp"
#include "haptic/own_scheduler.hpp"
#include "haptic/simulator.hpp"

using namespace haptic;
using haptic::test::FloorCollision;
using haptic::test::ScriptedDevice;
using haptic::test::SpringStabilizer;

namespace {
struct Rig {
  ScriptedDevice* device;
  SpringStabilizer* stabilizer;
  std::unique_ptr<Engine> engine;
};
Rig rig(double y0 = -0.001, double vy = 0.0) {
  auto d = std::make_unique<ScriptedDevice>(y0, vy);
  auto s = std::make_unique<SpringStabilizer>();
  Rig r{d.get(), s.get(), nullptr};
  r.engine = std::make_unique<Engine>(std::move(d), std::make_unique<FloorCollision>(500.0), std::move(s));
  return r;
}
}  // namespace

TEST_CASE("a fast run ticks duration times rate and logs every tick", "[servo]") {
  auto r = rig(0.001, -0.01);
  Simulator sim(*r.engine);
  const Recorder& recorder = sim.record(1000);
  RunOptions o;
  o.duration_s = 0.25;
  const RunReport report = sim.run(o);
  CHECK(report.ticks == 250);
  CHECK(recorder.rows() == 250);
  CHECK(report.simulated_s == Approx(0.25));
  CHECK(report.stop_reason.empty());
  CHECK(r.device->last_force.isZero());  // stop() zeroes the force
  CHECK(r.device->closed == 1);
  // The device's clock advanced once per tick: the last row is 249 ms in.
  CHECK(recorder.at(249, recorder.column("device.true_y_m")) == Approx(0.001 - 0.01 * 0.249));
}

TEST_CASE("a repeating run resets the engine every period of the scene and replays it exactly", "[servo]") {
  auto r = rig(0.001, -0.02);  // from 1 mm above the floor, down at 20 mm/s
  Simulator sim(*r.engine);
  const Recorder& recorder = sim.record(1000);
  RunOptions o;
  o.duration_s = 0.25;
  o.repeat_every_s = 0.1;
  const RunReport report = sim.run(o);
  REQUIRE(report.ticks == 250);
  REQUIRE(report.stop_reason.empty());
  // Rows 100-199 and 200-249 are rows 0-99 again, every column, bit for bit.
  const auto& columns = recorder.columns();
  for (std::size_t row = 100; row < 250; ++row)
    for (std::size_t c = 0; c < columns.size(); ++c) {
      INFO("row " << row << ", column " << columns[c]);
      REQUIRE(recorder.at(row, c) == recorder.at(row % 100, c));
    }
  // Within one repetition the hand went 2 mm down, 1 mm into the floor.
  CHECK(recorder.at(99, recorder.column("device.true_y_m")) == Approx(0.001 - 0.02 * 0.099));
  CHECK(recorder.at(99, recorder.column("fy_N")) > 0.0);
}

TEST_CASE("a rig of several devices cannot repeat", "[servo]") {
  auto a = rig();
  auto b = rig();
  std::vector<std::unique_ptr<Engine>> engines;
  engines.push_back(std::move(a.engine));
  engines.push_back(std::move(b.engine));
  haptic::Rig two({"a", "b"}, std::move(engines));
  RunOptions o;
  o.duration_s = 0.01;
  o.repeat_every_s = 0.005;
  CHECK_THROWS_WITH(run(two, o), Catch::Contains("repeating a scene drives one engine; this rig has 2 devices"));
}

TEST_CASE("a real-time run reports ordered period statistics", "[servo]") {
  auto r = rig();
  RunOptions o;
  o.duration_s = 0.1;
  o.realtime = true;
  const RunReport report = run(*r.engine, o);
  CHECK(report.ticks == 100);
  CHECK(report.period.ticks == 100);
  CHECK(report.period.p50_us >= 0.0);
  CHECK(report.period.p50_us <= report.period.p99_us);
  CHECK(report.period.p99_us <= report.period.p99_9_us);
  CHECK(report.period.p99_9_us <= report.period.max_us);
}

TEST_CASE("an overrun burst is counted and its missed periods skipped", "[servo][fault]") {
  auto r = rig();
  r.device->slow_from = 20;  // writes 20..22 take 3.5 ms each
  r.device->slow_until = 23;
  r.device->slow_write_us = 3500;
  RunOptions o;
  o.duration_s = 0.1;
  o.realtime = true;
  const RunReport report = run(*r.engine, o);
  CHECK(report.stop_reason.empty());
  CHECK(report.period.overruns >= 3);
  CHECK(report.period.skipped_periods >= 9);  // ~3 periods missed per slow tick
  CHECK(report.period.max_us >= 2500.0);
  CHECK(report.ticks == 100);  // skipped periods are skipped, not burst through
}

TEST_CASE("too many consecutive overruns stop the loop with zero force", "[servo][fault]") {
  auto r = rig();
  r.device->slow_from = 10;
  r.device->slow_until = 1000;
  r.device->slow_write_us = 2500;
  RunOptions o;
  o.duration_s = 1.0;
  o.realtime = true;
  o.max_consecutive_overruns = 3;
  const RunReport report = run(*r.engine, o);
  CHECK(report.stop_reason == "emergency stop: too many consecutive overruns of the servo period");
  CHECK(report.ticks < 20);
  CHECK(r.device->last_force.isZero());
}

TEST_CASE("a stuck device stops the run with zero force", "[servo][fault]") {
  auto r = rig();
  RunOptions o;
  o.duration_s = 1.0;
  Simulator sim(*r.engine);
  for (int i = 0; i < 10; ++i) REQUIRE(sim.step(1e-3));
  r.device->freeze_time = true;  // from the next step's advance on
  const RunReport report = sim.run(o);
  CHECK(report.stop_reason == "device: stuck: its time stamp has not advanced for 100 ticks");
  CHECK(report.ticks == 99);  // 99 frozen samples pass, the 100th stops the run
  CHECK(r.device->last_force.isZero());
}

TEST_CASE("a plugin that throws in the tick is stopped with zero force", "[servo][fault]") {
  auto r = rig();
  r.stabilizer->throw_at_call = 30;
  RunOptions o;
  o.duration_s = 1.0;
  const RunReport report = run(*r.engine, o);
  CHECK(report.stop_reason == "stabilizer: threw in the servo tick: boom");
  CHECK(report.ticks == 30);
  CHECK(r.device->last_force.isZero());
}

TEST_CASE("a stop request (SIGINT, SIGTERM, the application) zeroes the force", "[servo][fault]") {
  auto r = rig();
  std::atomic<bool> stop{false};
  RunOptions o;
  o.duration_s = 5.0;
  o.realtime = true;
  o.stop_requested = &stop;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    stop = true;
  });
  const RunReport report = run(*r.engine, o);
  stopper.join();
  CHECK(report.stop_reason == "emergency stop: stop requested (signal or application)");
  CHECK(report.ticks < 1000);
  CHECK(r.device->last_force.isZero());
}

namespace {
// A device whose vendor library runs the servo thread.
class SchedulingDevice final : public Device, public OwnScheduler {
 public:
  SchedulingDevice() { info_.rate_hz = 1000; info_.max_force_N = 5; }
  const DeviceInfo& info() const override { return info_; }
  void open() override {}
  void enable_forces() override {}
  void disable_forces() noexcept override {}
  void close() noexcept override {}
  bool read(DeviceState& s) override {
    s.position_m = {0, -0.001, 0};
    s.time_s = ++reads * 1e-3;
    return true;
  }
  bool write(const Eigen::Vector3d& f) override { last = f; return true; }
  OwnScheduler* own_scheduler() noexcept override { return this; }
  void start_scheduler(ServoCallback tick, void* user) override {
    thread_ = std::thread([=, this] {
      while (!stop_ && tick(user)) std::this_thread::sleep_for(std::chrono::microseconds(200));
    });
  }
  void stop_scheduler() noexcept override {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::atomic<int> reads{0};
  Eigen::Vector3d last = Eigen::Vector3d::Ones();

 private:
  DeviceInfo info_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};
}  // namespace

TEST_CASE("a device with its own scheduler drives the ticks", "[servo]") {
  auto device = std::make_unique<SchedulingDevice>();
  auto* d = device.get();
  Engine engine(std::move(device), std::make_unique<FloorCollision>(500.0), std::make_unique<SpringStabilizer>());
  RunOptions o;
  o.duration_s = 0.05;
  const RunReport report = run(engine, o);
  CHECK(report.ticks == 50);
  CHECK(d->reads == 50);
  CHECK(d->last.isZero());
  CHECK(report.stop_reason.empty());
}
