#pragma once
// A run of `haptic perf` judged against a saved one (`haptic perf --json
// BASE.json`): each figure of the base as the ratio now / base, measured in
// the same session, so that a change can be judged on a noisy machine where
// absolute figures move by tens of percent between runs.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haptic::bench {

// What a `haptic perf --json` file holds ("kind"): the simulation figures
// (with --servo, also the servo loop's) or the collision cost (--collision).
inline constexpr const char* kPerfSimulationKind = "haptic perf";
inline constexpr const char* kPerfCollisionKind = "haptic perf --collision";

// The file's kind: its "kind", or for a file saved before "kind" was written,
// what its figures show; "" when it is no `haptic perf` file.
std::string perf_kind(const nlohmann::json& figures);

struct FigureRatio {
  std::string figure;     // "flat_wall_hand ns_per_tick", "servo 1000 Hz period_error_us.p99", ...
  double base = 0.0;
  double now = 0.0;
  double ratio = 0.0;     // now / base; NaN when the base is 0
  double speedup = 0.0;   // > 1 is faster: now / base for a speed, base / now for a time; NaN when undefined
};

// Every figure of `figures` by name (a speed "..._x_realtime" or a time
// "..._us", "ns_per_tick"); counts (ticks, triangles, overruns) are no figures.
std::vector<std::pair<std::string, double>> perf_figures(const nlohmann::json& figures);

// Each figure of `base` beside the same figure of `now`. Throws Error naming
// `base_name` when the two are of different kinds or when `base` has figures
// `now` lacks (named, so that the run can be repeated with the base's scenes
// and options). Figures only `now` has are left out.
std::vector<FigureRatio> compare_perf(const nlohmann::json& base, const nlohmann::json& now,
                                      const std::string& base_name);

// Before the run, from the options alone: a base of another kind than
// `kind`, or one with scenes or a servo part this run will not measure.
// `scenes` are the names of the scenes this run measures.
void check_perf_base(const nlohmann::json& base, const std::string& kind, const std::vector<std::string>& scenes,
                     bool servo, const std::string& base_name);

// The comparison as a table: figure, base, now, now/base, speed-up.
std::string format_comparison(const std::vector<FigureRatio>& rows);

}  // namespace haptic::bench
