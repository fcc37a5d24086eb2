// The replay device on its own: exact samples at recorded instants, linear
// interpolation between them at another rate, the end of the log, and
// forces that are recorded but move nothing.
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "replay_helpers.hpp"

namespace rp = haptic::test::replay;

namespace {

// A 100 Hz log of a curved path (so interpolation differs from the curve).
constexpr int kSamples = 6;
constexpr double kLogPeriod = 0.01;  // s
double path_y(double i) { return 0.004 * std::cos(0.7 * i) + 1e-4 * i * i; }  // m, i in samples
double path_x(double i) { return -0.002 * i; }

std::filesystem::path write_100hz_log(const std::string& test, bool with_velocity) {
  std::string text = with_velocity ? "time_s,x_m,y_m,z_m,vx_m_per_s,vy_m_per_s,vz_m_per_s\n" : "time_s,x_m,y_m,z_m\n";
  char row[256];
  for (int i = 0; i < kSamples; ++i) {
    std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,0", i * kLogPeriod, path_x(i), path_y(i));
    text += row;
    if (with_velocity) {
      std::snprintf(row, sizeof row, ",0,%.17g,0", 0.1 * i);  // m/s, a ramp to interpolate
      text += row;
    }
    text += "\n";
  }
  return rp::write_file(rp::temp_dir(test) / "path.csv", text);
}

}  // namespace

TEST_CASE("replay device: at 10x the log's rate, samples exactly at recorded instants, linear between",
          "[replay][device]") {
  const auto file = write_100hz_log("interp", false);
  auto device = rp::make_device({{"file", file.string()}, {"rate", "1 kHz"}});
  CHECK(device->simulation() != nullptr);
  const auto& log = device->log();
  const double T = 1.0 / device->info().rate_hz;
  std::vector<double> signals(device->signal_names().size());
  haptic::DeviceState s;
  const int ticks = (kSamples - 1) * 10 + 1;  // up to and including the last sample
  for (int k = 0; k < ticks; ++k) {
    INFO("tick " << k << ", t = " << device->time());
    REQUIRE(device->read(s));
    device->read_signals(signals);
    const int i = k / 10, r = k % 10;
    CHECK(signals[2] == i);  // sample_index: the sample at or before t
    if (r == 0) {
      // The device clock summed 0.001 ten times (0.009999999999999998, not
      // 0.01): within the snap tolerance, so the sample itself.
      CHECK(signals[3] == 0.0);
      CHECK(s.position_m == log.position_m[static_cast<std::size_t>(i)]);
      // Backward difference of the positions (0 at the first sample).
      const double v = i == 0 ? 0.0 : (path_y(i) - path_y(i - 1)) / kLogPeriod;
      CHECK(s.velocity_m_per_s.y() == Approx(v).epsilon(1e-9));
    } else {
      CHECK(signals[3] == 1.0);
      const double w = r / 10.0;
      CHECK(s.position_m.y() == Approx(path_y(i) + w * (path_y(i + 1) - path_y(i))).margin(1e-15));
      CHECK(s.position_m.x() == Approx(path_x(i) + w * (path_x(i + 1) - path_x(i))).margin(1e-15));
      // Velocity: the slope of the segment being crossed.
      CHECK(s.velocity_m_per_s.y() == Approx((path_y(i + 1) - path_y(i)) / kLogPeriod).epsilon(1e-9));
      // A straight line, not the curve: mid-segment the chord is off the path.
      if (r == 5) CHECK(std::abs(s.position_m.y() - path_y(i + 0.5)) > 1e-6);
    }
    CHECK(s.time_s == Approx(k * T).margin(1e-12));
    CHECK(signals[0] == s.time_s);
    device->advance(T);
  }
}

TEST_CASE("replay device: recorded velocities are interpolated like the positions", "[replay][device]") {
  const auto file = write_100hz_log("interp_velocity", true);
  auto device = rp::make_device({{"file", file.string()}, {"rate", "400 Hz"}});
  haptic::DeviceState s;
  // 2.5 ms steps: t = 0.0125 s is a quarter past sample 1.
  for (int k = 0; k < 5; ++k) {
    REQUIRE(device->read(s));
    device->advance(0.0025);
  }
  REQUIRE(device->read(s));
  CHECK(s.velocity_m_per_s.y() == Approx(0.1 + 0.25 * 0.1).epsilon(1e-12));
  CHECK(s.position_m.y() == Approx(path_y(1) + 0.25 * (path_y(2) - path_y(1))).margin(1e-15));
}

TEST_CASE("replay device: after its last sample read() fails and says where the log ended", "[replay][device]") {
  const auto file = write_100hz_log("end", false);
  auto device = rp::make_device({{"file", file.string()}, {"rate", "100 Hz"}});
  haptic::DeviceState s;
  for (int k = 0; k < kSamples; ++k) {
    REQUIRE(device->read(s));
    device->advance(kLogPeriod);
  }
  CHECK(device->last_error().empty());
  CHECK_FALSE(device->read(s));
  CHECK(device->last_error() == "replay: " + file.string() + " ended at t = 0.05 s (its last sample, line 7)");
  CHECK_FALSE(device->read(s));  // stays ended
  // reset(): the log plays again from its first sample.
  device->reset(7);
  REQUIRE(device->read(s));
  CHECK(s.position_m == device->log().position_m[0]);
  CHECK(device->last_error().empty());
}

TEST_CASE("replay device: forces are recorded as signals and move nothing (open loop)", "[replay][device]") {
  const auto file = write_100hz_log("open_loop", false);
  auto device = rp::make_device({{"file", file.string()}, {"rate", "100 Hz"}});
  const auto& names = device->signal_names();
  REQUIRE(names == std::vector<std::string>{"replay_time_s", "log_time_s", "sample_index", "interpolated",
                                            "written_force_x_N", "written_force_y_N", "written_force_z_N"});
  std::vector<double> signals(names.size());
  haptic::DeviceState s;
  for (int k = 0; k < kSamples; ++k) {
    REQUIRE(device->read(s));
    CHECK(s.position_m == device->log().position_m[static_cast<std::size_t>(k)]);  // whatever was pushed
    const Eigen::Vector3d f(0.0, 100.0 * (k + 1), -3.0);                           // a large force, N
    REQUIRE(device->write(f));
    device->read_signals(signals);
    CHECK(signals[4] == 0.0);
    CHECK(signals[5] == f.y());
    CHECK(signals[6] == f.z());
    device->advance(kLogPeriod);
  }
  // Forces off: what is written is not applied, and the record says zero.
  device->disable_forces();
  REQUIRE(device->write(Eigen::Vector3d(1, 2, 3)));
  CHECK(device->written_force().isZero());
  // A non-finite force is refused.
  device->enable_forces();
  CHECK_FALSE(device->write(Eigen::Vector3d(0, std::nan(""), 0)));
  CHECK(device->last_error().find("non-finite force") != std::string::npos);
}
