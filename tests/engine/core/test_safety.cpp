// The safety layer against its rules: peak clamp, continuous (thermal)
// limit, force-rate limit, start ramp, NaN latch, workspace.
#include <cmath>

#include <catch2/catch.hpp>

#include "haptic/safety.hpp"

using haptic::SafetyFilter;
using haptic::SafetyOptions;

namespace {
haptic::DeviceInfo device(double peak = 8.5, double continuous = 1e9) {
  haptic::DeviceInfo d;
  d.max_force_N = peak;
  d.continuous_force_N = continuous;
  return d;
}
constexpr double kT = 1e-3;
}  // namespace

TEST_CASE("the peak clamp scales the force and keeps its direction", "[safety]") {
  SafetyFilter s(device(8.5), {});
  const Eigen::Vector3d f = s.filter({30.0, 40.0, 0.0}, kT);  // 50 N
  CHECK(f.norm() == Approx(8.5));
  CHECK(f.x() / f.y() == Approx(0.75));
  CHECK(s.filter({1.0, -2.0, 0.5}, kT) == Eigen::Vector3d(1.0, -2.0, 0.5));
}

TEST_CASE("the continuous limit trips when the thermal state reaches the rating", "[safety]") {
  SafetyOptions o;
  o.thermal_time_constant_s = 1.0;
  SafetyFilter s(device(8.5, 1.4), o);
  // A steady 3 N: the low-pass of F^2 is 9 (1 - exp(-t/tau)) (discretely:
  // 9 (1 - (1 - T/tau)^n)); it reaches 1.4^2 after n = ln(1 - 1.96/9) / ln(1 - T/tau) ticks.
  const double n_trip = std::log(1.0 - 1.96 / 9.0) / std::log(1.0 - kT / 1.0);
  int first_limited = -1;
  for (int i = 0; i < 1000; ++i) {
    const double f = s.filter({0.0, 3.0, 0.0}, kT).y();
    if (f < 3.0 && first_limited < 0) {
      first_limited = i;
      CHECK(f == Approx(1.4));
    }
  }
  CHECK(first_limited == Approx(n_trip).margin(1.5));
  // Once cool again (zero force for a while), full force is back.
  for (int i = 0; i < 5000; ++i) s.filter(Eigen::Vector3d::Zero(), kT);
  CHECK(s.filter({0.0, 3.0, 0.0}, kT).y() == 3.0);
}

TEST_CASE("the force-rate limit bounds the change per tick", "[safety]") {
  SafetyOptions o;
  o.max_force_rate_N_per_s = 1000.0;  // 1 N per 1 ms tick
  SafetyFilter s(device(), o);
  double previous = 0;
  for (int i = 1; i <= 5; ++i) {
    const double f = s.filter({0.0, 5.0, 0.0}, kT).y();
    CHECK(f == Approx(i * 1.0));
    CHECK(f - previous <= 1.0 + 1e-12);
    previous = f;
  }
  CHECK(s.filter({0.0, 5.0, 0.0}, kT).y() == Approx(5.0));
}

TEST_CASE("forces ramp in at start, only once the command is small", "[safety]") {
  SafetyOptions o;
  o.ramp_time_s = 0.1;
  o.ramp_arm_force_N = 0.5;
  SafetyFilter s(device(), o);
  // A large command at enable (the user is already inside a wall): nothing.
  for (int i = 0; i < 20; ++i) CHECK(s.filter({0.0, 2.0, 0.0}, kT).isZero());
  // Below the arming force, the ramp starts: gain grows by T / ramp per tick.
  CHECK(s.filter({0.0, 0.4, 0.0}, kT).y() == Approx(0.4 * 0.01));
  CHECK(s.filter({0.0, 2.0, 0.0}, kT).y() == Approx(2.0 * 0.02));
  for (int i = 0; i < 200; ++i) s.filter({0.0, 2.0, 0.0}, kT);
  CHECK(s.filter({0.0, 2.0, 0.0}, kT).y() == Approx(2.0));
}

TEST_CASE("a non-finite command latches zero force with a reason", "[safety]") {
  SafetyFilter s(device(), {});
  CHECK(s.filter({0.0, 1.0, 0.0}, kT).y() == 1.0);
  CHECK(s.filter({0.0, std::nan(""), 0.0}, kT).isZero());
  CHECK(s.faulted());
  CHECK(std::string(s.fault_reason()) == "the commanded force is not finite (NaN or Inf)");
  CHECK(s.filter({0.0, 1.0, 0.0}, kT).isZero());
  CHECK(s.filter({0.0, INFINITY, 0.0}, kT).isZero());
  s.reset();
  CHECK(s.filter({0.0, 1.0, 0.0}, kT).y() == 1.0);
}

TEST_CASE("safety: no force while the measured position is outside the workspace", "[safety]") {
  haptic::DeviceInfo dev;
  dev.max_force_N = 10.0;
  dev.workspace_min_m = {-0.1, -0.1, -0.1};
  dev.workspace_max_m = {0.1, 0.1, 0.1};
  SafetyOptions o;  // margin 1 mm
  SafetyFilter s(dev, o);
  const Eigen::Vector3d push(0.0, 2.0, 0.0);
  CHECK(s.filter(push, kT, {0.0, 0.05, 0.0}) == push);
  CHECK(s.filter(push, kT, {0.1005, 0.0, 0.0}) == push);  // within the margin: an end stop reading
  CHECK(s.filter(push, kT, {0.0, -0.102, 0.0}).isZero());
  CHECK(s.filter(push, kT, {0.0, 0.0, 0.5}).isZero());
  CHECK(s.outside_workspace_ticks() == 2);
  CHECK_FALSE(s.faulted());  // not a fault: back inside, the force comes back
  CHECK(s.filter(push, kT, {0.0, 0.0, 0.0}) == push);
  // Without a workspace (unbounded) nothing is refused.
  SafetyFilter open(haptic::DeviceInfo{}, o);
  CHECK(open.filter(push, kT, {5.0, -5.0, 5.0}) == push);
}
