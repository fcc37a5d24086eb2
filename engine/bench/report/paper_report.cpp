#include "haptic/bench/report/paper_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "haptic/bench/report/plots.hpp"
#include "haptic/bench/report/report.hpp"
#include "haptic/bench/runner/claim_search.hpp"
#include "haptic/bench/statistics.hpp"
#include "haptic/bench/verdicts/claims.hpp"
#include "haptic/errors.hpp"

namespace haptic::bench {
namespace {

namespace fs = std::filesystem;

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string md_cell(std::string s) {
  for (std::size_t at = s.find('|'); at != std::string::npos; at = s.find('|', at + 2)) s.replace(at, 1, "\\|");
  return s;
}

std::string share(const ClaimResult& r) {
  if (!r.found || r.runs < 2) return "-";
  const auto ci = wilson_interval(r.holds, r.runs);
  char b[64];
  std::snprintf(b, sizeof b, "%.0f %% [%.0f-%.0f] of %zu", 100.0 * double(r.holds) / double(r.runs), 100 * ci.first,
                100 * ci.second, r.runs);
  return b;
}

// The stem of the plots of a claim's cell (PlotWriter's names).
std::string figure_stem(const ClaimResult& r) {
  char k[64];
  if (std::isnan(r.stiffness)) std::snprintf(k, sizeof k, "scene");
  else std::snprintf(k, sizeof k, "%gNmm", r.stiffness * 1e-3);
  return r.scene + "_" + k;
}

struct Entry {
  ClaimResult claim;
  std::string region;  // "" without a search
  std::string map;     // relative path of its map ("" without)
};

const char* kStyle = R"(body{font-family:sans-serif;margin:2em;max-width:90em;color:#222}
table{border-collapse:collapse;font-size:0.9em}td,th{border:1px solid #ccc;padding:0.3em 0.5em;vertical-align:top}
th{background:#eee}.yes{color:#1a7f37;font-weight:bold}.no{color:#b42318;font-weight:bold}
.claim{border-top:2px solid #ccc;margin-top:2em;padding-top:0.5em}blockquote{color:#555;margin:0.3em 1em}
img{max-width:100%;border:1px solid #ddd}.figures{display:flex;flex-wrap:wrap;gap:1em}.figures a{flex:1 1 30em})";

}  // namespace

PaperReport paper_report(const std::vector<std::string>& files, const fs::path& out_dir, PluginRegistry& registry,
                         const PaperReportOptions& o) {
  const bool write = !out_dir.empty();
  if (write) fs::create_directories(out_dir);
  MatrixRequest request;
  request.operators = o.operators;
  const BenchPlan plan = plan_bench(files, request, registry);
  RunnerOptions ro;
  ro.jobs = o.jobs;
  ro.progress = o.progress;
  std::unique_ptr<PlotWriter> plots;
  if (write && o.plots) {
    plots = std::make_unique<PlotWriter>(out_dir / "plots");
    // The scene's own hand only: the figures show what the table's own-hand column measured.
    ro.on_run = [&plots](const RunSpec& run, const Scene& scene, const RunOutcome& outcome) {
      if (run.operator_sample == 0) plots->add_run(run, scene, outcome);
    };
  }
  auto records = run_matrix(plan.scenes, plan.matrix, plan.runs, registry, ro);
  const nlohmann::json report = make_report(plan.matrix, plan.runs.size(), std::move(records));
  if (plots) plots->draw(std::max(1, o.jobs));

  std::vector<Entry> entries;
  for (std::size_t s = 0; s < plan.scenes.size(); ++s) {
    const BenchScene& b = plan.scenes[s];
    const auto claims = check_claims({b}, report);
    std::vector<ClaimRegion> regions;
    SearchSpace space;
    if (b.scene.resolved.contains("_search")) {
      space = search_space(b);
      SearchOptions so;
      so.points = o.points;
      so.jobs = o.jobs;
      so.progress = o.progress;
      regions = search_claims(b, b.file, registry, so);
      if (write) draw_region_maps(regions, space, out_dir / "maps");
    }
    for (std::size_t c = 0; c < claims.size(); ++c) {
      Entry e{claims[c], "", ""};
      if (c < regions.size()) {
        e.region = region_text(regions[c], space);
        if (regions[c].strongest >= 0 && regions[c].second >= 0)
          e.map = "maps/" + b.scene.name + "_claim" + std::to_string(c) + ".png";
      }
      entries.push_back(std::move(e));
    }
  }

  PaperReport out;
  out.claims = entries.size();
  for (const auto& e : entries) {
    out.run += e.claim.found;
    out.agree += e.claim.found && e.claim.agrees;
  }
  char summary[512];
  std::snprintf(summary, sizeof summary,
                "%zu of %zu claims agree (the scene's own hand), %zu not run. \"holds for\": the share of %d hands "
                "of the population per cell (docs/operators.md), 95 %% Wilson interval. \"where it holds\": a search "
                "over the operator's parameters (the scene's \"_search\" section, docs/claims.md).",
                out.agree, out.run, out.claims - out.run, o.operators);

  // HTML: the table, then a section per claim.
  std::string h = "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
                  "<title>The seed paper's claims, reproduced</title>\n<style>" + std::string(kStyle) +
                  "</style></head>\n<body>\n<h1>The seed paper's claims, reproduced</h1>\n<p>" +
                  html_escape(summary) + "</p>\n<table id=\"claims\">\n<tr><th>scene</th><th>claim</th><th>paper</th>"
                  "<th>the scene's hand</th><th>agrees</th><th>holds for</th><th>where it holds</th></tr>\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ClaimResult& c = entries[i].claim;
    const std::string verdict = !c.found ? "n/a" : c.agrees ? "yes" : "NO";
    h += "<tr><td>" + html_escape(c.scene) + "</td><td><a href=\"#claim" + std::to_string(i) + "\">" +
         html_escape(c.label) + "</a></td><td>" + html_escape(c.paper) + "</td><td>" + html_escape(c.measured) +
         "</td><td class=\"" + (c.found && c.agrees ? "yes" : c.found ? "no" : "") + "\">" + verdict + "</td><td>" +
         html_escape(share(c)) + "</td><td>" + html_escape(entries[i].region) + "</td></tr>\n";
  }
  h += "</table>\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ClaimResult& c = entries[i].claim;
    const ClaimDefinition& d = *c.definition;
    h += "<div class=\"claim\" id=\"claim" + std::to_string(i) + "\">\n<h2>" + html_escape(c.scene + ": " + c.label) +
         "</h2>\n<blockquote>\"" + html_escape(d.seed_words) + "\" (" + html_escape(d.where) + ")</blockquote>\n" +
         "<p><b>Measure</b> (<code>" + html_escape(d.id) + "</code>): " + html_escape(d.measure) + ". <b>Why</b>: " +
         html_escape(d.why) + ".</p>\n<p><b>Paper</b>: " + html_escape(c.paper) + ". <b>The scene's hand</b>: " +
         html_escape(c.measured) + (c.detail.empty() ? "" : " (" + html_escape(c.detail) + ")") +
         ". <b>Holds for</b>: " + html_escape(share(c)) + ".</p>\n";
    if (!entries[i].region.empty()) h += "<p><b>Where it holds</b>: " + html_escape(entries[i].region) + ".</p>\n";
    if (*d.mechanism) h += "<p><b>Mechanism</b>: " + html_escape(d.mechanism) + ".</p>\n";
    h += "<div class=\"figures\">\n";
    if (!entries[i].map.empty())
      h += "<a href=\"" + entries[i].map + "\"><img src=\"" + entries[i].map + "\" alt=\"region map\"></a>\n";
    if (plots && c.found && !c.stabilizer.empty()) {
      const std::string stem = "plots/" + figure_stem(c);
      for (const char* kind : {"_loops.png", "_time.png"})
        if (fs::exists(out_dir / (stem + kind)))
          h += "<a href=\"" + stem + kind + "\"><img src=\"" + stem + kind + "\" alt=\"" + kind + "\"></a>\n";
    }
    h += "</div></div>\n";
  }
  h += "</body></html>\n";
  out.html = h;

  // Markdown: the same data, text only (the figures are the HTML report's).
  std::string m = std::string(summary) + "\n\n"
                  "| scene | claim | paper | the scene's hand | agrees | holds for | where it holds |\n"
                  "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& e : entries) {
    const ClaimResult& c = e.claim;
    m += "| " + md_cell(c.scene) + " | " + md_cell(c.label) + " | " + md_cell(c.paper) + " | " + md_cell(c.measured) +
         " | " + (!c.found ? "n/a" : c.agrees ? "yes" : "NO") + " | " + md_cell(share(c)) + " | " + md_cell(e.region) +
         " |\n";
  }
  out.markdown = m;
  if (write) std::ofstream(out_dir / "index.html") << out.html;
  return out;
}

}  // namespace haptic::bench
