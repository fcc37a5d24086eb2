#include "haptic/bench/runner/bench_runner.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <thread>

#include "haptic/bench/metrics/early_verdict.hpp"
#include "haptic/bench/runner/in_order.hpp"
#include "haptic/bench/runner/parallel_for.hpp"
#include "haptic/bench/report/progress_bar.hpp"
#include "haptic/bench/runner/stabilizer_labels.hpp"
#include "haptic/engine.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulation.hpp"
#include "haptic/simulator.hpp"

namespace haptic::bench {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

namespace {

// The desired stiffness a run reports: its --stiffness, else the scene's first object's.
double desired_stiffness(const RunSpec& run, const Scene& scene) {
  if (!std::isnan(run.stiffness) || scene.objects.empty()) return run.stiffness;
  return scene.objects[0].material.stiffness_N_per_m;
}

MetricsContext metrics_context(const Scene& scene, const OperatorDescription& op) {
  MetricsContext c;
  for (const auto& o : scene.objects) {
    c.desired_stiffness.push_back(o.material.stiffness_N_per_m);
    c.object_names.push_back(o.name);
  }
  // Segments in which the operator means to stay in contact.
  for (std::size_t k = 0; k < op.segments.size(); ++k) {
    if (op.segments[k].holds_contact) c.hold_segments.insert(static_cast<int>(k));
    if (op.segments[k].continues >= 0) c.continues[static_cast<int>(k)] = op.segments[k].continues;
  }
  return c;
}

nlohmann::json population_record(const PopulationDraw& d) {
  return {{"sample", d.sample}, {"grasp", d.firm_grasp ? "firm" : "light"},
          {"landing_speed", d.landing_speed_m_per_s}, {"press_force", d.press_force_N},
          {"cycle_amplitude", d.cycle_amplitude_m}, {"cycle_rate", d.cycle_rate_Hz}};
}

}  // namespace

BenchScene load_bench_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  BenchScene b;
  b.file = file;
  b.scene = load_scene(file, overrides);
  const auto& doc = b.scene.resolved;
  if (doc.contains("_bench") && doc["_bench"].is_object()) b.bench = doc["_bench"];
  if (doc.contains("_claims") && doc["_claims"].is_array()) b.claims = doc["_claims"];
  // Every scene knows the standard labels (sfa_budget, ...) beside its own.
  b.bench["settings"] = with_standard_labels(b.bench.value("settings", nlohmann::json::object()));
  return b;
}

std::vector<BenchScene> per_device(const BenchScene& b) {
  if (b.scene.devices.size() <= 1) return {b};
  std::vector<BenchScene> out;
  for (std::size_t i = 0; i < b.scene.devices.size(); ++i) {
    BenchScene one = b;
    one.scene = b.scene.for_device(i);
    one.scene.name = b.scene.name + "." + b.scene.devices[i].name;
    out.push_back(std::move(one));
  }
  return out;
}

SceneMatrix scene_matrix(const BenchScene& b, const std::string& file, const MatrixRequest& request,
                         PluginRegistry& registry) {
  for (const auto& dir : b.scene.plugin_paths) registry.add_search_dir(dir);
  SceneMatrix m;
  m.scene = file;
  m.overrides = request.overrides;
  const nlohmann::json settings = b.bench.value("settings", nlohmann::json::object());
  if (!request.stabilizers.empty()) {
    m.stabilizers = request.stabilizers;
  } else if (b.bench.contains("stabilizers")) {
    m.stabilizers = b.bench["stabilizers"].get<std::vector<std::string>>();
  } else {
    registry.scan();
    for (const auto& p : registry.plugins())
      if (p.kind == PluginKind::stabilizer) m.stabilizers.push_back(p.name);
    std::sort(m.stabilizers.begin(), m.stabilizers.end());
  }
  for (const auto& s : m.stabilizers) check_label(s, settings, registry, file);  // unknown names fail here
  if (request.stiffness) m.stiffness = *request.stiffness;
  else if (b.bench.contains("stiffness")) m.stiffness = stiffness_list_from_json(b.bench["stiffness"], file + ": _bench.stiffness");
  else m.stiffness = {std::nan("")};
  m.seeds = request.seeds > 0 ? request.seeds : b.bench.value("seeds", 1);
  m.operators = request.operators > 0 ? request.operators : b.bench.value("operators", 1);
  if (m.operators > 1) {
    // A population needs a hand to draw: building sample 1 says so now, not in every run.
    std::unique_ptr<Engine> engine;
    try {
      engine = build_engine(with_operator_sample(b.scene, 1), registry);
    } catch (const Error& e) {
      throw Error(file + ": " + std::to_string(m.operators) + " operators: " + e.what());
    }
  }
  // The settings of the labels that run (the report records them, not every label known).
  m.settings = nlohmann::json::object();
  for (const auto& s : m.stabilizers)
    if (settings.contains(s)) m.settings[s] = settings[s];
  return m;
}

