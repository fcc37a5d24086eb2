// The scene loader: JSON scenes to haptic::Scene, the device profile merge,
// --set overrides, and the exact error a user sees for each kind of mistake.
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "haptic/errors.hpp"
#include "haptic/scene.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using haptic::SceneError;
using haptic::ShapeType;
using nlohmann::json;

fs::path fixtures() { return haptic::test::source_dir() / "tests" / "fixtures" / "scenes" / "loader"; }
fs::path profiles() { return haptic::test::source_dir() / "tests" / "fixtures" / "devices"; }
// parse_scene takes the file for messages and relative paths; it need not exist.
std::string inline_file() { return (fixtures() / "inline.json").string(); }

// A small valid scene that the table below breaks one piece at a time.
json base_scene() {
  return json::parse(R"({
    "name": "base", "duration": "1 s",
    "device": {"plugin": "simulated", "max_force": "8 N"},
    "collision": {"plugin": "bullet"},
    "stabilizer": {"plugin": "none"},
    "objects": [{"name": "floor", "shape": "plane", "normal": [0, 1, 0],
                 "material": {"stiffness": "1 N/mm"}}]
  })");
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// {F} = the scene file, {D} = its folder, {P} = the fixture profiles' folder.
std::string expand(const std::string& s) {
  return replace_all(replace_all(replace_all(s, "{F}", inline_file()), "{D}", fixtures().string()),
                     "{P}", profiles().string());
}

template <class F>
std::string scene_error(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  FAIL("no SceneError was thrown");
  return {};
}

struct BadScene {
  const char* what;
  const char* patch;  // RFC 7396 merge patch on base_scene(); null removes a key
  std::vector<std::string> overrides;
  const char* expected;
};

