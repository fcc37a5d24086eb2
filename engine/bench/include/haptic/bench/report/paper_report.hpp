#pragma once
// The reproduction report of the seed paper: for each claim, the seed's
// words and the measure, the scene hand's figure, the population's share
// with its Wilson interval, where over the operator's parameters it holds
// (claim_search.hpp) and the mechanism where it fails, with the force-
// penetration loops and time traces of its cell. A static HTML page (no
// network, no CDN: the images beside it), and the same data as markdown
// (docs/paper-reproduction.md, without the images).
#include <filesystem>
#include <string>
#include <vector>

#include "haptic/registry.hpp"

namespace haptic::bench {

struct PaperReportOptions {
  int operators = 20;  // hands per cell for "holds for"
  int points = 0;      // hands of each claim's search (0 = the scene's "_search")
  int jobs = 1;
  bool progress = false;
  bool plots = true;   // the loops and time traces (gnuplot)
};

struct PaperReport {
  std::string html;      // index.html
  std::string markdown;  // the same, text only
  std::size_t claims = 0, run = 0, agree = 0;
};

// Runs the benchmark of `files` over the population and every claim's search.
// With `out_dir` not empty, writes index.html, plots/ and maps/ there.
PaperReport paper_report(const std::vector<std::string>& files, const std::filesystem::path& out_dir,
                         PluginRegistry& registry, const PaperReportOptions& options);

}  // namespace haptic::bench
