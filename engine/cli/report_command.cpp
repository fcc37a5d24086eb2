// haptic report SCENE... --out DIR: the seed paper's claims reproduced, as a
// static HTML page (docs/claims.md); --markdown FILE writes the same data as
// text (docs/paper-reproduction.md).
#include <cstdio>
#include <fstream>
#include <thread>

#include "command.hpp"
#include "haptic/bench/report/paper_report.hpp"
#include "haptic/errors.hpp"

namespace haptic::cli::report_command {
namespace {

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "The paper's claims reproduced: a static HTML report (and markdown)");
  struct Options {
    std::vector<std::string> scenes, plugin_paths;
    std::string out, markdown;
    bench::PaperReportOptions report;
    bool no_plots = false, no_progress = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("scenes", o->scenes, "Scene files with \"_claims\" (scenes/paper/*.json)")->required();
  cmd->add_option("--out", o->out, "Write index.html, plots/ and maps/ into this directory")->type_name("DIR");
  cmd->add_option("--markdown", o->markdown, "Write the report as markdown to this file (\"-\": standard output)")
      ->type_name("FILE");
  cmd->add_option("--operators", o->report.operators, "Hands per cell for \"holds for\" (default 20)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--points", o->report.points, "Hands of each claim's search (default: the scene's _search)");
  cmd->add_option("--jobs,-j", o->report.jobs, "Parallel runs (default: the number of cores)");
  cmd->add_option("--plugin-path", o->plugin_paths, "Extra plugin directory")->type_name("DIR");
  cmd->add_flag("--no-plots", o->no_plots, "Leave out the loops and time traces (no gnuplot)");
  cmd->add_flag("--no-progress", o->no_progress, "No progress bar");
  cmd->callback([o] {
    if (o->out.empty() && o->markdown.empty()) throw Error("report: give --out DIR, --markdown FILE or both");
    if (o->markdown != "-") prepare_output_file(o->markdown, "--markdown");
    prepare_output_dir(o->out, "--out");
    SceneOptions so;
    so.plugin_paths = o->plugin_paths;
    bench::PaperReportOptions options = o->report;
    if (options.jobs <= 0) options.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    options.plots = !o->no_plots && !o->out.empty();
    options.progress = !o->no_progress;
    const auto r = bench::paper_report(o->scenes, o->out, registry(so), options);
    if (o->markdown == "-") std::fputs(r.markdown.c_str(), stdout);
    else if (!o->markdown.empty()) std::ofstream(o->markdown) << r.markdown;
    if (!o->out.empty())
      std::fprintf(stderr, "report: %s/index.html (%zu of %zu claims agree, %zu not run)\n", o->out.c_str(), r.agree,
                   r.run, r.claims - r.run);
  });
}

const CommandRegistration registration{"report", &setup};

}  // namespace
}  // namespace haptic::cli::report_command
