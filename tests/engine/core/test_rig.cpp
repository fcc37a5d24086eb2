// Several devices in one servo loop (haptic/rig.hpp) and the scene's
// "devices" list: the two-handed scene against two one-device runs, the
// settled forces against the spring law, a fault on one device stopping
// both, and the scene's errors.
#include <catch2/catch.hpp>

#include <cmath>

#include "alloc_counter.hpp"
#include "fakes.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/errors.hpp"
#include "haptic/rig.hpp"
#include "haptic/simulator.hpp"
#include "test_paths.hpp"

namespace {

using haptic::Recorder;
using haptic::Rig;
using haptic::Scene;
using nlohmann::json;

Scene two_hands(std::vector<std::string> overrides = {}) {
  return haptic::load_scene(haptic::test::scene_path("two_hands.json"), overrides);
}

std::unique_ptr<Recorder> run_fast(Rig& rig, double duration_s) {
  haptic::Simulator sim(rig);
  sim.record(4000);
  haptic::RunOptions o;
  o.duration_s = duration_s;
  const auto report = sim.run(o);
  REQUIRE(report.stop_reason.empty());
  return sim.take_recorder();
}

json two_device_doc() {
  return json::parse(R"({
    "devices": [
      {"name": "a", "device": {"plugin": "simulated", "profile": "phantom_premium_1_5"}},
      {"name": "b", "device": {"plugin": "simulated", "profile": "phantom_premium_1_5"}, "seed": 40}
    ],
    "collision": {"plugin": "bullet"},
    "stabilizer": {"plugin": "none"},
    "seed": 7,
    "objects": []
  })");
}

