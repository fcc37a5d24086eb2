// Opening a Phantom through the plugin, on the project's stand-in libHD.so.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <string>

#include "haptic/device_profile.hpp"
#include "haptic/errors.hpp"
#include "hd_error_table.hpp"
#include "test_paths.hpp"
// Last: it #defines the HD names.
#include "phantom_test_support.hpp"

using namespace haptic;
using namespace haptic::test::phantom;
using Catch::Matchers::Contains;

TEST_CASE("phantom: the plugin loads through the registry by name", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  const PluginInfo& info = haptic::test::registry().get(PluginKind::device, "phantom");
  CHECK(info.name == "phantom");
  CHECK_FALSE(info.path.empty());

  PluginSection section;
  section.plugin = "phantom";
  section.where = "test: device";
  // Only profile keys plus simulated-device keys: a scene written for the
  // simulated device must run with "plugin" changed alone.
  section.config = {{"max_force", "6 N"}, {"damping", "0.5 N*s/m"}, {"initial_position", {"0 mm", "5 mm", "0 mm"}}};
  PluginContext context;
  auto device = haptic::test::registry().create_device(section, context);
  REQUIRE(device);
  CHECK(device->own_scheduler() != nullptr);
  CHECK(device->info().max_force_N == Approx(6.0));
  device->open();
  CHECK(s.standin_device_open() == 1);
  CHECK(device->info().max_force_N == Approx(6.0));  // lower than the HD's 8.5 N
  CHECK(device->info().damping_N_s_per_m == Approx(0.5));  // the HD does not report it
  device->close();
  CHECK(s.standin_device_open() == 0);

  section.config["no_such_key"] = 1;
  CHECK_THROWS_AS(haptic::test::registry().create_device(section, context), SceneError);
}

TEST_CASE("phantom: opening reads the model and nominal limits, and the lower max force wins", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  {
    PhantomDevice device(settings(10.0));  // profile above the HD's 8.5 N
    device.open();
    CHECK(device.info().model == "PHANToM Premium 1.5 (haptic stand-in)");
    CHECK(device.info().max_force_N == Approx(8.5));
    CHECK(device.info().continuous_force_N == Approx(1.4));  // HD 1.4 N < profile 3 N
    CHECK(device.info().damping_N_s_per_m == Approx(0.6));   // profile fills it
    CHECK(device.info().mass_kg == Approx(0.1));
    CHECK(device.info().dof == 3);
    CHECK(device.info().rate_hz == Approx(1000.0));
    CHECK(device.nominal().max_stiffness_N_per_m == Approx(3500.0));  // 3.5 N/mm
    CHECK(device.nominal().max_damping_N_s_per_m == Approx(5.0));     // 0.005 N*s/mm
    CHECK(device.nominal().serial == "STANDIN-0001");
    CHECK(device.warnings().empty());
    CHECK(device.library_path().find("standin") != std::string::npos);
    CHECK(s.standin_scheduler_running() == 1);
    CHECK(s.standin_forces_enabled() == 0);  // not before enable_forces()
    device.enable_forces();
    CHECK(s.standin_forces_enabled() == 1);
    CHECK(s.standin_clamping_enabled() == 1);
    device.close();
    CHECK(s.standin_forces_enabled() == 0);
    CHECK(s.standin_scheduler_running() == 0);
    CHECK(s.standin_device_open() == 0);
  }
  {
    PhantomDevice device(settings(5.0));
    device.open();
    CHECK(device.info().max_force_N == Approx(5.0));
    CHECK(device.info().continuous_force_N == Approx(1.4));
  }
}

TEST_CASE("phantom: an unknown device name says which name and where to configure it", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  auto config = settings();
  config.device_name = "Left Arm";
  PhantomDevice device(config);
  try {
    device.open();
    FAIL("open() should have thrown");
  } catch (const DeviceError& e) {
    CHECK_THAT(e.what(), Contains("\"Left Arm\"") && Contains("HD_DEVICE_FAULT") &&
                             Contains("device_name") && Contains("PHANToM Configuration"));
  }
  CHECK(s.standin_device_open() == 0);
  s.standin_set_device_name("Left Arm");
  device.open();  // the same object opens once the name is known
  CHECK(s.standin_device_open() == 1);
}

TEST_CASE("phantom: a refused servo rate falls back to 1 kHz and says so", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  SECTION("HD_INVALID_VALUE for an unsupported rate") {
    auto config = settings();
    config.profile.rate_hz = 1500.0;
    PhantomDevice device(config);
    device.open();
    CHECK(device.info().rate_hz == Approx(1000.0));
    CHECK(s.standin_scheduler_rate() == 1000);
    REQUIRE(device.warnings().size() == 1);
    CHECK_THAT(device.warnings()[0], Contains("1500 Hz") && Contains("HD_INVALID_VALUE"));
  }
  SECTION("HD_TIMER_ERROR") {
    auto config = settings();
    config.profile.rate_hz = 2000.0;
    s.standin_inject_rate_error(HD_TIMER_ERROR);
    PhantomDevice device(config);
    device.open();
    CHECK(device.info().rate_hz == Approx(1000.0));
    REQUIRE(device.warnings().size() == 1);
    CHECK_THAT(device.warnings()[0], Contains("HD_TIMER_ERROR"));
  }
  SECTION("a supported rate is used as asked") {
    auto config = settings();
    config.profile.rate_hz = 500.0;
    PhantomDevice device(config);
    device.open();
    CHECK(device.info().rate_hz == Approx(500.0));
    CHECK(s.standin_scheduler_rate() == 500);
    CHECK(device.warnings().empty());
  }
}

