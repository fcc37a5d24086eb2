// The replay plugin loaded by the registry and run by the engine: a recorded
// run replays bit for bit, the same motion under two stabilizers gives each
// one's force, the end of the log ends the run, a plain CSV plays through
// the whole stack.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <catch2/catch.hpp>

#include "haptic/scene_builder.hpp"
#include "haptic/engine.hpp"
#include "haptic/recorder.hpp"
#include "haptic/scene.hpp"
#include "haptic/simulator.hpp"
#include "replay_helpers.hpp"
#include "test_paths.hpp"

namespace rp = haptic::test::replay;

namespace {

constexpr double kWallStiffness = 800.0;  // N/m, flat_wall's floor (0.8 N/mm)

struct Run {
  haptic::Recorder log;
  haptic::RunReport report;
};

// Runs `scene` as fast as possible for `duration_s`, recording every tick.
Run run_scene(const haptic::Scene& scene, double duration_s) {
  auto engine = haptic::build_engine(scene, haptic::test::registry());
  const double rate = engine->device().info().rate_hz;
  haptic::Simulator sim(*engine);
  sim.record(static_cast<std::size_t>(std::ceil(duration_s * rate)) + 1);
  haptic::RunOptions options;
  options.duration_s = duration_s;
  const haptic::RunReport report = sim.run(options);
  return Run{*sim.take_recorder(), report};
}

// What `haptic run scenes/flat_wall.json --record FILE` writes, for `duration_s`.
std::filesystem::path record_flat_wall(const std::filesystem::path& file, double duration_s) {
  const Run r = run_scene(haptic::load_scene(haptic::test::scene_path("flat_wall.json")), duration_s);
  REQUIRE(r.report.stop_reason.empty());
  r.log.write_csv(file);
  return file;
}

// flat_wall with its device replaced by a replay of `file`, plus overrides.
haptic::Scene replay_scene(const std::filesystem::path& file, std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), {"device.plugin=replay", "device.file=" + file.string()});
  return haptic::load_scene(haptic::test::scene_path("flat_wall.json"), overrides);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

}  // namespace

TEST_CASE("replay engine: a recorded flat-wall run replays bit for bit, to its last tick", "[replay][engine]") {
  const auto csv = record_flat_wall(rp::temp_dir("bit_for_bit") / "hand.csv", 2.0);
  const Run original = run_scene(haptic::load_scene(haptic::test::scene_path("flat_wall.json")), 2.0);
  const Run replay = run_scene(replay_scene(csv), 2.0);
  // As many ticks as the log has rows: the run ends at the duration, on the
  // last sample, without a fault.
  CHECK(replay.report.stop_reason.empty());
  REQUIRE(replay.report.ticks == 2000);
  REQUIRE(replay.log.rows() == original.log.rows());
  // Every tick's measured position and velocity, bit for bit; the same
  // stabilizer on the same motion then commands the same force, bit for bit.
  for (const char* c : {"time_s", "x_m", "y_m", "z_m", "vx_m_per_s", "vy_m_per_s", "vz_m_per_s", "fx_cmd_N",
                        "fy_cmd_N", "fz_cmd_N", "fx_N", "fy_N", "fz_N", "penetration_m"}) {
    INFO(c);
    CHECK(same_bits(replay.log.series(c), original.log.series(c)));
  }
  const auto index = replay.log.series("device.sample_index");
  const auto interpolated = replay.log.series("device.interpolated");
  for (std::size_t i = 0; i < index.size(); ++i) {
    INFO("row " << i);
    REQUIRE(index[i] == static_cast<double>(i));
    REQUIRE(interpolated[i] == 0.0);
  }
  // The force written to the replay device is the engine's applied force.
  CHECK(same_bits(replay.log.series("device.written_force_y_N"), replay.log.series("fy_N")));
  // The motion did something worth replaying: free flight, then contact.
  const auto y = replay.log.series("y_m");
  CHECK(y.front() > 4e-3);
  CHECK(y.back() < -1e-3);
}