const BadScene kBadScenes[] = {
    {"unknown top-level key", R"({"devise": {}})", {},
     "{F}: devise: unknown key for a scene (top level); did you mean \"device\"? (known keys: name, "
     "description, duration, seed, plugin_paths, device, devices, collision, stabilizer, objects, operator)"},
    {"unknown object key", R"({"objects": [{"shape": "plane", "radius": 1, "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.radius: unknown key for a plane object (known keys: name, shape, position, "
     "rotation, material, normal)"},
    {"wrong unit", R"({"objects": [{"shape": "plane", "material": {"stiffness": "5 mm"}}]})", {},
     "{F}: objects.0.material.stiffness: expected a stiffness (N/m), found \"5 mm\" (a length (m))"},
    {"negative radius", R"({"objects": [{"shape": "sphere", "radius": "-1 cm", "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.radius: expected a length (m) > 0, found \"-1 cm\""},
    {"negative stiffness", R"({"objects": [{"shape": "plane", "material": {"stiffness": "-5 N/mm"}}]})", {},
     "{F}: objects.0.material.stiffness: expected a stiffness (N/m) >= 0, found \"-5 N/mm\""},
    {"negative friction", R"({"objects": [{"shape": "plane", "material": {"stiffness": 1, "friction": -0.5}}]})", {},
     "{F}: objects.0.material.friction: expected a dimensionless number >= 0, found -0.5"},
    {"missing profile file", R"({"device": {"profile": "nowhere/none.json"}})", {},
     "{F}: device.profile: cannot find device profile \"nowhere/none.json\" (looked for: "
     "{D}/nowhere/none.json)"},
    {"profile with a syntax error", R"({"device": {"profile": "loader_broken"}})", {},
     "{P}/loader_broken.json:3:13: syntax error: while parsing object - unexpected string literal; "
     "expected '}'"},
    {"profile that names a plugin", R"({"device": {"profile": "loader_with_plugin"}})", {},
     "{P}/loader_with_plugin.json: plugin: not allowed in a device profile (the scene's device "
     "section chooses the plugin and the profile)"},
    {"profile that is not an object", R"({"device": {"profile": "loader_array"}})", {},
     "{P}/loader_array.json: expected a JSON object of device keys, found an array "
     "[\"not\",\"an\",\"object\"]"},
    {"unknown shape", R"({"objects": [{"shape": "cube", "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.shape: expected one of plane, box, sphere, cylinder, capsule, convex_hull, "
     "mesh, found \"cube\""},
    {"missing plugin key", R"({"stabilizer": {"plugin": null, "kv": 1}})", {},
     "{F}: stabilizer.plugin: required key is missing (the name of the stabilizer plugin; `haptic "
     "plugins` lists them)"},
    {"missing section", R"({"collision": null})", {},
     "{F}: collision: required section is missing (an object such as {\"plugin\": \"bullet\"})"},
    {"section of the wrong type", R"({"device": "simulated"})", {},
     "{F}: device: expected an object such as {\"plugin\": \"simulated\"}, found \"simulated\""},
    {"wrong type for a quantity", R"({"duration": true})", {},
     "{F}: duration: expected a time (s) as a number in SI or a string with a unit such as \"2 s\", "
     "found true"},
    {"zero duration", R"({"duration": "0 s"})", {}, "{F}: duration: expected a time (s) > 0, found \"0 s\""},
    {"negative seed", R"({"seed": -1})", {}, "{F}: seed: expected an integer >= 0, found -1"},
    {"fractional seed", R"({"seed": 1.5})", {}, "{F}: seed: expected an integer >= 0, found 1.5"},
    {"name not a string", R"({"name": 5})", {}, "{F}: name: expected a string, found 5"},
    {"bad override path", "{}", {"objects.3.material.stiffness=5"},
     "{F}: --set objects.3.material.stiffness: objects.3 does not exist (objects has 1 element)"},
    {"override through a missing key", "{}", {"devce.damping=1"},
     "{F}: --set devce.damping: devce does not exist (keys of the document: collision, device, "
     "duration, name, objects, stabilizer)"},
    {"override through a value", "{}", {"device.plugin.x=1"},
     "{F}: --set device.plugin.x: device.plugin is \"simulated\", not an object or an array"},
    {"override with a bad index", "{}", {"objects.first.shape=box"},
     "{F}: --set objects.first.shape: objects is an array; expected an element index, found \"first\""},
    {"override without '='", "{}", {"device.damping"},
     "{F}: --set \"device.damping\": expected PATH=VALUE, e.g. stabilizer.plugin=sfa or "
     "stabilizer.kv=\"0.8 N/mm\""},
    {"override adds an unknown key", "{}", {"objects.0.colour=red"},
     "{F}: objects.0.colour: unknown key for a plane object (known keys: name, shape, position, "
     "rotation, material, normal)"},
    {"override with a wrong unit", "{}", {"objects.0.material.stiffness=5 N"},
     "{F}: objects.0.material.stiffness: expected a stiffness (N/m), found \"5 N\" (a force (N))"},
    {"missing mesh file", R"({"objects": [{"shape": "mesh", "file": "meshes/none.obj", "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.file: cannot find mesh file \"meshes/none.obj\" (looked for {D}/meshes/none.obj)"},
    {"mesh of an unknown format", R"({"objects": [{"shape": "mesh", "file": "meshes/tetra.ply", "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.file: expected an OBJ or STL file (.obj, .stl), found \"meshes/tetra.ply\""},
    {"mesh scale that is a force", R"({"objects": [{"shape": "mesh", "file": "meshes/tetra.obj", "scale": "2 N", "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.scale: expected a scale > 0 (a number, or the length of one file unit such as "
     "\"1 mm\"), found \"2 N\""},
    {"negative mesh scale", R"({"objects": [{"shape": "mesh", "file": "meshes/tetra.obj", "scale": -1, "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.scale: expected a scale > 0 (a number, or the length of one file unit such as "
     "\"1 mm\"), found -1"},
    {"zero normal", R"({"objects": [{"shape": "plane", "normal": [0, 0, 0], "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.normal: expected a non-zero direction, found an array [0,0,0]"},
    {"box size with two values", R"({"objects": [{"shape": "box", "size": [0.1, 0.2], "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.size: expected an array of 3 lengths (m), found an array [0.1,0.2]"},
    {"box with a zero side", R"({"objects": [{"shape": "box", "size": [0.1, 0, 0.1], "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.size.1: expected a length (m) > 0, found 0"},
    {"infinite position", R"({"objects": [{"shape": "plane", "position": [0, "inf", 0], "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.position.1: expected a finite length (m), found \"inf\""},
    {"angle as a length", R"({"objects": [{"shape": "sphere", "radius": "5 deg", "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.radius: expected a length (m), found \"5 deg\" (a dimensionless number)"},
    {"rotation about a zero axis", R"({"objects": [{"shape": "plane", "rotation": {"axis": [0, 0, 0], "angle": 1}, "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.rotation.axis: expected a non-zero direction, found an array [0,0,0]"},
    {"rotation angle in mm", R"({"objects": [{"shape": "plane", "rotation": {"axis": [0, 0, 1], "angle": "90 mm"}, "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.rotation.angle: expected a dimensionless number, found \"90 mm\" (a length (m))"},
    {"missing material", R"({"objects": [{"shape": "plane"}]})", {},
     "{F}: objects.0.material: required key is missing (an object with stiffness, damping, friction)"},
    {"misspelt material key", R"({"objects": [{"shape": "plane", "material": {"stifness": 1}}]})", {},
     "{F}: objects.0.material.stifness: unknown key for a material; did you mean \"stiffness\"? "
     "(known keys: stiffness, damping, friction)"},
    {"missing radius", R"({"objects": [{"shape": "capsule", "length": 0.01, "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.radius: required key is missing (a length)"},
    {"convex hull with 3 points", R"({"objects": [{"shape": "convex_hull", "points": [[0,0,0],[1,0,0],[0,1,0]], "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.points: expected an array of at least 4 points (each 3 lengths), found an "
     "array [[0,0,0],[1,0,0],[0,1,0]]"},
    {"flat convex hull", R"({"objects": [{"shape": "convex_hull", "points": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]], "material": {"stiffness": 1}}]})", {},
     "{F}: objects.0.points: the points lie on a plane, a line or a point; a convex hull needs volume"},
    {"duplicate object names", R"({"objects": [{"name": "a", "shape": "plane", "material": {"stiffness": 1}}, {"name": "a", "shape": "plane", "material": {"stiffness": 1}}]})", {},
     "{F}: objects.1.name: duplicate object name \"a\" (also objects.0)"},
    {"objects not an array", R"({"objects": {"shape": "plane"}})", {},
     "{F}: objects: expected an array of objects, found an object {\"shape\":\"plane\"}"},
    {"operator not an object", R"({"operator": "hand"})", {},
     "{F}: operator: expected an object such as {\"type\": \"hand\"}, found \"hand\""},
    {"bad unit symbol", R"({"objects": [{"shape": "plane", "material": {"stiffness": "5 N/furlong"}}]})", {},
     "{F}: objects.0.material.stiffness: cannot read the unit of \"5 N/furlong\": unknown unit \"furlong\""},
};

}  // namespace

TEST_CASE("every bad scene gets its exact message", "[scene][errors]") {
  for (const auto& bad : kBadScenes) {
    SECTION(bad.what) {
      json document = base_scene();
      document.merge_patch(json::parse(bad.patch));
      const std::string message =
          scene_error([&] { haptic::parse_scene(document, inline_file(), bad.overrides); });
      REQUIRE(message == expand(bad.expected));
    }
  }
}

TEST_CASE("a syntax error names the file, line and column", "[scene][errors]") {
  const fs::path file = fixtures() / "syntax_error.json";
  REQUIRE(scene_error([&] { haptic::load_scene(file); }) ==
          file.string() + ":5:1: syntax error: while parsing object key - unexpected '}'; "
                          "expected string literal");
}

// Found by the scene fuzzer (tests/fuzz/regressions/scene): the JSON parser
// refuses such a number with an exception that is not a parse error.
TEST_CASE("a number beyond a double is refused with the file and line", "[scene][errors]") {
  const fs::path file = fixtures() / "number_overflow.json";
  REQUIRE(scene_error([&] { haptic::load_scene(file); }) ==
          file.string() + ":3: the number 1e999 is too large for a double (at most about 1.8e308)");
}

TEST_CASE("a key written twice is refused with its JSON path", "[scene][errors]") {
  const fs::path file = fixtures() / "duplicate_key.json";
  REQUIRE(scene_error([&] { haptic::load_scene(file); }) ==
          file.string() + ": objects.1.material.stiffness: duplicate key (JSON would keep only the "
                          "last value)");
}

TEST_CASE("a missing scene file is named with the system's reason", "[scene][errors]") {
  const fs::path file = fixtures() / "no_such_scene.json";
  REQUIRE(scene_error([&] { haptic::load_scene(file); }) ==
          file.string() + ": cannot open scene file (No such file or directory)");
  REQUIRE(scene_error([&] { haptic::load_scene(fixtures()); }) ==
          fixtures().string() + ": cannot open scene file (Is a directory)");
}

TEST_CASE("a profile searched by name lists every place it looked", "[scene][errors]") {
  json document = base_scene();
  document["device"]["profile"] = "loader_no_such_device";
  const std::string message = scene_error([&] { haptic::parse_scene(document, inline_file()); });
  const std::string file = "loader_no_such_device.json";
  CHECK_THAT(message, Catch::StartsWith(inline_file() +
                                        ": device.profile: cannot find device profile "
                                        "\"loader_no_such_device\" (looked for: " +
                                        (fixtures() / "devices" / file).string() + ", "));
  CHECK_THAT(message, Catch::Contains((profiles() / file).string()));
  CHECK_THAT(message, Catch::Contains((haptic::test::source_dir() / "devices" / file).string()));
  CHECK_THAT(message, Catch::EndsWith(".json; $HAPTIC_DEVICE_PATH adds folders)"));
}

TEST_CASE("a complete scene resolves to SI", "[scene]") {
  const fs::path file = fixtures() / "complete.json";
  const haptic::Scene scene = haptic::load_scene(file);
  CHECK(scene.file == file);
  CHECK(scene.directory() == fixtures());
  CHECK(scene.name == "complete");
  CHECK(scene.description == "every shape, a profile, plugin paths and an operator");
  CHECK(scene.duration_s == Approx(1.5));
  CHECK(scene.seed == 7);
  REQUIRE(scene.plugin_paths.size() == 2);
  CHECK(scene.plugin_paths[0] == fixtures() / "plugins");
  CHECK(scene.plugin_paths[1] == fs::path("/opt/haptic/plugins"));

  CHECK(scene.collision.plugin == "bullet");
  CHECK(scene.collision.config == json{{"margin", "0.1 mm"}});  // plugin keys stay as written
  CHECK(scene.collision.where == file.string() + ": collision");
  CHECK(scene.devices[0].stabilizer.plugin == "sfa");
  CHECK(scene.devices[0].stabilizer.config == json{{"kv", "0.8 N/mm"}});
  CHECK(scene.devices[0].operator_spec["type"] == "constant_push");

  REQUIRE(scene.objects.size() == 8);
  const auto& floor = scene.objects[0];
  CHECK(floor.name == "floor");
  CHECK(floor.shape == ShapeType::plane);
  CHECK(floor.normal.isApprox(Eigen::Vector3d::UnitY()));  // [0, 2, 0] normalized
  CHECK(floor.material.stiffness_N_per_m == Approx(5000.0));
  CHECK(floor.material.damping_N_s_per_m == Approx(1.0));
  CHECK(floor.material.friction == Approx(0.3));

  const auto& box = scene.objects[1];
  CHECK(box.name == "object1");  // default name: its index
  CHECK(box.shape == ShapeType::box);
  CHECK(box.position_m.isApprox(Eigen::Vector3d(0.01, 0.02, 0.0)));
  CHECK(box.half_extents_m.isApprox(Eigen::Vector3d(0.01, 0.02, 0.03)));
  CHECK(box.material.stiffness_N_per_m == 800.0);
  CHECK(box.material.damping_N_s_per_m == 0.0);  // defaults
  CHECK(box.material.friction == 0.0);
  // 90 degrees about z takes x to y.
  CHECK((box.orientation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  CHECK(box.orientation.angularDistance(Eigen::Quaterniond::Identity()) ==
        Approx(std::numbers::pi / 2));

  CHECK(scene.objects[2].shape == ShapeType::sphere);
  CHECK(scene.objects[2].radius_m == Approx(0.01));
  CHECK(scene.objects[2].orientation.isApprox(Eigen::Quaterniond::Identity()));
  CHECK(scene.objects[3].shape == ShapeType::cylinder);
  CHECK(std::isinf(scene.objects[3].length_m));  // unbounded by default
  CHECK(scene.objects[4].length_m == Approx(0.03));
  CHECK(scene.objects[5].shape == ShapeType::capsule);
  CHECK(scene.objects[5].radius_m == Approx(0.004));
  CHECK(scene.objects[5].length_m == Approx(0.02));
  const auto& hull = scene.objects[6];
  CHECK(hull.shape == ShapeType::convex_hull);
  REQUIRE(hull.points_m.size() == 4);
  CHECK(hull.points_m[3].isApprox(Eigen::Vector3d(0, 0, 0.01)));
  const auto& mesh = scene.objects[7];
  CHECK(mesh.shape == ShapeType::mesh);
  CHECK(mesh.mesh_file == fixtures() / "meshes" / "tetra.obj");
  CHECK(mesh.mesh_scale == Approx(0.001));
}

TEST_CASE("the device profile merges under the scene's device section", "[scene][profile]") {
  const fs::path file = fixtures() / "complete.json";
  const haptic::Scene scene = haptic::load_scene(file);
  CHECK(scene.devices[0].device.plugin == "simulated");
  CHECK(scene.devices[0].device.where == file.string() + ": device");
  // Profile keys come in, the scene's damping wins, "profile" and the
  // documentation keys of both stay out of the plugin's configuration.
  CHECK(scene.devices[0].device.config == json{{"model", "loader test device"},
                                    {"rate", "1 kHz"},
                                    {"damping", "0.5 N*s/m"},
                                    {"max_force", "8 N"},
                                    {"encoder_resolution", "0.03 mm"}});
  // The resolved document keeps everything, for the record.
  const json& device = scene.resolved["device"];
  CHECK(device["profile"] == "loader_device");
  CHECK(device["sources"] == json{"none: invented numbers"});
  CHECK(device["notes"] == "not passed to the plugin");
  CHECK(scene.resolved["objects"].size() == 8);
}

TEST_CASE("find_device_profile searches $HAPTIC_DEVICE_PATH first", "[scene][profile]") {
  CHECK(haptic::find_device_profile("loader_device", fixtures()) == profiles() / "loader_device.json");
  CHECK(haptic::find_device_profile("../../devices/loader_device.json", fixtures()) ==
        profiles() / "loader_device.json");
  const fs::path env = profiles() / "loader_env";
  ::setenv("HAPTIC_DEVICE_PATH", ("/nonexistent:" + env.string()).c_str(), 1);
  const fs::path found = haptic::find_device_profile("loader_device", fixtures());
  json document = base_scene();
  document["device"]["profile"] = "loader_device";
  const haptic::Scene scene = haptic::parse_scene(document, inline_file());
  ::unsetenv("HAPTIC_DEVICE_PATH");
  CHECK(found == env / "loader_device.json");
  CHECK(scene.devices[0].device.config["model"] == "from HAPTIC_DEVICE_PATH");
  CHECK(scene.devices[0].device.config["max_force"] == "8 N");  // the scene's own value still wins
  CHECK_THROWS_AS(haptic::find_device_profile("loader_no_such_device", fixtures()), SceneError);
}

TEST_CASE("defaults: duration, seed, name, no operator", "[scene]") {
  json document = base_scene();
  document.erase("duration");
  document.erase("name");
  const haptic::Scene scene = haptic::parse_scene(document, inline_file());
  CHECK(scene.duration_s == 10.0);
  CHECK(scene.seed == 1);
  CHECK(scene.name == "inline");  // the file's stem
  CHECK(scene.devices[0].operator_spec.is_null());
  CHECK(scene.plugin_paths.empty());
  CHECK(scene.objects[0].position_m == Eigen::Vector3d::Zero());

  document["seed"] = 7;  // a signed integer, as C++ code builds it
  CHECK(haptic::parse_scene(document, inline_file()).seed == 7);
}

TEST_CASE("mesh scale takes a number or the length of one file unit", "[scene]") {
  json document = base_scene();
  document["objects"][0] = json::parse(
      R"({"shape": "mesh", "file": "meshes/tetra.obj", "material": {"stiffness": 1}})");
  for (const auto& [scale, expected] : {std::pair{json(0.5), 0.5}, std::pair{json("1 mm"), 0.001},
                                        std::pair{json("2 cm"), 0.02}, std::pair{json("50 %"), 0.5}}) {
    document["objects"][0]["scale"] = scale;
    CHECK(haptic::parse_scene(document, inline_file()).objects[0].mesh_scale == Approx(expected));
  }
}

TEST_CASE("an override of device.profile to null drops the profile", "[scene][override]") {
  const std::vector<std::string> overrides{"device.profile=null"};
  const haptic::Scene scene = haptic::load_scene(fixtures() / "complete.json", overrides);
  CHECK_FALSE(scene.devices[0].device.config.contains("model"));
  CHECK(scene.devices[0].device.config == json{{"damping", "0.5 N*s/m"}});
}

TEST_CASE("overrides set numbers, unit strings and array elements", "[scene][override]") {
  json document = base_scene();
  document["device"]["profile"] = "loader_device";
  const std::vector<std::string> overrides{
      "device.damping=1.0",                        // a number beats the profile's "2 N*s/m"
      "stabilizer.kv=0.8 N/mm",                    // not JSON: kept as a string
      "objects.0.material.stiffness=\"5 N/mm\"",   // JSON string
      "objects.0.normal=[1, 0, 0]",                // JSON array
      "duration=2.5",
      "seed=42",
      "device.model=x=y",                          // only the first '=' separates
  };
  const haptic::Scene scene = haptic::parse_scene(document, inline_file(), overrides);
  CHECK(scene.devices[0].device.config["damping"] == 1.0);
  CHECK(scene.devices[0].device.config["max_force"] == "8 N");
  CHECK(scene.devices[0].device.config["model"] == "x=y");
  CHECK(scene.devices[0].stabilizer.config["kv"] == "0.8 N/mm");
  CHECK(scene.objects[0].material.stiffness_N_per_m == Approx(5000.0));
  CHECK(scene.objects[0].normal.isApprox(Eigen::Vector3d::UnitX()));
  CHECK(scene.duration_s == 2.5);
  CHECK(scene.seed == 42);
  CHECK(scene.resolved["device"]["damping"] == 1.0);
  CHECK(scene.resolved["objects"][0]["material"]["stiffness"] == "5 N/mm");
}

TEST_CASE("an override of device.profile picks the profile before the merge", "[scene][override]") {
  json document = base_scene();
  const std::string profile = (profiles() / "loader_device.json").string();
  const std::vector<std::string> overrides{"device.damping=3", "device.profile=" + profile};
  const haptic::Scene scene = haptic::parse_scene(document, inline_file(), overrides);
  CHECK(scene.devices[0].device.config["model"] == "loader test device");
  CHECK(scene.devices[0].device.config["damping"] == 3);
}

TEST_CASE("apply_override edits a document in place", "[scene][override]") {
  json document = json::parse(R"({"a": {"b": [1, {"c": 2}]}})");
  haptic::apply_override(document, "a.b.1.c=true", "f.json");
  haptic::apply_override(document, "a.b.0=null", "f.json");
  haptic::apply_override(document, "a.new={\"k\": 1}", "f.json");
  haptic::apply_override(document, "a.empty=", "f.json");
  CHECK(document == json::parse(R"({"a": {"b": [null, {"c": true}], "new": {"k": 1}, "empty": ""}})"));
  CHECK(scene_error([&] { haptic::apply_override(document, "a.b.2=1", "f.json"); }) ==
        "f.json: --set a.b.2: a.b.2 does not exist (a.b has 2 elements)");
  CHECK(scene_error([&] { haptic::apply_override(document, "a..b=1", "f.json"); }) ==
        "f.json: --set a..b: empty component in the path");
  CHECK(scene_error([&] { haptic::apply_override(document, "=1", "f.json"); }) ==
        "f.json: --set \"=1\": expected PATH=VALUE, e.g. stabilizer.plugin=sfa or stabilizer.kv=\"0.8 N/mm\"");
}

TEST_CASE("the shipped flat-wall scene parses", "[scene]") {
  // With a fixture profile, so this does not depend on devices/ being written.
  const std::vector<std::string> overrides{"device.profile=" + (profiles() / "loader_device.json").string()};
  const haptic::Scene scene = haptic::load_scene(haptic::test::scene_path("flat_wall.json"), overrides);
  CHECK(scene.name == "flat_wall");
  REQUIRE(!scene.objects.empty());
  CHECK(scene.objects[0].shape == ShapeType::plane);
  CHECK(scene.objects[0].material.stiffness_N_per_m > 0.0);
}