BenchPlan plan_bench(const std::vector<std::string>& files, const MatrixRequest& request, PluginRegistry& registry) {
  BenchPlan plan;
  for (const auto& file : files)
    for (auto& b : per_device(load_bench_scene(file, request.overrides))) {
      plan.matrix.push_back(scene_matrix(b, file, request, registry));
      plan.scenes.push_back(std::move(b));
    }
  plan.runs = expand(plan.matrix);
  return plan;
}

std::string plugin_of(const std::string& label, const nlohmann::json& settings) {
  if (settings.is_object() && settings.contains(label) && settings[label].contains("plugin"))
    return settings[label]["plugin"].get<std::string>();
  return label;
}

Scene scene_for_run(const Scene& base, const RunSpec& run, const nlohmann::json& settings, SharedRegistry& shared,
                    std::vector<std::string>* dropped) {
  // The population is drawn from the scene's seed; the run's seed (the
  // operator's noise) moves with the seed offset.
  Scene s = with_operator_sample(base, run.operator_sample);
  if (!std::isnan(run.stiffness))
    for (auto& o : s.objects) o.material.stiffness_N_per_m = run.stiffness;
  const std::string plugin = plugin_of(run.stabilizer, settings);
  {
    std::lock_guard lock(shared.mutex);
    auto d = replace_stabilizer(s, plugin, shared.registry);
    if (dropped) *dropped = std::move(d);
  }
  for (auto& d : s.devices) {
    if (settings.is_object() && settings.contains(run.stabilizer))
      for (const auto& [key, value] : settings[run.stabilizer].items())
        if (key != "plugin") d.stabilizer.config[key] = value;
    d.seed += static_cast<std::uint64_t>(run.seed_offset);
  }
  s.seed = base.seed + static_cast<std::uint64_t>(run.seed_offset);
  return s;
}

namespace {
// The last recycled trace of this thread (empty, with its capacity).
thread_local ContactTrace spare_trace;
}  // namespace

void recycle(RunOutcome&& outcome) {
  spare_trace = std::move(outcome.trace);
  spare_trace.clear();
}

