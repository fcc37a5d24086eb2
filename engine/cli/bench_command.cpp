// haptic bench SCENE...: every stabilizer x stiffness x operator seed on the
// same device, operator and objects; a side-by-side table, a JSON report,
// per-tick CSV logs and gnuplot figures. `haptic bench merge` joins slices.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <optional>
#include <thread>

#include <sys/resource.h>

#include "command.hpp"
#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/verdicts/claims.hpp"
#include "haptic/bench/report/plots.hpp"
#include "haptic/bench/report/report.hpp"
#include "haptic/bench/report/report_table.hpp"
#include "haptic/bench/report/run_spool.hpp"
#include "haptic/bench/runner/cell_statistics.hpp"
#include "haptic/bench/runner/run_matrix.hpp"
#include "haptic/bench/runner/stabilizer_labels.hpp"
#include "haptic/bench/verdicts/verdict_validation.hpp"
#include "haptic/errors.hpp"
#include "haptic/override_keys.hpp"

namespace haptic::cli::bench_command {
namespace {

void write_json(const std::string& file, const nlohmann::json& report) {
  std::ofstream out(file);
  if (!out) throw Error("cannot write " + file);
  out << report.dump(2) << "\n";
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench", "Benchmark stabilizers side by side on scenes (stabilizer x stiffness x operator seed)");
  struct Options {
    std::vector<std::string> scenes;
    std::vector<std::string> overrides;
    std::vector<std::string> plugin_paths;
    std::string stabilizers, stiffness, json, csv, plots, shard, plot_format = "png";
    int seeds = 0;
    int operators = 0;
    int jobs = 0;
    bool no_progress = false;
    bool peak_memory = false;
    std::string merge_out;
    std::string labels_scene;
    std::string scenes_dir = "scenes";
    std::vector<std::string> merge_in;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("scenes", o->scenes, "Scene files (JSON)");
  cmd->add_option("--stabilizers", o->stabilizers,
                  "Comma-separated stabilizer plugins (default: the scene's _bench list, else every one found)");
  cmd->add_option("--stiffness", o->stiffness,
                  "Stiffness of every object of the scene, a list: \"1,3,5,10 N/mm\"; \"scene\" keeps the "
                  "scene's own (default: the scene's _bench list, else scene)");
  cmd->add_option("--seeds", o->seeds, "Operator seeds per cell: the scene's seed, seed + 1, ... (default 1)");
  cmd->add_option("--operators", o->operators,
                  "Operator population per cell: the scene's hand and N - 1 hands drawn from the scene's seed "
                  "(docs/operators.md, \"Populations\"; default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--set", o->overrides, "Override a scene value: PATH=VALUE")->type_name("PATH=VALUE");
  cmd->add_option("--plugin-path", o->plugin_paths, "Extra plugin directory")->type_name("DIR");
  cmd->add_option("--json", o->json, "Write the report (SI units) to this file")->type_name("FILE");
  cmd->add_option("--csv", o->csv, "Write each run's per-tick log into this directory")->type_name("DIR");
  cmd->add_option("--plots", o->plots, "Draw figures (gnuplot) into this directory")->type_name("DIR");
  cmd->add_option("--plot-format", o->plot_format, "png (default), svg, or png,svg")->type_name("FORMAT");
  cmd->add_option("--jobs,-j", o->jobs, "Parallel runs (default: the number of cores)");
  cmd->add_option("--shard", o->shard, "Run only slice I of N (1 <= I <= N); join slices with `bench merge`")
      ->type_name("I/N");
  cmd->add_flag("--no-progress", o->no_progress, "No progress bar (it is drawn only on a terminal anyway)");
  cmd->add_flag("--peak-memory", o->peak_memory,
                "Print the process's peak resident memory after the summary (docs/scaling.md, \"Memory\")");

  auto* merge = cmd->add_subcommand("merge", "Join the JSON reports of --shard slices into one report");
  merge->add_option("out", o->merge_out, "Merged report to write")->required();
  merge->add_option("inputs", o->merge_in, "Slice reports")->required();
  auto* labels = cmd->add_subcommand(
      "labels", "List the stabilizer labels a bench can name (the standard ones, and a scene's own _bench.settings)");
  labels->add_option("scene", o->labels_scene, "A scene whose own labels to add")->type_name("SCENE");
  labels->callback([o] {
    nlohmann::json settings = bench::standard_labels();
    if (!o->labels_scene.empty()) settings = bench::load_bench_scene(o->labels_scene, {}).bench["settings"];
    std::fputs(bench::labels_table(settings).c_str(), stdout);
  });
  auto* validate = cmd->add_subcommand(
      "validate", "Score the stability classifier on its labelled cases (docs/metrics.md, \"Validation\")");
  validate->add_option("--scenes-dir", o->scenes_dir, "The project's scenes/ folder (default: scenes)")->type_name("DIR");
  validate->add_option("--json", o->json, "Write every case and its verdict to this file")->type_name("FILE");
  validate->add_option("--jobs,-j", o->jobs, "Parallel cases (default: the number of cores)");
  validate->callback([o] {
    prepare_output_file(o->json, "--json");
    SceneOptions so;
    so.plugin_paths = o->plugin_paths;
    bench::ValidationOptions vo;
    vo.scenes_dir = o->scenes_dir;
    vo.jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const auto cases = bench::validate_classifier(registry(so), vo);
    std::fputs(bench::confusion_table(cases).c_str(), stdout);
    if (!o->json.empty()) write_json(o->json, bench::to_json(cases));
    for (const auto& c : cases)
      if (!c.correct()) throw Error("bench validate: the classifier is wrong on " + c.name);
  });

  merge->callback([o] {
    prepare_output_file(o->merge_out, "bench merge");
    std::vector<nlohmann::json> reports;
    for (const auto& f : o->merge_in) reports.push_back(bench::read_json_file(f));
    const nlohmann::json merged = bench::merge_reports(reports, o->merge_in);
    write_json(o->merge_out, merged);
    std::fputs(bench::report_table(merged).c_str(), stdout);
    std::printf("merged %zu runs from %zu slices into %s\n", merged["runs"].size(), reports.size(),
                o->merge_out.c_str());
  });

  cmd->callback([o, cmd, merge, validate, labels] {
    if (merge->parsed() || validate->parsed() || labels->parsed()) return;
    if (o->scenes.empty()) throw Error("bench: give at least one scene file (or `bench merge OUT IN...`)");
    prepare_output_file(o->json, "--json");
    prepare_output_dir(o->csv, "--csv");
    const auto formats = bench::plot_formats(o->plot_format, "--plot-format");
    prepare_output_dir(o->plots, "--plots");
    if (!o->plots.empty()) bench::check_gnuplot("--plots");
    SceneOptions so;
    so.plugin_paths = o->plugin_paths;
    PluginRegistry& reg = registry(so);
    const auto start = std::chrono::steady_clock::now();

    bench::MatrixRequest request;
    if (!o->stabilizers.empty()) request.stabilizers = split_list(o->stabilizers);
    if (!o->stiffness.empty()) request.stiffness = bench::parse_stiffness_list(o->stiffness);
    request.seeds = o->seeds;
    request.operators = o->operators;
    request.overrides = o->overrides;
    bench::BenchPlan plan = bench::plan_bench(o->scenes, request, reg);
    for (const auto& b : plan.scenes) check_override_units(b.scene, o->overrides, reg);
    const auto& scenes = plan.scenes;
    const auto& matrix = plan.matrix;
    const auto& all = plan.runs;
    std::optional<bench::Shard> shard;
    std::vector<bench::RunSpec> sliced;  // a slice's runs; the whole matrix is not copied
    if (!o->shard.empty()) {
      shard = bench::parse_shard(o->shard);
      sliced = bench::slice(all, *shard);
    }
    const auto& runs = shard ? sliced : all;

    bench::RunnerOptions ro;
    ro.jobs = o->jobs > 0 ? o->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    ro.progress = !o->no_progress;
    if (!o->csv.empty()) ro.csv_dir = o->csv;
    std::unique_ptr<bench::PlotWriter> plots;
    if (!o->plots.empty()) {
      plots = std::make_unique<bench::PlotWriter>(o->plots, formats);
      ro.on_run = [&plots](const bench::RunSpec& run, const Scene& scene, const bench::RunOutcome& outcome) {
        plots->add_run(run, scene, outcome);
      };
    }
    // Each finished run is folded into the table, the cells and the claims,
    // and spooled to --json, in run order; no run is kept, so that memory
    // stays flat as the operators grow (docs/scaling.md, "Memory").
    bench::ReportTable table;
    bench::CellStatistics cells;
    std::optional<bench::ClaimCheck> claims;
    if (!shard) claims.emplace(scenes);
    std::optional<bench::RunSpool> spool;
    if (!o->json.empty()) spool.emplace();
    std::size_t done = 0;
    double simulated = 0;
    bench::run_matrix(scenes, matrix, runs, reg, ro, [&](nlohmann::json&& r) {
      table.add(r);
      cells.add(r);
      if (claims) claims->add(r);
      if (r.contains("duration")) simulated += r["duration"].get<double>();
      if (spool) spool->add(r);
      ++done;
    });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::fputs(table.render().c_str(), stdout);
    if (claims) {
      const std::string text = bench::claims_table(claims->results());
      if (!text.empty()) std::printf("Claims of the seed paper vs this benchmark\n%s\n", text.c_str());
    }
    std::printf("%zu runs (%s%zu in the matrix), %.1f s simulated in %.2f s wall on %d thread(s)\n", done,
                shard ? ("slice " + o->shard + " of ").c_str() : "", all.size(), simulated, wall, ro.jobs);
    if (spool) {
      std::ofstream out(o->json);
      if (!out) throw Error("cannot write " + o->json);
      spool->write(out, bench::report_head(matrix, all.size(), cells.to_json(), shard));
      out << "\n";
      if (!out.flush()) throw Error("cannot write " + o->json);
    }
    if (o->peak_memory) {
      // The process's peak resident set (Linux: KiB), the figure of docs/scaling.md, "Memory".
      rusage usage{};
      getrusage(RUSAGE_SELF, &usage);
      std::printf("peak resident memory: %.1f MiB\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
    }
    if (plots) {
      const auto drawing = std::chrono::steady_clock::now();
      const auto files = plots->draw(ro.jobs);
      std::printf("plots: %zu figure(s) in %s, drawn in %.2f s wall\n", files.size(), o->plots.c_str(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - drawing).count());
    }
  });
}

const CommandRegistration registration{"bench", &setup};

}  // namespace
}  // namespace haptic::cli::bench_command
