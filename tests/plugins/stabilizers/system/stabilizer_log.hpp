#pragma once
// The per-tick log of one recorded benchmark run (bench_run with record =
// true) as the SFA mechanism tests read it: the benchmark's trace (e from the
// original boundary, also outside it; the applied normal force; touching)
// beside the stabilizer's and the device's own signals, and the pressing
// paths as the stabilizer counted them.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "haptic/bench/runner/bench_runner.hpp"

namespace haptic::test {

struct StabilizerLog {
  std::vector<double> t, e, f, touching;                      // from the trace
  std::vector<double> offset, paths, updates, alpha, phase;   // stabilizer.*
  std::vector<double> thermal_limited, segment, true_y;       // device.*
  std::size_t size() const { return t.size(); }
};

inline StabilizerLog stabilizer_log(const bench::RunOutcome& out) {
  StabilizerLog g;
  const bench::ContactTrace& tr = out.trace;
  g.t = tr.time_s;
  g.e = tr.penetration_m;
  g.f = tr.force_N;
  g.touching = tr.touching;
  const Recorder& rec = *out.recorder;
  const auto has = [&](const std::string& c) {
    return std::find(rec.columns().begin(), rec.columns().end(), c) != rec.columns().end();
  };
  const auto take = [&](const std::string& c, std::vector<double>& into) {
    if (has(c)) into = rec.series(c);
  };
  take("stabilizer.offset_N", g.offset);
  take("stabilizer.pressing_paths", g.paths);
  take("stabilizer.offset_updates", g.updates);
  take("stabilizer.alpha_N", g.alpha);
  take("stabilizer.phase", g.phase);
  take("device.thermal_limited", g.thermal_limited);
  take("device.hand_segment", g.segment);
  take("device.true_y_m", g.true_y);
  return g;
}

// A pressing path as the stabilizer counts it (its signal pressing_paths
// steps at each path start): ticks [begin, end), deepest tick `peak`.
struct CountedPath {
  std::size_t begin = 0, peak = 0, end = 0;
};

inline std::vector<CountedPath> counted_paths(const StabilizerLog& g) {
  std::vector<CountedPath> out;
  for (std::size_t i = 1; i < g.size(); ++i) {
    const bool starts = g.paths[i] != g.paths[i - 1] && g.paths[i] > 0.0;
    const bool stops = g.paths[i] == 0.0 && g.paths[i - 1] > 0.0;  // the contact ended
    if ((starts || stops) && !out.empty() && out.back().end == 0) out.back().end = i;
    if (starts) out.push_back({i, i, 0});
  }
  if (!out.empty() && out.back().end == 0) out.back().end = g.size();
  for (CountedPath& p : out)
    for (std::size_t i = p.begin; i < p.end; ++i)
      if (g.e[i] > g.e[p.peak]) p.peak = i;
  return out;
}

}  // namespace haptic::test
