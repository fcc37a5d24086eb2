// Opening a Force Dimension device through the plugin, on the project's
// stand-in libdhd.so: by index, by serial, the errors, and the limits.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "dhd_error_table.hpp"
#include "haptic/errors.hpp"
#include "test_paths.hpp"
// Last: it #defines the DHD names.
#include "forcedimension_test_support.hpp"

using namespace haptic;
using namespace haptic::test::forcedimension;
using Catch::Matchers::Contains;

TEST_CASE("forcedimension: the plugin loads through the registry by name", "[forcedimension]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  const PluginInfo& info = haptic::test::registry().get(PluginKind::device, "forcedimension");
  CHECK(info.name == "forcedimension");

  PluginSection section;
  section.plugin = "forcedimension";
  section.where = "test: device";
  // Only profile keys plus simulated-device keys: a scene written for the
  // simulated device must run with "plugin" changed alone.
  section.config = {{"max_force", "6 N"}, {"damping", "0.5 N*s/m"},
                    {"initial_position", {"0 mm", "5 mm", "0 mm"}}};
  PluginContext context;
  auto device = haptic::test::registry().create_device(section, context);
  REQUIRE(device);
  CHECK(device->own_scheduler() == nullptr);  // the engine's loop drives it
  device->open();
  CHECK(s.standin_device_open(0) == 1);
  CHECK(device->info().model == "omega.3");
  CHECK(device->info().max_force_N == Approx(6.0));  // lower than the stand-in's 12 N
  CHECK(device->info().damping_N_s_per_m == Approx(0.5));
  device->enable_forces();
  CHECK(s.standin_watchdog(0) == 32);  // the default 4 ms = 32 x 125 us
  device->close();
  CHECK(s.standin_device_open(0) == 0);

  section.config["watchdog"] = "40 ms";  // above what one byte of 125 us holds
  CHECK_THROWS_AS(haptic::test::registry().create_device(section, context), SceneError);
  section.config.erase("watchdog");
  section.config["no_such_key"] = 1;
  CHECK_THROWS_AS(haptic::test::registry().create_device(section, context), SceneError);
}

TEST_CASE("forcedimension: opens the first device, one by index, one by serial", "[forcedimension]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_set_device_count(3);
  s.standin_set_device(1, 22002, DHD_DEVICE_SIGMA331, "sigma.7", 1);
  s.standin_set_device(2, 33003, DHD_DEVICE_OMEGA331, "omega.7", 1);

  SECTION("default: the first available device") {
    ForceDimensionDevice device(settings());
    device.open();
    CHECK(device.nominal().id == 0);
    CHECK(device.nominal().serial == 11001);
    CHECK(device.nominal().device_count == 3);
    CHECK(device.nominal().system_type == DHD_DEVICE_OMEGA3);
    CHECK_FALSE(device.nominal().has_wrist);
    CHECK(s.standin_device_open(0) == 1);
    CHECK(s.standin_device_open(1) == 0);
  }
  SECTION("by index") {
    auto config = settings();
    config.device_index = 1;
    ForceDimensionDevice device(config);
    device.open();
    CHECK(device.nominal().id == 1);
    CHECK(device.nominal().system_name == "sigma.7");
    CHECK(device.nominal().has_wrist);  // orientation available
    CHECK(device.info().model == "sigma.7");
    CHECK(s.standin_device_open(1) == 1);
    CHECK(s.standin_device_open(0) == 0);
    device.close();
    CHECK(s.standin_device_open(1) == 0);
  }
  SECTION("by serial") {
    auto config = settings();
    config.serial = 33003;
    ForceDimensionDevice device(config);
    device.open();
    CHECK(device.nominal().id == 2);
    CHECK(device.nominal().serial == 33003);
    CHECK(device.nominal().system_type == DHD_DEVICE_OMEGA331);
    CHECK(s.standin_device_open(2) == 1);
  }
}

