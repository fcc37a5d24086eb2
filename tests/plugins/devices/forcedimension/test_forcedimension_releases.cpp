// The plugin against each Force Dimension SDK release the stand-in plays:
// the releases it supports run (their status arrays fit, the watchdog is set
// in expert mode), the others are refused by name before any device opens.
#include <catch2/catch.hpp>

#include "dhd_error_table.hpp"
#include "haptic/errors.hpp"
// Last: it #defines the DHD names.
#include "forcedimension_test_support.hpp"

using namespace haptic;
using namespace haptic::test::forcedimension;
using Catch::Matchers::Contains;

// Fails on a plugin that sizes the status buffer for one release: 3.11 and
// later write 17 ints, an overrun ASan reports (CI runs this under ASan).
TEST_CASE("forcedimension: every supported SDK release: status polls fit its status array",
          "[forcedimension][releases]") {
  const SupportedRelease r = GENERATE(from_range(kSupportedReleases));
  INFO("SDK " << r.release);
  auto& s = fresh_standin();
  REQUIRE(s.standin_set_release(r.release) == 0);
  REQUIRE(s.standin_status_entries() == r.status_entries);
  const auto env = use_standin();
  auto config = settings();
  config.watchdog_s = 0.0;  // this test is about the status array only
  ForceDimensionDevice device(config);
  device.open();
  CHECK(device.nominal().sdk_release == r.release);  // what open() found, and its status length
  CHECK(device.nominal().status_entries == r.status_entries);
  device.enable_forces();
  // Ten status polls, each writing the release's whole array.
  const int ticks = 10 * static_cast<int>(ForceDimensionDevice::kStatusPollTicks);
  CHECK(run_ticks(device, Eigen::Vector3d(0.0, 1.0, 0.0), ticks) == ticks);
  CHECK(s.output_force().z() == Approx(1.0));
  CHECK(device.last_error().empty());
  // Still polled: the device leaving FORCE mode is seen at the next poll.
  s.standin_force_off(0, DHD_FORCEOFF_BUTTON);
  CHECK(run_ticks(device, Eigen::Vector3d(0.0, 1.0, 0.0), ticks) <
        static_cast<int>(ForceDimensionDevice::kStatusPollTicks));
  CHECK_THAT(device.last_error(), Contains("DHD_FORCEOFF_BUTTON"));
  CHECK(s.output_force().norm() == 0.0);
}

// Fails on a plugin that sets the watchdog without expert mode: every
// release refuses it, and forces never come on.
TEST_CASE("forcedimension: every supported SDK release: the watchdog is set in expert mode, off "
          "again after",
          "[forcedimension][releases]") {
  const SupportedRelease r = GENERATE(from_range(kSupportedReleases));
  INFO("SDK " << r.release);
  auto& s = fresh_standin();
  REQUIRE(s.standin_set_release(r.release) == 0);
  const auto env = use_standin();
  ForceDimensionDevice device(settings());
  device.open();
  CHECK(s.standin_expert_mode() == 0);
  device.enable_forces();
  CHECK(s.standin_watchdog(0) == 32);  // 4 ms
  CHECK(s.standin_watchdog_refusals() == 0);
  CHECK(s.standin_expert_mode() == 0);  // on for dhdSetWatchdog only
  CHECK(s.standin_forces_enabled(0) == 1);
  CHECK(run_ticks(device, Eigen::Vector3d(0.0, 1.0, 0.0), 20) == 20);
  device.close();
  CHECK(s.standin_expert_mode() == 0);
  CHECK(s.standin_device_open(0) == 0);
}

TEST_CASE("forcedimension: an SDK release the plugin does not support is refused by name, "
          "before any device opens",
          "[forcedimension][releases]") {
  struct Case {
    const char* library;
    const char* release;
    const char* why;
  };
  const Case c = GENERATE(Case{HAPTIC_STANDIN_DHD_LEGACY, "3.5.1", "it has no dhdGetMaxForce"},
                          Case{HAPTIC_STANDIN_DHD_LEGACY, "3.7.1", "it has no dhdGetMaxForce"},
                          Case{HAPTIC_STANDIN_DHD_LEGACY, "3.9.0", "older than the oldest release"},
                          Case{HAPTIC_STANDIN_DHD, "3.18.0", "newer than the newest release"},
                          Case{HAPTIC_STANDIN_DHD, "4.0.0", "newer than the newest release"});
  INFO("SDK " << c.release);
  auto& s = fresh_standin(c.library);
  REQUIRE(s.standin_set_release(c.release) == 0);
  const auto env = use_standin(c.library);
  ForceDimensionDevice device(settings());
  try {
    device.open();
    FAIL("open() should have refused SDK " << c.release);
  } catch (const DeviceError& e) {
    CHECK_THAT(e.what(), Contains(std::string("is Force Dimension SDK ") + c.release) &&
                             Contains(c.why) && Contains("Supported: 3.10.0 to 3.17.x") &&
                             Contains("HAPTIC_DHD_LIBRARY"));
  }
  CHECK(s.standin_device_open(0) == 0);
  CHECK(s.standin_set_force_calls(0) == 0);
  CHECK(s.output_force().norm() == 0.0);
  DeviceState state;
  CHECK_FALSE(device.read(state));
  CHECK_FALSE(device.write(Eigen::Vector3d(0.0, 1.0, 0.0)));
  CHECK(s.output_force().norm() == 0.0);
}

