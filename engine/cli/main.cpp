// `haptic`: the command line over the engine library.
#include <cstdio>
#include <exception>
#include <sstream>

#include "command.hpp"
#include "haptic/errors.hpp"

namespace haptic::cli {

std::vector<CommandSetup>& command_setups() {
  static std::vector<CommandSetup> setups;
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

Scene load(const SceneOptions& options) {
  return with_operator_sample(load_scene(options.scene, options.overrides), options.operator_sample);
}

PluginRegistry& registry(const SceneOptions& options) {
  // One registry for the process: plugins stay loaded until exit.
  static PluginRegistry* instance = new PluginRegistry();
  for (const auto& dir : options.plugin_paths) instance->add_search_dir(dir);
  return *instance;
}

bench::BenchScene load_bench(const SceneOptions& options, PluginRegistry& registry) {
  bench::BenchScene b = bench::load_bench_scene(options.scene, options.overrides);
  if (b.scene.devices.size() > 1)
    throw Error(options.scene + ": this command drives one device and the scene has " +
                std::to_string(b.scene.devices.size()) + "; `haptic run` and `haptic bench` take scenes with several");
  for (const auto& dir : b.scene.plugin_paths) registry.add_search_dir(dir);
  return b;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

void exit_with(int code) { throw CLI::RuntimeError(code); }

}  // namespace haptic::cli

int main(int argc, char** argv) {
  CLI::App app{"haptic: a plugin-based haptic rendering engine (SFA, extended SFA, virtual "
               "coupling, TDPA, energy bounding, ...)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "haptic 0.1.0");
  for (auto setup : haptic::cli::command_setups()) setup(app);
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