TEST_CASE("forcedimension: opening errors name the device and what to check", "[forcedimension]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  SECTION("an unknown serial") {
    s.standin_set_device_count(2);
    auto config = settings();
    config.serial = 4242;
    ForceDimensionDevice device(config);
    CHECK_THROWS_WITH(device.open(), Contains("cannot open serial 4242") &&
                                         Contains("dhdOpenSerial(4242) failed") &&
                                         Contains("DHD_ERROR_NO_DEVICE_FOUND") &&
                                         Contains("None of the 2 connected device(s) has serial 4242"));
    CHECK(s.standin_device_open(0) == 0);
  }
  SECTION("no device connected") {
    s.standin_set_device_count(0);
    ForceDimensionDevice device(settings());
    CHECK_THROWS_WITH(device.open(), Contains("no Force Dimension device found") &&
                                         Contains("dhdGetDeviceCount() = 0") && Contains("USB"));
  }
  SECTION("an index past the connected devices") {
    s.standin_set_device_count(2);
    auto config = settings();
    config.device_index = 2;
    ForceDimensionDevice device(config);
    CHECK_THROWS_WITH(device.open(), Contains("device.device_index is 2, but 2 device(s) are "
                                              "connected (indices 0 to 1)"));
  }
  SECTION("a device another program has open") {
    s.standin_set_device_count(1);
    auto config = settings();
    config.device_index = 0;
    ForceDimensionDevice first(config), second(config);
    first.open();
    CHECK_THROWS_WITH(second.open(), Contains("cannot open device_index 0") &&
                                         Contains("DHD_ERROR_DEVICE_IN_USE"));
    CHECK(s.standin_device_open(0) == 1);  // the first keeps it
  }
  SECTION("both index and serial") {
    auto config = settings();
    config.device_index = 0;
    config.serial = 11001;
    ForceDimensionDevice device(config);
    CHECK_THROWS_WITH(device.open(), Contains("both set"));
  }
}

TEST_CASE("forcedimension: the lower of the profile's and the device's force limit wins",
          "[forcedimension]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  {
    s.standin_set_max_force(0, 5.0);
    ForceDimensionDevice device(settings(8.0));
    device.open();
    CHECK(device.nominal().max_force_N == Approx(5.0));
    CHECK(device.info().max_force_N == Approx(5.0));
    CHECK(device.info().continuous_force_N == Approx(3.0));
  }
  {
    s.standin_set_max_force(0, 12.0);
    ForceDimensionDevice device(settings(8.0));
    device.open();
    CHECK(device.info().max_force_N == Approx(8.0));
  }
  {
    s.standin_set_max_force(0, -1.0);  // the SDK's limit disabled: the profile's stands
    ForceDimensionDevice device(settings(8.0));
    device.open();
    CHECK(std::isnan(device.nominal().max_force_N));
    CHECK(device.info().max_force_N == Approx(8.0));
  }
  for (const double broken : {4.9e-324, 1e300, std::numeric_limits<double>::infinity()}) {
    INFO("dhdGetMaxForce = " << broken);
    s.standin_set_max_force(0, broken);  // no device's limit: the profile's stands
    ForceDimensionDevice device(settings(8.0));
    device.open();
    CHECK(std::isnan(device.nominal().max_force_N));
    CHECK(device.info().max_force_N == Approx(8.0));
    REQUIRE(device.warnings().size() == 1);
    CHECK_THAT(device.warnings().front(), Contains("outside the 0.01-1000 N of any device: ignored"));
  }
  {
    s.standin_set_max_force(0, -1.0);  // neither gives one: refuse to run
    ForceDimensionDevice device(settings(0.0));
    CHECK_THROWS_WITH(device.open(), Contains("has no force limit set") &&
                                         Contains("device.max_force"));
    CHECK(s.standin_device_open(0) == 0);  // closed again
  }
}

TEST_CASE("forcedimension: enabling sets the watchdog, then forces on; close turns them off",
          "[forcedimension]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  auto config = settings();
  config.watchdog_s = 0.010;
  ForceDimensionDevice device(config);
  device.open();
  CHECK(s.standin_forces_enabled(0) == 0);  // not before enable_forces()
  CHECK(s.standin_watchdog(0) == -1);
  device.enable_forces();
  CHECK(s.standin_watchdog(0) == 80);  // 10 ms / 125 us
  CHECK(device.nominal().watchdog_ticks == 80);
  CHECK(s.standin_forces_enabled(0) == 1);
  device.disable_forces();
  CHECK(s.standin_forces_enabled(0) == 0);
  device.enable_forces();
  device.close();
  CHECK(s.standin_forces_enabled(0) == 0);
  CHECK(s.standin_device_open(0) == 0);
}

TEST_CASE("forcedimension: every DHD error code has a name and a meaning", "[forcedimension]") {
  using namespace haptic::plugins::forcedimension;
  CHECK(dhd_error_table().size() == 23);  // DHD_NO_ERROR .. DHD_ERROR_NO_REGULATION (3.10.0)
  for (int code = 0; code < 23; ++code) {
    const auto* e = find_dhd_error(code);
    REQUIRE(e);
    CHECK(std::string(e->name).rfind("DHD_", 0) == 0);
    CHECK(std::string(e->meaning).size() > 10);
  }
  CHECK(find_dhd_error(2)->name == std::string("DHD_ERROR_COM"));
  CHECK_THAT(describe_dhd_error(99, "x"), Contains("unknown DHD error (99)") && Contains("[DHD: x]"));
}
