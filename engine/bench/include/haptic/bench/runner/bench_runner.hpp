#pragma once
// Runs benchmark matrices: each run builds its own Engine from the scene
// (overrides, stiffness, stabilizer, seed, operator sample applied), drives
// it through a Simulator as fast as possible with an observer that captures
// a ContactTrace, and computes its metrics. Runs go in parallel on `jobs`
// threads; the shared PluginRegistry is only touched under a mutex, while
// components are created.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/metrics/contact_trace.hpp"
#include "haptic/bench/runner/run_matrix.hpp"
#include "haptic/bench/metrics/run_metrics.hpp"
#include "haptic/recorder.hpp"
#include "haptic/registry.hpp"
#include "haptic/scene.hpp"
#include "haptic/simulation.hpp"

namespace haptic::bench {

// A loaded scene with what the bench reads beside the scene format: the
// "_bench" section of the file ({"stiffness": [...], "stabilizers": [...],
// "settings": {plugin: {key: value}}, "plots": {...}}) and "_claims".
struct BenchScene {
  std::filesystem::path file;
  Scene scene;
  nlohmann::json bench = nlohmann::json::object();
  nlohmann::json claims = nlohmann::json::array();
};
BenchScene load_bench_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides);
// A scene with several devices benchmarks as one scene per device, named
// "SCENE.DEVICE" (the devices do not touch each other: static objects, one
// proxy each, so each device's run is the rig's run of that device). A scene
// with one device is itself.
std::vector<BenchScene> per_device(const BenchScene& scene);

// What the caller of a bench asks beside the scenes (the CLI's options,
// haptic.bench's arguments); what it leaves empty or 0 comes from the
// scene's "_bench" section, else every stabilizer found, the scene's own
// stiffness, one seed, the scene's own operator.
struct MatrixRequest {
  std::vector<std::string> stabilizers;
  std::optional<std::vector<double>> stiffness;  // N/m, NaN = the scene's
  int seeds = 0;
  int operators = 0;
  std::vector<std::string> overrides;
};
// The matrix of one (per-device) scene loaded from `file`. Unknown
// stabilizer names, and operators > 1 on a scene without a hand, throw
// Error naming the file.
SceneMatrix scene_matrix(const BenchScene& scene, const std::string& file, const MatrixRequest& request,
                         PluginRegistry& registry);

// Everything a bench runs: the scenes (one per device), their matrices and
// every run of them, in matrix order. What `haptic bench` and haptic.bench
// both start from.
struct BenchPlan {
  std::vector<BenchScene> scenes;
  std::vector<SceneMatrix> matrix;
  std::vector<RunSpec> runs;
};
BenchPlan plan_bench(const std::vector<std::string>& files, const MatrixRequest& request, PluginRegistry& registry);

// The registry lock shared by every thread that creates components.
struct SharedRegistry {
  PluginRegistry& registry;
  std::mutex mutex;
};

// The plugin of a stabilizer label: settings[label]["plugin"], else the label
// itself (so that one plugin can be benchmarked in several configurations).
std::string plugin_of(const std::string& label, const nlohmann::json& settings);

// The scene of one run: its operator population sample (with_operator_sample),
// stiffness on every object (when not NaN), the
// stabilizer replaced (dropped keys returned in `dropped`), its extra
// settings merged, the seed offset added.
Scene scene_for_run(const Scene& base, const RunSpec& run, const nlohmann::json& settings,
                    SharedRegistry& shared, std::vector<std::string>* dropped = nullptr);

struct RunOutcome {
  ContactTrace trace;
  RunMetrics metrics;
  MetricsContext context;
  std::string device_model;
  OperatorDescription operator_description;  // the simulated operator that ran
  std::string stop_reason;  // "" when the duration elapsed
  // With stop_once_unstable: the run stopped once its verdict was known to be
  // unstable (early_verdict.hpp). metrics.stable, instability and
  // stability_reason are the whole run's (but for a fault of the engine that
  // would have come later); every other figure is of the shorter trace.
  bool stopped_early = false;
  std::size_t ticks = 0;
  std::unique_ptr<Recorder> recorder;  // the engine's per-tick log when asked for
};

// Builds the engine and simulates scene.duration_s (or `duration_s` > 0).
// stop_once_unstable: stop as soon as the run's verdict is known to be
// unstable (at the end of a contact phase judged unstable; stopped_early).
// Throws what build_engine throws, and Error for a device that is not simulated.
RunOutcome simulate(const Scene& scene, SharedRegistry& shared, bool record_log,
                    const MetricsOptions& metrics = {}, double duration_s = 0, bool stop_once_unstable = false);
// Gives a finished run's trace buffers back to this thread, for its next
// simulate() to fill without allocating (and faulting in) them again.
void recycle(RunOutcome&& outcome);

// A number for the JSON reports: NaN and infinities become null.
nlohmann::json number_or_null(double v);

// The JSON record of a run (SI units; NaN -> null).
nlohmann::json run_record(const RunSpec& run, const Scene& scene, const RunOutcome& outcome);

struct RunnerOptions {
  int jobs = 1;
  bool progress = false;                 // a progress bar on stderr
  std::filesystem::path csv_dir;         // per-run CSV logs when not empty
  MetricsOptions metrics;
  // Called on the worker thread after each run (plots write their data here).
  std::function<void(const RunSpec&, const Scene&, const RunOutcome&)> on_run;
};

// Runs `runs` of the matrix; returns one record per run, in run order. A run
// that cannot be built gets {"run_index", ..., "error": message}.
std::vector<nlohmann::json> run_matrix(const std::vector<BenchScene>& scenes,
                                       const std::vector<SceneMatrix>& matrix, const std::vector<RunSpec>& runs,
                                       PluginRegistry& registry, const RunnerOptions& options);
// The same records handed to `consumer` one at a time in run order (whatever
// the thread that ran them) as the runs finish, none kept: what a bench of
// many operators folds into its statistics and spools to its report, so
// that its memory does not grow with its runs (docs/scaling.md, "Memory").
// An exception of the consumer stops the bench and is rethrown.
void run_matrix(const std::vector<BenchScene>& scenes, const std::vector<SceneMatrix>& matrix,
                const std::vector<RunSpec>& runs, PluginRegistry& registry, const RunnerOptions& options,
                const std::function<void(nlohmann::json&&)>& consumer);

// The file name stem of a run's CSV log and plot data.
std::string run_stem(const RunSpec& run, const Scene& scene);

}  // namespace haptic::bench