RunOutcome simulate(const Scene& scene, SharedRegistry& shared, bool record_log, const MetricsOptions& mo,
                    double duration_s, bool stop_once_unstable) {
  RunOutcome out;
  out.trace = std::move(spare_trace);  // empty: cleared when recycled
  spare_trace = ContactTrace{};
  std::unique_ptr<Engine> engine;
  {
    std::lock_guard lock(shared.mutex);
    engine = build_engine(scene, shared.registry);
  }
  Device& device = engine->device();
  const Simulation* simulation = device.simulation();
  if (!simulation)
    throw Error(scene.devices[0].device.where + ": the benchmark simulates its runs; device plugin \"" +
                scene.devices[0].device.plugin + "\" is real hardware (run it with `haptic run`)");
  const DeviceInfo info = device.info();
  out.device_model = info.model;
  out.operator_description = simulation->operator_description();
  const double T = 1.0 / info.rate_hz;
  const double duration = duration_s > 0 ? duration_s : scene.duration_s;
  const auto ticks = static_cast<std::size_t>(std::llround(duration * info.rate_hz));

  ContactTrace& tr = out.trace;
  tr.period_s = T;
  tr.encoder_step_m = info.encoder_resolution_m;
  tr.max_force_N = info.max_force_N;
  tr.damping_N_s_per_m = std::isfinite(info.damping_N_s_per_m) ? info.damping_N_s_per_m : 0.0;
  tr.reserve(ticks);

  Simulator simulator(*engine);
  if (record_log) simulator.record(ticks + 1);
  // The trace, read off the engine after each tick along the deepest
  // contact's normal (kept after the contact ends, for the exit).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  bool have_plane = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY(), point = Eigen::Vector3d::Zero();
  int object = -1;
  double work = 0, e_prev = nan, f_prev = 0;
  out.context = metrics_context(scene, out.operator_description);
  // The early stop: judged where a run of hold segments has just ended (the
  // only ticks where a verdict of the prefix can be the whole run's).
  std::atomic<bool> stop{false};
  bool was_holding = false;
  int last_segment = -1;
  bool last_segment_holds = false;
  simulator.observe([&](const Rig&) {
    const TickRecord& r = engine->last();
    const auto contacts = engine->contacts();
    double e = nan;
    if (!contacts.empty()) {
      const Contact* deepest = &contacts[0];
      for (const auto& c : contacts)
        if (c.depth_m > deepest->depth_m) deepest = &c;
      normal = deepest->normal_world;
      point = deepest->point_world_m;
      object = deepest->object;
      e = deepest->depth_m;
      have_plane = true;
    } else if (have_plane) {
      e = normal.dot(point - r.device.position_m);
    }
    const Eigen::Vector3d& F = r.applied_force_N;
    const double f = have_plane ? normal.dot(F) : 0.0;
    const bool touching = !contacts.empty() || F.squaredNorm() > 1e-18;
    const bool saturated = (r.commanded_force_N - F).norm() > 1e-9 * (1.0 + F.norm()) ||
                           (info.max_force_N > 0 && F.norm() >= info.max_force_N * (1.0 - 1e-9));
    tr.push_back(r.time_s, e, f, touching, saturated, object);
    tr.push_axes(normal.data(), F.data(), r.device.position_m.data());
    EnergyBalance energy;
    if (simulation->energy(energy)) {
      tr.dissipated_energy_J.push_back(energy.dissipated_J());
      tr.kinetic_energy_J.push_back(energy.kinetic_J);
      tr.actuator_energy_J.push_back(energy.actuator_J);
    } else {
      if (std::isfinite(e) && std::isfinite(e_prev)) work += -f_prev * (e - e_prev);
      tr.actuator_energy_J.push_back(work);
    }
    if (const int segment = simulation->operator_segment(); segment >= 0) {
      tr.operator_segment.push_back(segment);
      if (segment != last_segment) {  // looked up once per segment, not once per tick
        last_segment = segment;
        last_segment_holds = out.context.hold_segments.count(segment) > 0;
      }
      const bool holding = last_segment_holds;
      if (stop_once_unstable && was_holding && !holding && unstable_before_end(tr, out.context, mo))
        stop.store(true, std::memory_order_relaxed);
      was_holding = holding;
    }
    e_prev = e;
    f_prev = f;
  });
  RunOptions run;
  run.duration_s = duration;
  run.stop_requested = &stop;
  const RunReport report = simulator.run(run);
  out.ticks = report.ticks;
  // Our own stop is no fault of the engine.
  out.stopped_early = stop.load() && report.stopped_on_request;
  out.stop_reason = out.stopped_early ? std::string() : report.stop_reason;
  out.recorder = simulator.take_recorder();

  out.metrics = compute_metrics(tr, out.context, mo);
  if (!out.stop_reason.empty()) {
    out.metrics.stable = false;
    out.metrics.instability = Instability::fault;
    out.metrics.stability_reason = "the engine stopped: " + out.stop_reason;
  }
  return out;
}

