#pragma once
// Benchmark figures drawn with gnuplot (PNG through pngcairo and SVG), like
// the seed's Figs. 5, 6, 9, 10 and 11: for each scene and stiffness, one row
// per stabilizer with penetration, force, displayed stiffness and
// rate-hardness over time, and a grid of force-versus-penetration loops.
// Only the first operator seed of each cell is drawn.
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "haptic/bench/runner/bench_runner.hpp"

namespace haptic::bench {

class PlotWriter {
 public:
  explicit PlotWriter(std::filesystem::path dir);

  // Writes the run's plot data (DIR/data/<stem>.dat); thread-safe.
  void add_run(const RunSpec& run, const Scene& scene, const RunOutcome& outcome);

  // Writes the gnuplot scripts and runs gnuplot; returns the figures made.
  // Throws Error when gnuplot is missing or fails.
  std::vector<std::filesystem::path> draw() const;

 private:
  struct Entry {
    std::size_t index;
    std::string stabilizer;
    std::filesystem::path data;
  };
  struct Group {
    std::string scene, title, stem;
    double desired_N_per_m = 0;
    double duration_s = 10;
    std::vector<Entry> entries;
  };
  std::filesystem::path dir_;
  mutable std::mutex mutex_;
  std::map<std::string, Group> groups_;  // by figure stem
};

// Runs `gnuplot SCRIPT`; throws Error with its output on failure.
void run_gnuplot(const std::filesystem::path& script);

}  // namespace haptic::bench
