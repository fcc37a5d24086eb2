#pragma once
// Benchmark figures drawn with gnuplot, like the seed's Figs. 5, 6, 9, 10
// and 11: for each scene and stiffness, one row per stabilizer with
// penetration, force, displayed stiffness and rate-hardness over time, and
// a grid of force-versus-penetration loops. PNG by default, SVG on request;
// the data is decimated to the pixels drawn (decimate.hpp), so that an SVG
// stays small and gnuplot quick. Titles give K in N/mm, the device and each
// stabilizer's verdict. Only the first operator seed of each cell is drawn.
#include <array>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "haptic/bench/runner/bench_runner.hpp"

namespace haptic::bench {

// The formats a command draws: "png" (default), "svg", or both ("png,svg").
// Throws Error naming `option` for another, with "did you mean".
std::vector<std::string> plot_formats(const std::string& text, const std::string& option);

class PlotWriter {
 public:
  explicit PlotWriter(std::filesystem::path dir, std::vector<std::string> formats = {"png"});

  // Writes the run's decimated plot data (DIR/data/<stem>.dat); thread-safe.
  void add_run(const RunSpec& run, const Scene& scene, const RunOutcome& outcome);

  // Writes the gnuplot scripts and runs gnuplot on `jobs` threads; returns
  // the figures made. Throws Error when gnuplot is missing or fails.
  std::vector<std::filesystem::path> draw(int jobs = 1) const;

 private:
  struct Entry {
    std::size_t index;
    std::string stabilizer;
    std::string verdict;  // "stable", "NO bouncing", ...
    std::filesystem::path data;
    std::array<std::pair<double, double>, 4> ranges;  // of e [mm], f [N], k_d, H_R [N/mm]: the y tics
    std::pair<double, double> loop_e_range, loop_f_range;  // the loop's, mm and N
  };
  struct Group {
    std::string scene, title, stem;
    double desired_N_per_m = 0;
    double duration_s = 10;
    std::vector<Entry> entries;
  };
  void draw_group(const Group& group, const std::string& format, std::vector<std::filesystem::path>& made) const;

  std::filesystem::path dir_;
  std::vector<std::string> formats_;
  mutable std::mutex mutex_;
  std::map<std::string, Group> groups_;  // by figure stem
};

// Runs `gnuplot SCRIPT`; throws Error with its output on failure.
void run_gnuplot(const std::filesystem::path& script);
// Throws Error naming `option` when gnuplot cannot be run: asked before
// the runs, so that a missing gnuplot costs a message and not a bench.
void check_gnuplot(const std::string& option);
// Removes the empty groups gnuplot's SVG terminal writes (they draw nothing).
void strip_empty_groups(const std::filesystem::path& svg);
// "set terminal ..." for a format, at a size in pixels.
std::string gnuplot_terminal(const std::string& format, int width, int height, int font_size);

}  // namespace haptic::bench
