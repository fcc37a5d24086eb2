// validate_config (engine/src/config.cpp): the check every plugin section
// goes through before a plugin sees it.
#include <array>
#include <string>

#include <catch2/catch.hpp>

#include "haptic/config.hpp"
#include "haptic/errors.hpp"

namespace {

using haptic::ConfigKey;
using haptic::ConfigType;
using nlohmann::json;

constexpr std::array kKeys{
    ConfigKey{"kv", ConfigType::quantity, "N/m", "0.8 N/mm", "spring", 0.0, 1e6},
    ConfigKey{"rate", ConfigType::quantity, "Hz", "1 kHz", "servo rate", 1.0, 1e5},
    ConfigKey{"damping", ConfigType::quantity, "N*s/m", "auto", "auto = from the device", 0.0},
    ConfigKey{"offset", ConfigType::vector3, "m", "[\"0 mm\", \"5 mm\", \"0 mm\"]", "start"},
    ConfigKey{"window", ConfigType::integer, "", "4", "samples", 1, 64},
    ConfigKey{"verbose", ConfigType::boolean, "", "false", "log more"},
    ConfigKey{"mode", ConfigType::string, "", "literal", "update rule", -1e300, 1e300,
              "literal|every_sample"},
    ConfigKey{"label", ConfigType::string, "", "\"unnamed device\"", "for reports"},
    ConfigKey{"script", ConfigType::json, "", "[]", "free JSON"},
    ConfigKey{"max_force", ConfigType::quantity, "N", "", "peak force", 0.0, 1000.0},
};

haptic::Config validate(const json& section) {
  return haptic::validate_config(section, kKeys.data(), kKeys.size(), "s.json: stabilizer", "plugin \"test\"");
}

std::string scene_error(const json& section) {
  try {
    validate(section);
  } catch (const haptic::SceneError& e) {
    return e.what();
  }
  FAIL("no SceneError was thrown");
  return {};
}

}  // namespace

TEST_CASE("validate_config fills defaults and converts to SI", "[config]") {
  const haptic::Config c = validate({{"max_force", "8 N"}});
  CHECK(c.where() == "s.json: stabilizer");
  CHECK(c.number("kv") == Approx(800.0));
  CHECK(c.number("rate") == Approx(1000.0));
  CHECK(c.vector("offset").isApprox(Eigen::Vector3d(0, 0.005, 0)));
  CHECK(c.integer("window") == 4);
  CHECK(c.boolean("verbose") == false);
  CHECK(c.string("mode") == "literal");
  CHECK(c.string("label") == "unnamed device");  // JSON text default, without its quotes
  CHECK(c.raw("script") == json::array());
  CHECK(c.number("max_force") == 8.0);
}

TEST_CASE("validate_config takes given values and auto", "[config]") {
  const haptic::Config c = validate({{"max_force", 3}, {"kv", "2 N/mm"}, {"damping", "auto"},
                                     {"offset", {0, "1 cm", 0}}, {"mode", "every_sample"},
                                     {"description", "documentation keys pass"}});
  CHECK(c.number("kv") == Approx(2000.0));
  CHECK_FALSE(c.has("damping"));
  CHECK(c.number_or("damping", 1.5) == 1.5);
  CHECK(c.vector("offset").isApprox(Eigen::Vector3d(0, 0.01, 0)));
  CHECK(c.string("mode") == "every_sample");
  CHECK_FALSE(c.values().contains("description"));
  const haptic::Config given = validate({{"max_force", 3}, {"damping", "0.5 N*s/m"}});
  CHECK(given.has("damping"));
  CHECK(given.number_or("damping", 1.5) == 0.5);
  CHECK_THROWS_AS(c.number("damping"), haptic::Error);  // auto has no number
}

TEST_CASE("validate_config refuses bad sections with exact messages", "[config][errors]") {
  CHECK(scene_error({{"max_force", 1}, {"kvv", 1}}) ==
        "s.json: stabilizer.kvv: unknown key for plugin \"test\"; did you mean \"kv\"? (known keys: kv, rate, "
        "damping, offset, window, verbose, mode, label, script, max_force)");
  // Case and '-' for '_' are no spelling difference; a short name gets one edit at most.
  CHECK_THAT(scene_error({{"max_force", 1}, {"Max-Force", 1}}), Catch::Contains("did you mean \"max_force\"?"));
  CHECK_THAT(scene_error({{"max_force", 1}, {"xy", 1}}), !Catch::Contains("did you mean"));
  CHECK(scene_error(json::object()) ==
        "s.json: stabilizer.max_force: required key is missing (peak force)");
  CHECK(scene_error({{"max_force", 1}, {"rate", "0 Hz"}}) ==
        "s.json: stabilizer.rate: expected a frequency (Hz) between 1 Hz and 100000 Hz, found \"0 Hz\"");
  CHECK(scene_error({{"max_force", 1}, {"damping", -1}}) ==
        "s.json: stabilizer.damping: expected a damping (N*s/m) >= 0, found -1");
  CHECK(scene_error({{"max_force", 1}, {"window", 0}}) ==
        "s.json: stabilizer.window: expected an integer between 1 and 64, found 0");
  CHECK(scene_error({{"max_force", 1}, {"window", 2.5}}) ==
        "s.json: stabilizer.window: expected an integer between 1 and 64, found 2.5");
  CHECK(scene_error({{"max_force", 1}, {"mode", "sometimes"}}) ==
        "s.json: stabilizer.mode: expected one of literal, every_sample, found \"sometimes\"");
  CHECK(scene_error({{"max_force", 1}, {"mode", "every-sample"}}) ==
        "s.json: stabilizer.mode: expected one of literal, every_sample, found \"every-sample\"; did you mean "
        "\"every_sample\"?");
  CHECK(scene_error({{"max_force", 1}, {"verbose", "yes"}}) ==
        "s.json: stabilizer.verbose: expected true or false, found \"yes\"");
  CHECK(scene_error({{"max_force", 1}, {"kv", "5 mm"}}) ==
        "s.json: stabilizer.kv: expected a stiffness (N/m), found \"5 mm\" (a length (m))");
  CHECK(scene_error({{"max_force", 1}, {"offset", {0, 0}}}) ==
        "s.json: stabilizer.offset: expected an array of 3 lengths (m), found an array [0,0]");
  CHECK(scene_error({{"max_force", 1}, {"offset", {0, "1 N", 0}}}) ==
        "s.json: stabilizer.offset.1: expected a length (m), found \"1 N\" (a force (N))");
  // "auto" only where the key says the plugin derives a value.
  CHECK(scene_error({{"max_force", "auto"}}) ==
        "s.json: stabilizer.max_force: \"auto\" is not allowed for this key (it has no derived "
        "value; peak force)");
  CHECK(scene_error({{"max_force", 1}, {"mode", "auto"}}) ==
        "s.json: stabilizer.mode: expected one of literal, every_sample, found \"auto\"");
  CHECK(scene_error(json::array()) == "s.json: stabilizer: expected an object, found an array []");
}
