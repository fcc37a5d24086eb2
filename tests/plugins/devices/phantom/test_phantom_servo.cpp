// The HD scheduler drives the servo tick; units convert at the boundary.
#include <catch2/catch.hpp>

#include <chrono>

#include "alloc_counter.hpp"
#include "haptic/errors.hpp"
// Last: it #defines the HD names.
#include "phantom_test_support.hpp"

using namespace haptic;
using namespace haptic::test::phantom;

TEST_CASE("phantom: positions and velocities convert from mm to m, forces stay in N", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_freeze(1);
  const double p_mm[3] = {12.5, -30.0, 40.0};
  const double v_mm_s[3] = {100.0, -200.0, 5.0};
  s.standin_set_state(p_mm, v_mm_s);
  s.standin_set_buttons(3);

  PhantomDevice device(settings());
  device.open();
  DeviceState before;
  REQUIRE(device.read(before));  // open() already read the arm once
  CHECK(before.position_m.y() == Approx(-0.030));

  device.enable_forces();
  Probe probe;
  probe.device = &device;
  probe.force = Eigen::Vector3d(1.5, -2.0, 0.25);
  device.start_scheduler(&Probe::tick, &probe);
  REQUIRE(wait_until([&] { return probe.ticks.load() >= 20; }));
  device.stop_scheduler();

  CHECK(probe.last.position_m.x() == Approx(0.0125).margin(1e-12));
  CHECK(probe.last.position_m.y() == Approx(-0.030).margin(1e-12));
  CHECK(probe.last.position_m.z() == Approx(0.040).margin(1e-12));
  CHECK(probe.last.velocity_m_per_s.x() == Approx(0.100).margin(1e-12));
  CHECK(probe.last.velocity_m_per_s.y() == Approx(-0.200).margin(1e-12));
  CHECK(probe.last.velocity_m_per_s.z() == Approx(0.005).margin(1e-12));
  CHECK(probe.last.buttons == 3u);
  // The HD got the force in N, unchanged, until stop_scheduler zeroed it.
  CHECK(s.commanded_force().norm() == 0.0);
  CHECK(s.output_force().norm() == 0.0);
}

TEST_CASE("phantom: the commanded force reaches the motors in N while the servo runs", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_freeze(1);
  PhantomDevice device(settings());
  device.open();
  device.enable_forces();
  Probe probe;
  probe.device = &device;
  probe.force = Eigen::Vector3d(1.5, -2.0, 0.25);
  probe.stop_after = -1;
  device.start_scheduler(&Probe::tick, &probe);
  REQUIRE(wait_until([&] { return probe.ticks.load() >= 10; }));
  const Eigen::Vector3d out = s.output_force();
  device.stop_scheduler();
  CHECK(out.x() == Approx(1.5));
  CHECK(out.y() == Approx(-2.0));
  CHECK(out.z() == Approx(0.25));
  CHECK(s.output_force().norm() == 0.0);
}

TEST_CASE("phantom: forces above the lower of profile and HD maximum are clamped by the plugin", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_freeze(1);
  auto config = settings(5.0);
  config.max_force_clamping = false;  // the HD would fault on more than 8.5 N
  PhantomDevice device(config);
  device.open();
  device.enable_forces();
  Probe probe;
  probe.device = &device;
  probe.force = Eigen::Vector3d(0.0, 30.0, 0.0);
  device.start_scheduler(&Probe::tick, &probe);
  REQUIRE(wait_until([&] { return probe.ticks.load() >= 10; }));
  const Eigen::Vector3d commanded = s.commanded_force();
  device.stop_scheduler();
  CHECK(commanded.y() == Approx(5.0));
  CHECK(commanded.norm() == Approx(5.0));
  CHECK(probe.failed_reads.load() == 0);
  CHECK(device.last_error().empty());
}