TEST_CASE("replay engine: the same motion under two stabilizers gives each one's force", "[replay][engine]") {
  const auto csv = record_flat_wall(rp::temp_dir("two_stabilizers") / "hand.csv", 1.0);
  constexpr double kB = 2.0;  // N*s/m, the damping stabilizer's virtual damping
  const Run none = run_scene(replay_scene(csv), 1.0);
  const Run damping = run_scene(replay_scene(csv, {"stabilizer.plugin=damping", "stabilizer.damping=2.0"}), 1.0);
  REQUIRE(none.report.stop_reason.empty());
  REQUIRE(damping.report.stop_reason.empty());
  // Open loop: the force moved nothing, both saw the identical motion.
  const auto y = none.log.series("y_m"), vy = none.log.series("vy_m_per_s");
  REQUIRE(same_bits(damping.log.series("y_m"), y));
  REQUIRE(same_bits(damping.log.series("vy_m_per_s"), vy));
  const auto f_none = none.log.series("fy_cmd_N"), f_damping = damping.log.series("fy_cmd_N");
  std::size_t in_contact = 0;
  double largest_difference = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    INFO("tick " << i << ": y = " << y[i] << " m, vy = " << vy[i] << " m/s");
    const double e = std::max(0.0, -y[i]);  // penetration of the floor at y = 0, m
    // none: the plain spring, F = k e.
    REQUIRE(f_none[i] == Approx(kWallStiffness * e).margin(1e-9));
    // damping: F = max(0, k e + B de/dt) in contact, de/dt = -vy.
    const double expected = e > 0.0 ? std::max(0.0, kWallStiffness * e - kB * vy[i]) : 0.0;
    REQUIRE(f_damping[i] == Approx(expected).margin(1e-9));
    if (e > 0.0) ++in_contact;
    largest_difference = std::max(largest_difference, std::abs(f_damping[i] - f_none[i]));
  }
  CHECK(in_contact > 500);
  CHECK(largest_difference > 0.05);  // N: the two stabilizers did command different forces
}

TEST_CASE("replay engine: the end of the log ends the run with zero force and a full log", "[replay][engine]") {
  const auto csv = record_flat_wall(rp::temp_dir("end") / "short.csv", 0.5);
  SECTION("a run longer than the log ends cleanly at the log's end") {
    auto engine = haptic::build_engine(replay_scene(csv), haptic::test::registry());
    haptic::Simulator sim(*engine);
    const haptic::Recorder& log = sim.record(2001);
    haptic::RunOptions options;
    options.duration_s = 2.0;
    const auto report = sim.run(options);
    CHECK(report.ticks == 500);
    CHECK(log.rows() == 500);  // every sample was played and recorded
    CHECK(report.stop_reason.empty());  // the end of the input is not a fault
    CHECK(engine->device().recorded_input()->input_ended());
    CHECK(engine->device().last_error() == "replay: " + csv.string() + " ended at t = 0.499 s (its last sample, line 501)");
    // The engine zeroed the force on the way out.
    std::vector<double> signals(engine->device().signal_names().size());
    engine->device().read_signals(signals);
    CHECK(signals[5] == 0.0);  // written_force_y_N
    CHECK(signals[2] == 499);  // sample_index: the last one
  }
  SECTION("a run as long as the log ends cleanly at its duration") {
    const Run r = run_scene(replay_scene(csv), 0.5);
    CHECK(r.report.stop_reason.empty());
    CHECK(r.report.ticks == 500);
  }
}

TEST_CASE("replay engine: a plain 100 Hz CSV in mm, beside the scene, plays at 1 kHz", "[replay][engine]") {
  const auto dir = rp::temp_dir("plain_scene");
  // y from 2 mm above the floor to 1 mm into it and back, 10 ms apart.
  rp::write_file(dir / "probe.csv", "t_ms,height_mm\n0,2\n10,1\n20,0\n30,-1\n40,0\n50,1\n");
  auto scene = haptic::load_scene(
      haptic::test::scene_path("flat_wall.json"),
      std::vector<std::string>{"device.plugin=replay", "device.file=probe.csv", "device.time_column=t_ms",
                               "device.time_unit=ms", "device.length_unit=mm",
                               R"(device.position_columns=["", "height_mm", ""])"});
  scene.file = dir / "scene.json";  // relative files resolve beside this scene
  const Run r = run_scene(scene, 0.05);
  REQUIRE(r.report.stop_reason.empty());
  REQUIRE(r.log.rows() == 50);
  const auto y = r.log.series("y_m"), f = r.log.series("fy_cmd_N");
  const double heights_mm[] = {2, 1, 0, -1, 0, 1};
  for (std::size_t k = 0; k < 50; ++k) {
    INFO("tick " << k);
    // Linear between the 10 ms samples, in m.
    const std::size_t i = k / 10;
    const double w = static_cast<double>(k % 10) / 10.0;
    const double expected = 1e-3 * (heights_mm[i] + w * (heights_mm[i + 1] - heights_mm[i]));
    REQUIRE(y[k] == Approx(expected).margin(1e-12));
    REQUIRE(f[k] == Approx(kWallStiffness * std::max(0.0, -y[k])).margin(1e-9));
  }
  CHECK(r.log.series("x_m") == std::vector<double>(50, 0.0));
  // At tick 30 the probe is 1 mm in: 0.8 N.
  CHECK(f[30] == Approx(0.8).epsilon(1e-9));
}