std::string scene_error(json doc, std::vector<std::string> overrides = {}) {
  try {
    haptic::parse_scene(std::move(doc), "rig.json", overrides);
  } catch (const haptic::SceneError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("two devices on one box give, tick by tick, the forces of two one-device runs", "[rig]") {
  const Scene scene = two_hands();
  REQUIRE(scene.device_count() == 2);
  auto rig = build_rig(scene, haptic::test::registry());
  const auto both = run_fast(*rig, 2.0);
  REQUIRE(both->rows() == 2000);

  for (std::size_t i = 0; i < 2; ++i) {
    const std::string name = scene.devices[i].name;
    auto alone = haptic::build_engine(scene.for_device(i), haptic::test::registry());
    Rig one = Rig::of(*alone);
    const auto single = run_fast(one, 2.0);
    REQUIRE(single->rows() == both->rows());
    std::size_t compared = 0;
    for (std::size_t c = 1; c < single->columns().size(); ++c) {
      const std::string& column = single->columns()[c];
      const std::size_t in_rig = both->column(name + "." + column);
      for (std::size_t r = 0; r < single->rows(); ++r) {
        const double a = single->at(r, c), b = both->at(r, in_rig);
        if (!(a == b || (std::isnan(a) && std::isnan(b)))) {
          FAIL(name << "." << column << " differs at row " << r << ": " << b << " in the rig, " << a << " alone");
        }
        ++compared;
      }
    }
    CHECK(compared > 2000 * 20);
    CHECK(both->series("time_s") == single->series("time_s"));
  }
}

TEST_CASE("each handle settles where its 1 N push meets the 0.8 N/mm box", "[rig]") {
  auto rig = build_rig(two_hands(), haptic::test::registry());
  const auto log = run_fast(*rig, 2.0);
  const std::size_t last = log->rows() - 1;
  // Static balance: k e = F, e = 1 N / 800 N/m = 1.25 mm, within one encoder count (0.03 mm).
  CHECK(log->at(last, log->column("left.penetration_m")) == Approx(1.25e-3).margin(3e-5));
  CHECK(log->at(last, log->column("right.penetration_m")) == Approx(1.25e-3).margin(3e-5));
  CHECK(log->at(last, log->column("left.fx_N")) == Approx(-1.0).margin(0.03));
  CHECK(log->at(last, log->column("right.fx_N")) == Approx(1.0).margin(0.03));
  // The box's faces are at x = -+20 mm.
  CHECK(log->at(last, log->column("left.x_m")) == Approx(-0.02 + 1.25e-3).margin(3e-5));
  CHECK(log->at(last, log->column("right.x_m")) == Approx(0.02 - 1.25e-3).margin(3e-5));
}

TEST_CASE("a rig's log has time once and every device's columns under its name", "[rig]") {
  auto rig = build_rig(two_hands(), haptic::test::registry());
  const auto columns = rig->record_columns();
  const auto own = rig->engine(0).record_columns();
  REQUIRE(columns.size() == 1 + (own.size() - 1) + (rig->engine(1).record_columns().size() - 1));
  CHECK(columns[0] == "time_s");
  CHECK(columns[1] == "left." + own[1]);
  CHECK(std::count(columns.begin(), columns.end(), "right.fx_N") == 1);
  CHECK(std::count(columns.begin(), columns.end(), "right.stabilizer." +
                   rig->engine(1).stabilizer().signal_names().front()) == 1);

  const Scene flat = haptic::load_scene(haptic::test::scene_path("flat_wall.json"));
  auto single = build_rig(flat, haptic::test::registry());
  CHECK(single->record_columns() == single->engine(0).record_columns());
}

TEST_CASE("a rig's tick and its log row do not allocate", "[rig][alloc]") {
  auto rig = build_rig(two_hands(), haptic::test::registry());
  std::vector<double> row(rig->record_columns().size());
  rig->start();
  haptic::test::AllocationScope scope;
  for (int i = 0; i < 500; ++i) {
    REQUIRE(rig->tick(1e-3));
    rig->record_row(row);
    rig->advance(1e-3);
  }
  CHECK(scope.allocations() == 0);
  rig->stop();
}

TEST_CASE("a fault on one device stops every device of the rig with zero force", "[rig][fault]") {
  auto rig = build_rig(two_hands(), haptic::test::registry());
  rig->start();
  for (int i = 0; i < 1500; ++i) {
    REQUIRE(rig->tick(1e-3));
    rig->advance(1e-3);
  }
  REQUIRE(rig->engine(0).last().applied_force_N.norm() > 0.5);
  auto nan = std::make_unique<haptic::test::SpringStabilizer>();
  nan->produce_nan = true;
  rig->engine(1).swap_stabilizer(std::move(nan));
  CHECK_FALSE(rig->tick(1e-3));
  CHECK_FALSE(rig->running());
  CHECK_FALSE(rig->engine(0).running());
  CHECK(rig->fault() == "right: safety: the commanded force is not finite (NaN or Inf)");
  CHECK(rig->engine(0).fault() == "emergency stop: another device of the rig stopped");
  CHECK_FALSE(rig->tick(1e-3));
  rig->stop();
}

TEST_CASE("devices take the scene's stabilizer, operator and seed unless they name their own", "[rig][scene]") {
  const Scene scene = haptic::parse_scene(two_device_doc(), "rig.json");
  REQUIRE(scene.devices.size() == 2);
  CHECK(scene.devices[0].seed == 7);
  CHECK(scene.devices[1].seed == 40);
  CHECK(scene.devices[1].stabilizer.plugin == "none");
  CHECK(scene.for_device(1).seed == 40);
  REQUIRE(scene.for_device(1).devices.size() == 1);
  CHECK(scene.for_device(1).devices[0].name == "b");
  CHECK(scene.devices[0].device.plugin == "simulated");  // the first device's, for one-device readers

  json no_seed = two_device_doc();
  no_seed["devices"][1].erase("seed");
  CHECK(haptic::parse_scene(no_seed, "rig.json").devices[1].seed == 8);

  // A profile override reaches its device before the merge.
  const Scene omni = haptic::parse_scene(two_device_doc(), "rig.json", std::vector<std::string>{
                                             "devices.1.device.profile=phantom_omni"});
  CHECK(omni.devices[0].device.config.at("max_force") != omni.devices[1].device.config.at("max_force"));
}

TEST_CASE("a scene's devices are refused with the JSON path when malformed", "[rig][scene][errors]") {
  json both = two_device_doc();
  both["device"] = {{"plugin", "simulated"}};
  CHECK(scene_error(both) == "rig.json: devices: a scene has either one \"device\" or a list of \"devices\", not both");

  json empty = two_device_doc();
  empty["devices"] = json::array();
  CHECK_THAT(scene_error(empty), Catch::StartsWith("rig.json: devices: expected a non-empty array of devices"));

  json twice = two_device_doc();
  twice["devices"][1]["name"] = "a";
  CHECK(scene_error(twice) == "rig.json: devices.1.name: duplicate device name \"a\"");

  json unnamed = two_device_doc();
  unnamed["devices"][0].erase("name");
  CHECK(scene_error(unnamed) == "rig.json: devices.0.name: required key is missing (a name for the device, e.g. \"left\")");

  json dotted = two_device_doc();
  dotted["devices"][0]["name"] = "left.hand";
  CHECK_THAT(scene_error(dotted), Catch::StartsWith("rig.json: devices.0.name: expected a name of letters, digits"));

  json no_plugin = two_device_doc();
  no_plugin["devices"][1]["device"].erase("plugin");
  CHECK_THAT(scene_error(no_plugin), Catch::StartsWith("rig.json: devices.1.device.plugin: required key is missing"));

  json no_stabilizer = two_device_doc();
  no_stabilizer.erase("stabilizer");
  CHECK_THAT(scene_error(no_stabilizer), Catch::StartsWith("rig.json: devices.0.stabilizer: required section is missing"));

  json unknown = two_device_doc();
  unknown["devices"][0]["stabiliser"] = {{"plugin", "none"}};
  CHECK_THAT(scene_error(unknown), Catch::StartsWith("rig.json: devices.0.stabiliser: unknown key for a device of the scene"));
}

TEST_CASE("an Engine is built for one device of a scene, and a rig for all", "[rig][errors]") {
  const Scene scene = two_hands();
  CHECK_THROWS_WITH(haptic::build_engine(scene, haptic::test::registry(), 2),
                    Catch::EndsWith("devices: no device 2 (the scene has 2)"));
  CHECK(haptic::build_engine(scene, haptic::test::registry(), 1)->device().info().model ==
        build_rig(scene, haptic::test::registry())->engine(1).device().info().model);
  CHECK_THROWS_WITH(scene.for_device(2), Catch::EndsWith("devices: no device 2 (the scene has 2)"));

  auto rig = build_rig(scene, haptic::test::registry());
  haptic::Simulator sim(*rig);
  CHECK_THROWS_WITH(sim.channel(), "servo loop: a ServoChannel drives one engine; this rig has 2 devices");
}