nlohmann::json run_record(const RunSpec& run, const Scene& scene, const RunOutcome& o) {
  const RunMetrics& m = o.metrics;
  const double desired = desired_stiffness(run, scene);
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& om : m.objects)
    objects.push_back({{"object", om.name},
                       {"desired_stiffness", number_or_null(om.desired_stiffness)},
                       {"displayed_stiffness", number_or_null(om.displayed_stiffness)},
                       {"displayed_stiffness_slope", number_or_null(om.displayed_stiffness_slope)},
                       {"rate_hardness", number_or_null(om.rate_hardness)},
                       {"first_touch_rate_hardness", number_or_null(om.first_touch_rate_hardness)},
                       {"boundary_shift", number_or_null(om.boundary_shift)},
                       {"exit_force_jump", number_or_null(om.exit_force_jump)},
                       {"cycles_to_converge", om.cycles_to_converge ? nlohmann::json(*om.cycles_to_converge)
                                                                    : nlohmann::json()},
                       {"pressing_paths", om.pressing_paths},
                       {"contacts", om.contacts}});
  nlohmann::json per_contact = nlohmann::json::array();
  for (double h : m.rate_hardness_per_contact) per_contact.push_back(number_or_null(h));
  nlohmann::json energy_per_contact = nlohmann::json::array();
  for (double w : m.energy.per_contact_J) energy_per_contact.push_back(number_or_null(w));
  std::string profile;
  if (scene.resolved.contains("device") && scene.resolved["device"].contains("profile") &&
      scene.resolved["device"]["profile"].is_string())
    profile = scene.resolved["device"]["profile"].get<std::string>();
  return {
      {"run_index", run.index},
      {"scene", scene.name},
      {"stabilizer", run.stabilizer},
      {"plugin", scene.devices[0].stabilizer.plugin},
      {"desired_stiffness", number_or_null(desired)},
      {"desired_stiffness_from_scene", std::isnan(run.stiffness)},
      {"seed", scene.seed},
      {"operator_sample", run.operator_sample},
      {"operator", o.operator_description.population ? population_record(*o.operator_description.population)
                                                     : nlohmann::json()},
      {"device", o.device_model},
      {"device_profile", profile},
      {"duration", static_cast<double>(o.ticks) * o.trace.period_s},
      {"stable", m.stable},
      {"stability_reason", m.stability_reason},
      {"instability", to_string(m.instability)},
      {"felt_vibration", number_or_null(m.felt_vibration)},
      {"settling_time", number_or_null(m.settling_time)},
      {"contact_losses", m.contact_losses},
      {"contact_phases", m.contact_phases},
      {"displayed_stiffness", number_or_null(m.displayed_stiffness)},
      {"displayed_stiffness_slope", number_or_null(m.displayed_stiffness_slope)},
      {"displayed_stiffness_x", number_or_null(m.displayed_stiffness_axes[0])},
      {"displayed_stiffness_y", number_or_null(m.displayed_stiffness_axes[1])},
      {"displayed_stiffness_z", number_or_null(m.displayed_stiffness_axes[2])},
      {"rate_hardness", number_or_null(m.rate_hardness)},
      {"first_touch_rate_hardness", number_or_null(m.first_touch_rate_hardness)},
      {"recontact_rate_hardness", number_or_null(m.recontact_rate_hardness)},
      {"recontacts", m.recontacts},
      {"rate_hardness_per_contact", per_contact},
      {"flags", m.limits.flags()},
      {"force_limited_time", m.limits.limited_s},
      {"deepest_penetration", m.limits.deepest_m},
      {"peak_force", number_or_null(m.peak_force)},
      {"peak_force_fraction", number_or_null(m.peak_force_fraction)},
      {"saturated_ticks", m.saturated_ticks},
      {"energy_generated", number_or_null(m.energy.total_J)},
      {"energy_generated_max_cycle", number_or_null(m.energy.max_cycle_J)},
      {"energy_generated_max_contact", number_or_null(m.energy.max_contact_J)},
      {"energy_per_contact", energy_per_contact},
      {"energy_per_cycle_trend", number_or_null(m.energy.per_cycle_trend_J)},
      {"oscillation_peak_to_peak", number_or_null(m.oscillation_peak_to_peak)},
      {"oscillation_peak_to_peak_counts", number_or_null(m.oscillation_peak_to_peak_counts)},
      {"oscillation_growth", number_or_null(m.oscillation_growth)},
      {"boundary_shift", number_or_null(m.boundary_shift)},
      {"exit_force_jump", number_or_null(m.exit_force_jump)},
      {"exit_force_jump_max", number_or_null(m.exit_force_jump_max)},
      {"cycles_to_converge", m.cycles_to_converge ? nlohmann::json(*m.cycles_to_converge) : nlohmann::json()},
      {"pressing_paths", m.pressing_paths},
      {"contacts", m.contacts},
      {"objects", objects},
      {"null_reasons", m.null_reasons},
      {"stop_reason", o.stop_reason},
  };
}

