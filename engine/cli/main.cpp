// `haptic`: the command line over the engine library.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <sstream>

#include "command.hpp"
#include "haptic/hints.hpp"
#include "haptic/errors.hpp"
#include "haptic/override_keys.hpp"
#include "haptic/units.hpp"

namespace haptic::cli {

std::vector<std::pair<std::string, CommandSetup>>& command_setups() {
  static std::vector<std::pair<std::string, CommandSetup>> setups;
  return setups;
}

void add_scene_options(CLI::App& command, SceneOptions& options) {
  command.add_option("scene", options.scene, "Scene file (JSON)")->required();
  command.add_option("--set", options.overrides,
                     "Override a scene value: PATH=VALUE, e.g. --set stabilizer.kv=\"0.8 N/mm\"")
      ->type_name("PATH=VALUE");
  command.add_option("--plugin-path", options.plugin_paths, "Extra plugin directory")
      ->type_name("DIR");
  command.add_option("--operator-sample", options.operator_sample,
                     "Use hand K of the scene's operator population (bench --operators; 0 = the scene's own)")
      ->type_name("K")
      ->check(CLI::NonNegativeNumber);
}

PluginRegistry& registry(const SceneOptions& options) {
  // One registry for the process: plugins stay loaded until exit.
  static PluginRegistry* instance = new PluginRegistry();
  for (const auto& dir : options.plugin_paths) instance->add_search_dir(dir);
  return *instance;
}

Scene load(const SceneOptions& options) {
  Scene scene = with_operator_sample(load_scene(options.scene, options.overrides), options.operator_sample);
  PluginRegistry& reg = registry(options);
  for (const auto& dir : scene.plugin_paths) reg.add_search_dir(dir);
  check_override_units(scene, options.overrides, reg);
  return scene;
}

bench::BenchScene load_bench(const SceneOptions& options, PluginRegistry& registry) {
  bench::BenchScene b = bench::load_bench_scene(options.scene, options.overrides);
  if (b.scene.devices.size() > 1)
    throw Error(options.scene + ": this command drives one device and the scene has " +
                std::to_string(b.scene.devices.size()) + "; `haptic run` and `haptic bench` take scenes with several");
  for (const auto& dir : b.scene.plugin_paths) registry.add_search_dir(dir);
  check_override_units(b.scene, options.overrides, registry);
  return b;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    if (first != std::string::npos) out.push_back(item.substr(first, last - first + 1));
  }
  return out;
}

double quantity_option(const std::string& text, const char* si_unit, const std::string& option) {
  return command_line_quantity(text, si_unit, option + " \"" + text + "\"", option + " ");
}

const std::string& choice_option(const std::string& value, const std::vector<std::string>& choices,
                                 const std::string& option) {
  for (const auto& c : choices)
    if (c == value) return value;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw Error(option + " \"" + value + "\": expected one of " + list + did_you_mean(value, choices));
}

void exit_with(int code) { throw CLI::RuntimeError(code); }

}  // namespace haptic::cli

int main(int argc, char** argv) {
  CLI::App app{"haptic: a plugin-based haptic rendering engine (SFA, extended SFA, virtual "
               "coupling, TDPA, energy bounding, ...)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "haptic 0.1.0");
  auto& setups = haptic::cli::command_setups();
  std::sort(setups.begin(), setups.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [name, setup] : setups) setup(app);
  // A misspelt command gets a hint, not CLI11's "not expected".
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      std::fprintf(stderr, "haptic: error: unknown command \"%s\"%s (commands: %s)\n", argv[1],
                   haptic::did_you_mean(argv[1], names).c_str(), list.c_str());
      return 1;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const haptic::Error& e) {
    std::fprintf(stderr, "haptic: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptic: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
