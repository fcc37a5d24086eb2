// haptic claims: the paper's claims as the benchmark reads them.
//   haptic claims definitions      the definition of every kind of claim (docs/claims.md)
//   haptic claims search SCENE...  where each claim holds over the operator's parameters
#include <cstdio>
#include <fstream>
#include <thread>

#include "command.hpp"
#include "haptic/bench/runner/claim_search.hpp"
#include "haptic/bench/verdicts/claim_definitions.hpp"
#include "haptic/errors.hpp"
#include "haptic/override_keys.hpp"

namespace haptic::cli::claims_command {
namespace {

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("claims", "The seed paper's claims: their definitions, and where they hold");
  cmd->require_subcommand(1);
  auto* definitions = cmd->add_subcommand(
      "definitions", "Print every kind of claim: the seed's words, the measure that reads them, why (markdown)");
  definitions->callback([] { std::fputs(bench::claim_definitions_markdown().c_str(), stdout); });

  struct Options {
    std::vector<std::string> scenes, overrides, plugin_paths;
    int points = 0, jobs = 0;
    std::string json, maps, favourable;
    bool no_progress = false;
  };
  auto o = std::make_shared<Options>();
  auto* search = cmd->add_subcommand(
      "search", "Where each claim holds: its scene's claims over the operator parameters of its \"_search\" section");
  search->add_option("scenes", o->scenes, "Scene files with \"_claims\" and \"_search\"")->required();
  search->add_option("--points", o->points, "Hands to try (default: the scene's _search.points)");
  search->add_option("--set", o->overrides, "Override a scene value: PATH=VALUE")->type_name("PATH=VALUE");
  search->add_option("--plugin-path", o->plugin_paths, "Extra plugin directory")->type_name("DIR");
  search->add_option("--jobs,-j", o->jobs, "Parallel points (default: the number of cores)");
  search->add_option("--json", o->json, "Write every claim's region (SI) to this file")->type_name("FILE");
  search->add_option("--maps", o->maps, "Draw a map per claim over its two strongest parameters (PNG)")
      ->type_name("DIR");
  search->add_option("--favourable", o->favourable,
                     "Write a scene of each claim's most favourable hand into this directory")
      ->type_name("DIR");
  search->add_flag("--no-progress", o->no_progress, "No progress bar");
  search->callback([o] {
    prepare_output_file(o->json, "--json");
    prepare_output_dir(o->maps, "--maps");
    prepare_output_dir(o->favourable, "--favourable");
    SceneOptions so;
    so.plugin_paths = o->plugin_paths;
    PluginRegistry& reg = registry(so);
    bench::SearchOptions options;
    options.points = o->points;
    options.jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    options.progress = !o->no_progress;
    options.overrides = o->overrides;
    nlohmann::json all = nlohmann::json::object();
    for (const auto& file : o->scenes) {
      const bench::BenchScene b = bench::load_bench_scene(file, o->overrides);
      for (const auto& dir : b.scene.plugin_paths) reg.add_search_dir(dir);
      check_override_units(b.scene, o->overrides, reg);
      const bench::SearchSpace space = bench::search_space(b);
      const auto regions = bench::search_claims(b, file, reg, options);
      std::printf("%s: %zu claims over %zu hands\n", b.scene.name.c_str(), regions.size(), regions.empty() ? 0 : regions[0].points);
      for (const auto& r : regions)
        std::printf("  %s [%s at the scene's hand]\n    %s\n", r.claim.label.c_str(),
                    !r.claim.found ? "not run" : r.claim.agrees ? "agrees" : "NO",
                    bench::region_text(r, space).c_str());
      all[b.scene.name] = bench::regions_json(regions, space);
      if (!o->maps.empty()) bench::draw_region_maps(regions, space, o->maps);
      if (!o->favourable.empty())
        for (const auto& f : bench::write_favourable_scenes(regions, b, file, space, o->favourable))
          std::printf("  favourable scene: %s\n", f.string().c_str());
    }
    if (!o->json.empty()) std::ofstream(o->json) << all.dump(2) << "\n";
  });
}

const CommandRegistration registration{"claims", &setup};

}  // namespace
}  // namespace haptic::cli::claims_command