std::string run_stem(const RunSpec& run, const Scene& scene) {
  char k[64];
  if (std::isnan(run.stiffness)) std::snprintf(k, sizeof k, "scene");
  else std::snprintf(k, sizeof k, "%gNmm", run.stiffness * 1e-3);
  return scene.name + "_" + k + "_" + run.stabilizer + "_seed" + std::to_string(scene.seed) +
         (run.operator_sample > 0 ? "_op" + std::to_string(run.operator_sample) : "");
}

std::vector<nlohmann::json> run_matrix(const std::vector<BenchScene>& scenes, const std::vector<SceneMatrix>& matrix,
                                       const std::vector<RunSpec>& runs, PluginRegistry& registry,
                                       const RunnerOptions& options) {
  std::vector<nlohmann::json> records;
  records.reserve(runs.size());
  run_matrix(scenes, matrix, runs, registry, options,
             [&records](nlohmann::json&& record) { records.push_back(std::move(record)); });
  return records;
}

void run_matrix(const std::vector<BenchScene>& scenes, const std::vector<SceneMatrix>& matrix,
                const std::vector<RunSpec>& runs, PluginRegistry& registry, const RunnerOptions& options,
                const std::function<void(nlohmann::json&&)>& consumer) {
  SharedRegistry shared{registry, {}};
  InOrder<nlohmann::json> in_order(consumer);
  ProgressBar progress(runs.size(), "bench", options.progress);
  std::mutex notes_mutex;
  std::vector<std::string> notes_printed;
  parallel_for(runs.size(), options.jobs, [&](std::size_t i) {
      const RunSpec& run = runs[i];
      const SceneMatrix& m = matrix[run.scene];
      nlohmann::json record;
      try {
        std::vector<std::string> dropped;
        const Scene scene = scene_for_run(scenes[run.scene].scene, run, m.settings, shared, &dropped);
        if (!dropped.empty()) {
          std::lock_guard lock(notes_mutex);
          std::string note = run.stabilizer + ":";
          for (const auto& d : dropped) note += " " + d;
          if (std::find(notes_printed.begin(), notes_printed.end(), note) == notes_printed.end()) {
            notes_printed.push_back(note);
            std::string keys;
            for (const auto& d : dropped) keys += (keys.empty() ? "" : ", ") + d;
            std::fprintf(stderr, "haptic: note: stabilizer \"%s\" has no key(s) %s; dropped\n",
                         run.stabilizer.c_str(), keys.c_str());
          }
        }
        RunOutcome outcome = simulate(scene, shared, !options.csv_dir.empty(), options.metrics);
        record = run_record(run, scene, outcome);
        if (outcome.recorder) outcome.recorder->write_csv(options.csv_dir / (run_stem(run, scene) + ".csv"));
        if (options.on_run) options.on_run(run, scene, outcome);
        recycle(std::move(outcome));
      } catch (const std::exception& e) {
        // Keyed like a run that worked, so that it lands in its own cell.
        const Scene& base = scenes[run.scene].scene;
        record = {{"run_index", run.index},
                      {"scene", base.name},
                      {"stabilizer", run.stabilizer},
                      {"desired_stiffness", number_or_null(desired_stiffness(run, base))},
                      {"desired_stiffness_from_scene", std::isnan(run.stiffness)},
                      {"seed", scenes[run.scene].scene.seed + static_cast<std::uint64_t>(run.seed_offset)},
                      {"operator_sample", run.operator_sample},
                      {"error", e.what()}};
      }
      // Outside the try: an error of the consumer is the bench's, not this run's.
      in_order.deliver(i, std::move(record));
      progress.advance();
  });
  progress.finish();
}

}  // namespace haptic::bench
