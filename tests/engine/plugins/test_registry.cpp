#include <cstdlib>
#include <filesystem>

#include <catch2/catch.hpp>

#include "haptic/errors.hpp"
#include "haptic/registry.hpp"
#include "test_paths.hpp"

namespace haptic::plugins::none {
const PluginDescriptor* descriptor();
}

namespace fs = std::filesystem;
using haptic::PluginKind;
using haptic::PluginRegistry;

namespace {
const fs::path kBad = HAPTIC_TEST_BAD_PLUGIN_DIR;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const haptic::Error& e) {
    return e.what();
  }
  return "(no error)";
}

PluginRegistry registry_with(const fs::path& dir) { return PluginRegistry({dir}); }
}  // namespace

TEST_CASE("registry loads the real plugin files of the build tree", "[registry]") {
  PluginRegistry r = registry_with(haptic::test::plugin_dir());
  r.scan();
  CHECK(r.refused().empty());
  for (const auto& [kind, name] : std::vector<std::pair<PluginKind, std::string>>{
           {PluginKind::device, "simulated"}, {PluginKind::collision, "bullet"},
           {PluginKind::stabilizer, "none"}}) {
    const auto& info = r.get(kind, name);
    CHECK(info.name == name);
    CHECK(info.kind == kind);
    CHECK(info.path.parent_path() == fs::absolute(haptic::test::plugin_dir()).lexically_normal());
    CHECK_FALSE(info.version.empty());
    CHECK_FALSE(info.description.empty());
  }
}

TEST_CASE("registry refuses a plugin built for another ABI version", "[registry]") {
  const fs::path file = kBad / "wrong_abi" / "libhaptic_test_wrong_abi.so";
  PluginRegistry r(std::vector<fs::path>{});
  CHECK(error_of([&] { r.load_file(file); }) ==
        file.string() + ": built for plugin ABI version " +
            std::to_string(haptic::kPluginAbiVersion + 1) + ", this engine has ABI version " +
            std::to_string(haptic::kPluginAbiVersion) + "; rebuild the plugin against this engine's headers");
  // A scan lists the file as refused and goes on.
  PluginRegistry scanning = registry_with(kBad / "wrong_abi");
  scanning.scan();
  REQUIRE(scanning.refused().size() == 1);
  CHECK(scanning.refused()[0].path == file);
  CHECK(scanning.plugins().empty());
}

TEST_CASE("registry refuses a library without a descriptor", "[registry]") {
  const fs::path file = kBad / "no_descriptor" / "libhaptic_test_no_descriptor.so";
  PluginRegistry r(std::vector<fs::path>{});
  CHECK(error_of([&] { r.load_file(file); }) ==
        file.string() +
            ": not a haptic plugin: it exports no haptic_plugin_descriptor (HAPTIC_EXPORT_PLUGIN missing?)");
}

TEST_CASE("registry refuses a file that is not a library", "[registry]") {
  const fs::path file = haptic::test::source_dir() / "README.md";
  PluginRegistry r(std::vector<fs::path>{});
  const std::string message = error_of([&] { r.load_file(file); });
  CHECK_THAT(message, Catch::StartsWith(file.string() + ": cannot load the library: "));
}

TEST_CASE("registry refuses a second plugin with the same name", "[registry]") {
  PluginRegistry r = registry_with(kBad / "duplicate");
  r.scan();
  const fs::path a = kBad / "duplicate" / "libhaptic_test_duplicate_a.so";
  const fs::path b = kBad / "duplicate" / "libhaptic_test_duplicate_b.so";
  CHECK(r.get(PluginKind::stabilizer, "twin").path == a);  // files load in name order
  REQUIRE(r.refused().size() == 1);
  CHECK(r.refused()[0].path == b);
  CHECK(r.refused()[0].reason == b.string() + ": a stabilizer plugin named \"twin\" is already loaded from " +
                                     a.string());
}

TEST_CASE("an unknown plugin name lists the plugins that were found", "[registry]") {
  PluginRegistry r = registry_with(kBad / "good");
  const std::string message = error_of([&] { r.get(PluginKind::stabilizer, "sfaa"); });
  CHECK_THAT(message, Catch::StartsWith("unknown stabilizer plugin \"sfaa\"; found: test_spring (searched:"));
  CHECK_THAT(message, Catch::Contains((kBad / "good").string()));
  CHECK_THAT(error_of([&] { r.get(PluginKind::device, "phantom2"); }),
             Catch::StartsWith("unknown device plugin \"phantom2\"; found no device plugins (searched:"));
}

TEST_CASE("a plugin is configured from a scene section with units", "[registry]") {
  PluginRegistry r = registry_with(kBad / "good");
  haptic::PluginSection section{"test_spring", {{"gain", "0.5 N/mm"}}, "scene.json: stabilizer"};
  auto stabilizer = r.create_stabilizer(section, {});
  haptic::DeviceState state;
  haptic::Contact contact;
  contact.depth_m = 0.002;
  contact.normal_world = Eigen::Vector3d::UnitY();
  haptic::TickInput in;
  in.device = &state;
  in.contacts = std::span<const haptic::Contact>(&contact, 1);
  CHECK(stabilizer->compute(in).y() == Approx(500.0 * 0.002));

  section.config = {{"gain", "5 mm"}};
  CHECK(error_of([&] { r.create_stabilizer(section, {}); }) ==
        "scene.json: stabilizer.gain: expected a stiffness (N/m), found \"5 mm\" (a length (m))");
  section.config = {{"gian", 3}};
  CHECK(error_of([&] { r.create_stabilizer(section, {}); }) ==
        "scene.json: stabilizer.gian: unknown key for plugin \"test_spring\"; did you mean \"gain\"? (known keys: gain)");
  section.plugin = "nope";
  CHECK_THAT(error_of([&] { r.create_stabilizer(section, {}); }),
             Catch::StartsWith("scene.json: stabilizer.plugin: unknown stabilizer plugin \"nope\"; found: test_spring"));
}

TEST_CASE("an application can register a statically linked plugin", "[registry]") {
  PluginRegistry r = registry_with(fs::path("/nonexistent"));
  r.register_static(&haptic::plugins::none::descriptor);
  r.register_static(&haptic::plugins::none::descriptor);  // the same plugin again: a no-op
  const auto& info = r.get(PluginKind::stabilizer, "none");
  CHECK(info.path.empty());
  CHECK(r.plugins().size() == 1);
  // The file of the same name is then a conflict, and says where the first came from.
  const fs::path file = haptic::test::plugin_dir() / "libhaptic_stabilizer_none.so";
  CHECK(error_of([&] { r.load_file(file); }) ==
        fs::absolute(file).lexically_normal().string() +
            ": a stabilizer plugin named \"none\" is already loaded from the application");
}

TEST_CASE("HAPTIC_PLUGIN_PATH directories come first on the search path", "[registry]") {
  setenv("HAPTIC_PLUGIN_PATH", "/opt/a:/opt/b", 1);
  const auto path = PluginRegistry::default_search_path();
  unsetenv("HAPTIC_PLUGIN_PATH");
  REQUIRE(path.size() == 3);
  CHECK(path[0] == "/opt/a");
  CHECK(path[1] == "/opt/b");
  CHECK(path[2].filename() == "plugins");
}