TEST_CASE("phantom: a calibration that needs an update is updated automatically", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  s.standin_set_calibration_styles(HD_CALIBRATION_ENCODER_RESET | HD_CALIBRATION_AUTO);
  s.standin_set_calibration(HD_CALIBRATION_NEEDS_UPDATE, 3);
  PhantomDevice device(settings());
  device.open();
  CHECK(device.calibration_updates() == 3);
  CHECK(s.standin_calibration_updates() == 3);
  CHECK(s.standin_device_open() == 1);
}

TEST_CASE("phantom: a calibration that needs manual input fails with what to do", "[phantom]") {
  auto& s = fresh_standin();
  const auto env = use_standin();
  SECTION("inkwell") {
    s.standin_set_calibration_styles(HD_CALIBRATION_INKWELL);
    s.standin_set_calibration(HD_CALIBRATION_NEEDS_MANUAL_INPUT, 0);
    PhantomDevice device(settings());
    CHECK_THROWS_WITH(device.open(), Contains("HD_CALIBRATION_NEEDS_MANUAL_INPUT") &&
                                         Contains("inkwell") && Contains("run again") &&
                                         Contains("\"Default PHANToM\""));
  }
  SECTION("encoder reset (Phantom Premium)") {
    s.standin_set_calibration_styles(HD_CALIBRATION_ENCODER_RESET);
    s.standin_set_calibration(HD_CALIBRATION_NEEDS_MANUAL_INPUT, 0);
    PhantomDevice device(settings());
    CHECK_THROWS_WITH(device.open(), Contains("reset") && Contains("encoders"));
  }
  // A failed open leaves nothing running.
  CHECK(s.standin_device_open() == 0);
  CHECK(s.standin_scheduler_running() == 0);
  CHECK(s.standin_calibration_updates() == 0);
}

TEST_CASE("phantom: the error table covers every HD error code with its vendor value", "[phantom]") {
#define CODE(name) {#name, name}
  const std::map<std::string, unsigned> vendor{
      CODE(HD_INVALID_ENUM),        CODE(HD_INVALID_VALUE),
      CODE(HD_INVALID_OPERATION),   CODE(HD_INVALID_INPUT_TYPE),
      CODE(HD_BAD_HANDLE),          CODE(HD_WARM_MOTORS),
      CODE(HD_EXCEEDED_MAX_FORCE),  CODE(HD_EXCEEDED_MAX_FORCE_IMPULSE),
      CODE(HD_EXCEEDED_MAX_VELOCITY), CODE(HD_FORCE_ERROR),
      CODE(HD_DEVICE_FAULT),        CODE(HD_DEVICE_ALREADY_INITIATED),
      CODE(HD_COMM_ERROR),          CODE(HD_COMM_CONFIG_ERROR),
      CODE(HD_TIMER_ERROR),         CODE(HD_ILLEGAL_BEGIN),
      CODE(HD_ILLEGAL_END),         CODE(HD_FRAME_ERROR),
      CODE(HD_INVALID_PRIORITY),    CODE(HD_SCHEDULER_FULL),
      CODE(HD_INVALID_LICENSE)};
#undef CODE
  const auto table = haptic::plugins::phantom::hd_error_table();
  CHECK(table.size() == vendor.size());
  for (const auto& entry : table) {
    INFO(entry.name);
    REQUIRE(vendor.count(entry.name) == 1);
    CHECK(entry.code == vendor.at(entry.name));
    CHECK(std::string(entry.meaning).size() > 20);
  }
  CHECK_THAT(haptic::plugins::phantom::describe_hd_error(0x302, 7, "lost"),
             Contains("HD_COMM_ERROR (0x302, internal 7)") && Contains("[HD: lost]"));
}

TEST_CASE("phantom accepts every scene key of the simulated device but its fault injection", "[phantom]") {
  // One list in the core (haptic/device_profile.hpp), added to every device
  // plugin by the registry: a scene runs on the Phantom with only "plugin"
  // changed.
  auto& r = haptic::test::registry();
  const PluginDescriptor& sim = *r.get(PluginKind::device, "simulated").descriptor;
  const PluginDescriptor& phantom = *r.get(PluginKind::device, "phantom").descriptor;
  // A section with every key the simulated device accepts (at its default)
  // but fault injection validates for the Phantom.
  PluginSection section;
  section.plugin = "phantom";
  section.where = "test: device";
  section.config = nlohmann::json::object();
  int keys = 0;
  for (const ConfigKey& k : haptic::device_keys({sim.keys, sim.key_count})) {
    const std::string name = k.name, value = k.default_value;
    if (name.rfind("fault_", 0) == 0 || value.empty() || value == "auto") continue;
    section.config[name] = nlohmann::json::parse(value, nullptr, false).is_discarded() ? nlohmann::json(value)
                                                                                       : nlohmann::json::parse(value);
    ++keys;
  }
  section.config["max_force"] = "6 N";
  REQUIRE(keys >= 8);
  INFO(section.config.dump());
  CHECK_NOTHROW(r.configure(PluginKind::device, section));
  // ... and declares none of the shared keys itself: no copy to drift.
  for (std::size_t i = 0; i < phantom.key_count; ++i)
    for (const ConfigKey& k : haptic::device_simulation_keys()) CHECK(std::string(phantom.keys[i].name) != k.name);
}
