// The safety layer against faults injected into the real simulated device
// (its fault_* keys): a NaN position, a stuck device, an overrun burst. Each
// stops with zero force and a message that names the device.
#include <catch2/catch.hpp>

#include "haptic/scene_builder.hpp"
#include "haptic/engine.hpp"
#include "haptic/simulator.hpp"
#include "test_paths.hpp"

namespace {
struct Outcome {
  haptic::RunReport report;
  double applied_y_N;  // what the device applies after the run
};

Outcome run_flat_wall(std::vector<std::string> overrides, bool realtime, double duration_s,
                      std::size_t max_overruns = 10) {
  const auto scene = haptic::load_scene(haptic::test::scene_path("flat_wall.json"), overrides);
  auto engine = haptic::build_engine(scene, haptic::test::registry());
  haptic::RunOptions options;
  options.duration_s = duration_s;
  options.realtime = realtime;
  options.max_consecutive_overruns = max_overruns;
  Outcome out{haptic::run(*engine, options), 0.0};
  engine->device().simulation()->advance(1e-3);  // one more sample: what force does the device hold now?
  const auto& names = engine->device().signal_names();
  std::vector<double> values(names.size());
  engine->device().read_signals(values);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == "applied_force_y_N") out.applied_y_N = values[i];
  return out;
}
}  // namespace

TEST_CASE("a NaN position from the simulated device stops the run with zero force", "[fault][safety]") {
  const auto o = run_flat_wall({"device.fault_nan_position_at=\"1 s\""}, false, 2.0);
  CHECK(o.report.stop_reason == "device: non-finite position or velocity (NaN or Inf) read from the device");
  CHECK(o.report.ticks == 1000);
  CHECK(o.applied_y_N == 0.0);
}

TEST_CASE("a stuck simulated device stops the run with zero force", "[fault][safety]") {
  const auto o = run_flat_wall({"device.fault_freeze_at=\"1 s\""}, false, 2.0);
  CHECK(o.report.stop_reason == "device: stuck: its time stamp has not advanced for 100 ticks");
  CHECK(o.report.ticks == 1000 + 100);  // the frozen stamp repeats 100 times after 1 s
  CHECK(o.applied_y_N == 0.0);
}

TEST_CASE("an overrun burst on the simulated device is counted and survived", "[fault][safety]") {
  // Writes of 3 ms each for 10 ms of device time from 0.1 s (in real time the
  // device's clock follows the measured periods, so that is 2-3 writes): each
  // overruns, the loop skips the missed periods, the run goes on.
  const auto o = run_flat_wall({"device.fault_slow_write_at=\"0.1 s\"", "device.fault_slow_write_for=\"10 ms\"",
                                "device.fault_slow_write=\"3 ms\""},
                               true, 0.3);
  CHECK(o.report.stop_reason.empty());
  CHECK(o.report.period.overruns >= 2);
  CHECK(o.report.period.skipped_periods >= 4);
  CHECK(o.report.period.max_us >= 2000.0);
}

TEST_CASE("a long overrun burst on the simulated device stops with zero force", "[fault][safety]") {
  const auto o = run_flat_wall({"device.fault_slow_write_at=\"0.1 s\"", "device.fault_slow_write_for=\"1 s\"",
                                "device.fault_slow_write=\"2.5 ms\""},
                               true, 1.0, 5);
  CHECK(o.report.stop_reason == "emergency stop: too many consecutive overruns of the servo period");
  CHECK(o.applied_y_N == 0.0);
}
