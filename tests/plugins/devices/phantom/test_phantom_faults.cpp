// HD errors in the middle of a run: zero force, the callback ends, and the
// engine learns why through read() / last_error().
#include <catch2/catch.hpp>

#include "haptic/errors.hpp"
// Last: it #defines the HD names.
#include "phantom_test_support.hpp"

using namespace haptic;
using namespace haptic::test::phantom;
using Catch::Matchers::Contains;

namespace {

struct FaultRun {
  long ticks_before_fault = 0;
  long failed_reads = 0;
  Eigen::Vector3d force_before = Eigen::Vector3d::Zero();
};

// Runs the servo pushing 2 N up, injects `code` after 50 frames, and waits
// for the callback to end.
FaultRun run_until_fault(Standin& s, PhantomDevice& device, unsigned code) {
  device.open();
  device.enable_forces();
  Probe probe;
  probe.device = &device;
  probe.force = Eigen::Vector3d(0.0, 2.0, 0.0);
  device.start_scheduler(&Probe::tick, &probe);
  REQUIRE(wait_until([&] { return probe.ticks.load() >= 20; }));
  FaultRun r;
  r.force_before = s.output_force();
  s.standin_inject_error(code, 30);
  REQUIRE(wait_until([&] { return s.standin_callbacks_scheduled() == 0; }));
  r.ticks_before_fault = probe.ticks.load();
  r.failed_reads = probe.failed_reads.load();
  return r;
}

}  // namespace

TEST_CASE("phantom: HD_COMM_ERROR mid-run zeroes the force and names the error", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_freeze(1);
  PhantomDevice device(settings());
  const FaultRun r = run_until_fault(s, device, HD_COMM_ERROR);
  CHECK(r.force_before.y() == Approx(2.0));
  CHECK(r.ticks_before_fault >= 50);
  // The engine's tick ran once more and saw the fault through read().
  CHECK(r.failed_reads == 1);
  CHECK(s.output_force().norm() == 0.0);
  CHECK(s.standin_forces_enabled() == 0);
  DeviceState state;
  CHECK_FALSE(device.read(state));
  CHECK_THAT(device.last_error(), Contains("HD_COMM_ERROR") && Contains("communication") &&
                                      Contains("Forces were switched off"));
  // No further ticks reach the engine.
  const long ticks = s.standin_ticks();
  REQUIRE(wait_until([&] { return s.standin_ticks() > static_cast<unsigned long long>(ticks) + 20; }));
  CHECK(s.output_force().norm() == 0.0);
  device.close();
  CHECK(s.standin_device_open() == 0);
}

TEST_CASE("phantom: HD_EXCEEDED_MAX_FORCE mid-run zeroes the force and names the error", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_freeze(1);
  PhantomDevice device(settings());
  const FaultRun r = run_until_fault(s, device, HD_EXCEEDED_MAX_FORCE);
  CHECK(r.failed_reads == 1);
  CHECK(s.output_force().norm() == 0.0);
  CHECK(s.standin_forces_enabled() == 0);
  CHECK_THAT(device.last_error(),
             Contains("HD_EXCEEDED_MAX_FORCE") && Contains("nominal maximum force"));
  DeviceState state;
  CHECK_FALSE(device.read(state));
  Eigen::Vector3d f(0, 1, 0);
  CHECK_FALSE(device.write(f));
}

TEST_CASE("phantom: HD_EXCEEDED_MAX_VELOCITY and unknown codes are reported too", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_freeze(1);
  SECTION("velocity") {
    PhantomDevice device(settings());
    run_until_fault(s, device, HD_EXCEEDED_MAX_VELOCITY);
    CHECK_THAT(device.last_error(), Contains("HD_EXCEEDED_MAX_VELOCITY"));
  }
  SECTION("a code not in the table") {
    PhantomDevice device(settings());
    run_until_fault(s, device, 0x777);
    CHECK_THAT(device.last_error(), Contains("unknown HD error") && Contains("0x777"));
  }
  CHECK(s.output_force().norm() == 0.0);
}

TEST_CASE("phantom: a non-finite force command zeroes the force and stops", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_freeze(1);
  PhantomDevice device(settings());
  device.open();
  device.enable_forces();
  Probe probe;
  probe.device = &device;
  probe.force = Eigen::Vector3d(0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  device.start_scheduler(&Probe::tick, &probe);
  REQUIRE(wait_until([&] { return s.standin_callbacks_scheduled() == 0; }));
  CHECK(s.commanded_force().norm() == 0.0);
  CHECK(s.output_force().norm() == 0.0);
  CHECK_THAT(device.last_error(), Contains("non-finite"));
}
