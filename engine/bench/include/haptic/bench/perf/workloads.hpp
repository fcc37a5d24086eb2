#pragma once
// The jobs researchers wait on (a population bench, a Z-width search), each a
// `haptic` command line, timed as a child process: wall time, CPU time of
// all its threads, peak resident memory. Run by two binaries one after the
// other (before and after a change), on the same machine in the same
// minute, they give the ratios a noisy machine cannot give from runs saved
// days apart, and whether the two printed the same results.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haptic::bench {

inline constexpr const char* kPerfWorkloadsKind = "haptic perf --workloads";

struct Workload {
  std::string name;
  std::string description;
  std::vector<std::string> args;  // after the binary: {"bench", "scenes/...", ...}
};

// {"workloads": [{"name", "description", "args": [...]}, ...]} from `file`
// (named in errors with the key at fault).
std::vector<Workload> read_workloads(const nlohmann::json& document, const std::string& file);

struct WorkloadRun {
  double wall_s = 0.0;
  double cpu_s = 0.0;         // user + system time of the child and its threads
  double max_rss_MiB = 0.0;   // peak resident set of the child
  std::string output;         // its standard output
};

// Runs `binary` with the workload's arguments from the current directory,
// with HAPTIC_PLUGIN_PATH unset (each binary loads its own build's plugins),
// its standard error discarded. Throws Error naming the workload and the
// binary when it cannot be started or does not exit with 0.
WorkloadRun run_workload(const std::string& binary, const Workload& workload);

// The output without the lines that report times ("... s wall ..."): what
// must be equal between two binaries that compute the same results.
std::string results_of(const std::string& output);

}  // namespace haptic::bench