TEST_CASE("forcedimension: the legacy stand-in has no dhdGetMaxForce, like SDK 3.7.x",
          "[forcedimension][releases]") {
  auto& legacy = fresh_standin(HAPTIC_STANDIN_DHD_LEGACY);
  CHECK_FALSE(legacy.lib.has("dhdGetMaxForce"));
  CHECK(legacy.standin_status_entries() == 16);  // 3.7.1, its newest
  CHECK(legacy.standin_set_release("3.10.0") == -1);  // it cannot play one with dhdGetMaxForce
  auto& current = fresh_standin();
  CHECK(current.lib.has("dhdGetMaxForce"));
  CHECK(current.standin_status_entries() == 17);  // 3.17.5
  CHECK(current.standin_set_release("3.7.1") == -1);
  CHECK(current.standin_set_release("not a release") == -1);
}

TEST_CASE("forcedimension: the stand-in plays the release in HAPTIC_STANDIN_DHD_RELEASE",
          "[forcedimension][releases]") {
  const ScopedEnv release("HAPTIC_STANDIN_DHD_RELEASE", "3.10.0");
  auto& s = fresh_standin();  // reads it as it resets
  CHECK(s.standin_status_entries() == 16);
  const auto env = use_standin();
  ForceDimensionDevice device(settings());
  device.open();
  device.enable_forces();
  CHECK(run_ticks(device, Eigen::Vector3d(0.0, 1.0, 0.0), 20) == 20);
}

TEST_CASE("forcedimension: DHD_ERROR_NO_REGULATION (22), from SDK 3.10.0, is named",
          "[forcedimension][releases]") {
  using namespace haptic::plugins::forcedimension;
  REQUIRE(find_dhd_error(22));
  CHECK(find_dhd_error(22)->name == std::string("DHD_ERROR_NO_REGULATION"));
  auto& s = fresh_standin();
  REQUIRE(s.standin_set_release("3.10.0") == 0);
  const auto env = use_standin();
  ForceDimensionDevice device(settings());
  device.open();
  device.enable_forces();
  REQUIRE(run_ticks(device, Eigen::Vector3d(0.0, 1.0, 0.0), 5) == 5);
  s.standin_fail_next_set_force(0, 22);
  CHECK(run_ticks(device, Eigen::Vector3d(0.0, 1.0, 0.0), 5) == 0);
  CHECK(s.output_force().norm() == 0.0);
  CHECK(s.standin_forces_enabled(0) == 0);
  CHECK_THAT(device.last_error(), Contains("dhdSetForce failed: DHD_ERROR_NO_REGULATION (22)") &&
                                      Contains("[DHD: no regulation (stand-in)]") &&
                                      Contains("Forces were switched off"));
}

TEST_CASE("forcedimension: a failed dhdEnableExpertMode stops enable_forces and leaves expert mode off",
          "[forcedimension][releases]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  ForceDimensionDevice device(settings());
  device.open();
  s.standin_fail_expert_mode(DHD_ERROR_NOT_AVAILABLE);
  CHECK_THROWS_WITH(device.enable_forces(),
                    Contains("turning on the SDK's expert mode (dhdEnableExpertMode), which "
                             "dhdSetWatchdog needs, failed") &&
                        Contains("DHD_ERROR_NOT_AVAILABLE") && Contains("Set device.watchdog = 0"));
  CHECK(s.standin_expert_mode() == 0);  // turned off even so: the SDK's state was unknown
  CHECK(s.standin_forces_enabled(0) == 0);
  CHECK(s.standin_watchdog(0) == -1);
  CHECK(s.output_force().norm() == 0.0);
}

TEST_CASE("forcedimension: expert mode is never used without a watchdog to set",
          "[forcedimension][releases]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  auto config = settings();
  config.watchdog_s = 0.0;  // leave the device's watchdog
  ForceDimensionDevice device(config);
  device.open();
  device.enable_forces();
  CHECK(s.standin_watchdog(0) == -1);
  CHECK(s.standin_watchdog_refusals() == 0);
  CHECK(s.standin_forces_enabled(0) == 1);
  CHECK(s.standin_expert_mode() == 0);
}