TEST_CASE("phantom: the HD scheduler drives ticks at the set rate, at maximum priority", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_freeze(1);
  for (const double rate : {1000.0, 500.0}) {
    INFO("rate " << rate << " Hz");
    auto config = settings();
    config.profile.rate_hz = rate;
    PhantomDevice device(config);
    device.open();
    device.enable_forces();
    Probe probe;
    probe.device = &device;
    constexpr long kTicks = 100;
    const auto start = std::chrono::steady_clock::now();
    device.start_scheduler(&Probe::tick, &probe);
    REQUIRE(wait_until([&] { return probe.ticks.load() >= kTicks; }));
    device.stop_scheduler();  // after it, the probe is this thread's to read
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const long ticks = probe.ticks.load();
    CHECK(s.standin_last_priority() == HD_MAX_SCHEDULER_PRIORITY);
    CHECK(s.standin_scheduler_rate() == static_cast<unsigned long>(rate));
    // Device time stamps advance one period per tick, exactly.
    CHECK(probe.last.time_s == Approx(static_cast<double>(ticks - 1) / rate).margin(1e-12));
    // The scheduler sleeps to absolute times, so ticks never come faster
    // than the rate (less a 20 ms catch-up after a stall). A slow machine
    // only makes them later: no upper bound.
    CHECK(elapsed >= static_cast<double>(ticks - 1) / rate - 0.025);
    // The 64-bit handle was kept whole: unscheduling removed the callback.
    CHECK(device.scheduler_handle() > 0xFFFFFFFFul);
    CHECK(s.standin_callbacks_scheduled() == 0);
  }
}

TEST_CASE("phantom: a tick that returns false ends the callback with zero force", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_freeze(1);
  PhantomDevice device(settings());
  device.open();
  device.enable_forces();
  Probe probe;
  probe.device = &device;
  probe.force = Eigen::Vector3d(0.0, 1.0, 0.0);
  probe.stop_after = 25;
  device.start_scheduler(&Probe::tick, &probe);
  REQUIRE(wait_until([&] { return s.standin_callbacks_scheduled() == 0; }));
  CHECK(probe.ticks.load() == 25);
  CHECK(s.output_force().norm() == 0.0);
  device.stop_scheduler();  // harmless after the callback ended itself
  device.close();
  CHECK(s.standin_device_open() == 0);
}

TEST_CASE("phantom: the tip moves under the simulated dynamics as the servo pushes it", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  // m = 0.1 kg, no damping, 1 N along x: x(t) = t^2 / 0.2 (semi-implicit Euler
  // at 1 kHz adds dt*t/2*10 = 0.5 %).
  const double no_push[3] = {0, 0, 0};
  s.standin_set_dynamics(0.1, 0.0, no_push);
  PhantomDevice device(settings());
  device.open();
  device.enable_forces();
  Probe probe;
  probe.device = &device;
  probe.force = Eigen::Vector3d(1.0, 0.0, 0.0);
  probe.stop_after = 200;
  const double x0 = [&] {
    DeviceState st;
    device.read(st);
    return st.position_m.x();
  }();
  device.start_scheduler(&Probe::tick, &probe);
  REQUIRE(wait_until([&] { return s.standin_callbacks_scheduled() == 0; }));
  const double t = probe.last.time_s;
  CHECK(probe.last.position_m.x() - x0 == Approx(t * t / 0.2).epsilon(0.03));
  CHECK(probe.last.velocity_m_per_s.x() == Approx(t / 0.1).epsilon(0.03));
}

TEST_CASE("phantom: the servo callback does not allocate", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  const double push[3] = {0.0, -1.0, 0.0};
  s.standin_set_dynamics(0.1, 1.0, push);  // the tip moves: every path is live
  PhantomDevice device(settings());
  device.open();
  device.enable_forces();
  Probe probe;
  probe.device = &device;
  probe.force = Eigen::Vector3d(0.0, 0.5, 0.0);
  device.start_scheduler(&Probe::tick, &probe);
  REQUIRE(wait_until([&] { return probe.ticks.load() >= 20; }));  // past any first-use setup
  // The count covers every thread: here only the HD scheduler thread runs
  // (this one polls, without allocating), through the stand-in, the plugin
  // and the probe. 100 ticks however long they take.
  const long ticks_before = probe.ticks.load();
  bool ran = false;
  std::size_t allocations = 0;
  {
    const haptic::test::AllocationScope scope;
    ran = wait_until([&] { return probe.ticks.load() >= ticks_before + 100; });
    allocations = scope.allocations();
  }
  device.stop_scheduler();
  CHECK(ran);
  CHECK(allocations == 0);
}
