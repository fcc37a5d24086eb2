// haptic.Engine: an engine (or a rig of several devices) built from a scene,
// run for a duration (fast, or in real time with the GIL released) or
// ticked from the application's own loop; stabilizer swaps and material
// changes go through the ServoChannel the servo thread applies.
#include <atomic>
#include <cmath>
#include <mutex>
#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "common.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulation.hpp"
#include "haptic/simulator.hpp"

namespace haptic::python {
namespace {

const char* kRealtimeRefusal =
    "the real-time servo loop cannot run a Python stabilizer: the interpreter cannot meet a servo "
    "period (1 ms at 1 kHz) every tick; use run(fast=True) on a simulated device, or a C++ stabilizer";

class PyEngine {
 public:
  static std::unique_ptr<PyEngine> from_scene(const Scene& scene, const std::optional<std::string>& stabilizer) {
    auto e = std::make_unique<PyEngine>();
    e->scene_ = scene;
    PluginRegistry& reg = registry();
    // As `haptic run --stabilizer`: keys the new plugin does not know are dropped.
    if (stabilizer) replace_stabilizer(e->scene_, *stabilizer, reg);
    e->sim_ = std::make_unique<Simulator>(build_rig(e->scene_, reg));
    if (e->sim_->rig().size() == 1) e->sim_->channel();  // swaps and materials from Python threads
    for (const auto& o : e->scene_.objects) e->materials_.push_back(o.material);
    return e;
  }

  ~PyEngine() {
    // Stabilizers retired by swaps, and the engine itself, may hold Python
    // objects: both go with the GIL held here (PyStabilizer takes it anyway).
    sim_->finish();
  }

  py::object run(std::optional<double> duration, bool fast, bool record) {
    claim("run");
    struct Release {
      std::atomic<bool>& busy;
      ~Release() { busy = false; }
    } release_busy{busy_};
    if (finished_) throw Error("this engine has already run and stopped; build a new one with Engine.from_scene");
    const double duration_s = duration ? *duration : scene_.duration_s;
    if (!(duration_s > 0)) throw py::value_error("run: duration must be positive (s)");
    Rig& rig = sim_->rig();
    for (std::size_t i = 0; i < rig.size(); ++i) {
      Engine& e = rig.engine(i);
      if (fast && !e.device().simulation())
        throw Error("run(fast=True) needs simulated devices; \"" + scene_.devices[i].device.plugin +
                    "\" is real hardware and runs in real time (fast=False)");
      if (!fast && is_python_stabilizer(e.stabilizer())) throw Error(kRealtimeRefusal);
    }
    RunOptions options;
    options.duration_s = duration_s;
    options.realtime = !fast;
    options.stop_requested = &stop_;
    const double rate = rig.engine(0).device().info().rate_hz;
    if (record) sim_->record(static_cast<std::size_t>(std::ceil(duration_s * rate)) + 1);
    realtime_ = !fast;
    RunReport report;
    {
      // The loop ticks without the GIL: Python threads go on (and may swap
      // stabilizers through the channel), Python stabilizers take it per call.
      py::gil_scoped_release no_gil;
      try {
        report = sim_->run(options);
      } catch (...) {
        realtime_ = false;
        throw;
      }
    }
    realtime_ = false;
    finished_ = true;
    started_ = true;
    report_ = py::dict();
    report_["ticks"] = report.ticks;
    report_["simulated_s"] = report.simulated_s;
    report_["wall_s"] = report.wall_s;
    report_["realtime_factor"] = report.wall_s > 0 ? report.simulated_s / report.wall_s : 0.0;
    report_["realtime"] = !fast;
    report_["stop_reason"] = report.stop_reason;
    report_["period_error_us"] = py::dict(py::arg("p50") = report.period.p50_us, py::arg("p99") = report.period.p99_us,
                                          py::arg("p99_9") = report.period.p99_9_us,
                                          py::arg("max") = report.period.max_us);
    report_["overruns"] = report.period.overruns;
    if (!record) return py::none();
    return log_of(*sim_->recorder());
  }

  bool tick(std::optional<double> period) {
    claim("tick");
    struct Release {
      std::atomic<bool>& busy;
      ~Release() { busy = false; }
    } release_busy{busy_};
    Engine& e = single("tick");
    if (finished_) throw Error("this engine has stopped; build a new one with Engine.from_scene");
    started_ = true;
    const double dt = period ? *period : 1.0 / e.device().info().rate_hz;
    if (!(dt > 0)) throw py::value_error("tick: period must be positive (s)");
    // One step of the simulator: the simulated device's advance over the
    // previous period first, so that between calls the device's signals and
    // record_row() are those of the tick just made, as in run()'s log.
    const bool ok = sim_->step(dt);
    sim_->channel().collect();
    return ok;
  }

  void stop() {
    if (busy_) {
      stop_ = true;  // a run on another thread stops at its next tick
      return;
    }
    sim_->finish();
    if (started_) finished_ = true;
  }

  void swap_stabilizer(const std::string& name, const py::object& settings) {
    Engine& e = single("swap_stabilizer");
    if (realtime_ && is_python_plugin(name)) throw Error(kRealtimeRefusal);
    PluginSection section{name, settings.is_none() ? nlohmann::json::object() : to_json(settings),
                          "swap_stabilizer(\"" + name + "\")"};
    auto next = build_stabilizer(scene_, section, registry(), e.device().info());
    std::lock_guard lock(producer_);  // the channel takes one producer thread at a time
    if (!sim_->channel().request_swap(std::move(next)))
      throw Error("swap_stabilizer: the servo channel's queue is full; retry after a tick");
    if (!busy_) sim_->channel().collect();
  }

  void set_material(const py::object& which, std::optional<double> stiffness, std::optional<double> damping,
                    std::optional<double> friction) {
    single("set_material");
    const std::size_t index = object_index(which);
    Material m = materials_[index];
    if (stiffness) m.stiffness_N_per_m = *stiffness;
    if (damping) m.damping_N_s_per_m = *damping;
    if (friction) m.friction = *friction;
    std::lock_guard lock(producer_);
    if (!sim_->channel().request_material(index, m))
      throw Error("set_material: the servo channel's queue is full; retry after a tick");
    materials_[index] = m;
  }

  py::dict last() const { return record_of(sim_->rig().engine(0).last()); }

  py::dict latest() const {
    std::uint64_t sequence = 0;
    py::dict d = record_of(channel().latest(&sequence));
    d["sequence"] = sequence;
    return d;
  }

  py::array_t<double> record_row() const {
    py::array_t<double> row(sim_->rig().record_columns().size());
    sim_->rig().record_row(std::span<double>(row.mutable_data(), static_cast<std::size_t>(row.size())));
    return row;
  }

  std::vector<std::string> columns() const { return sim_->rig().record_columns(); }
  std::string fault() const { return sim_->rig().fault(); }
  double rate_hz() const { return sim_->rig().engine(0).device().info().rate_hz; }
  py::object report() const { return report_.empty() ? py::object(py::none()) : py::object(report_); }

 private:

  void claim(const char* what) {
    bool expected = false;
    if (!busy_.compare_exchange_strong(expected, true))
      throw Error(std::string(what) + ": this engine is already running on another thread");
  }
  Engine& single(const char* what) {
    if (sim_->rig().size() != 1)
      throw Error(std::string(what) + ": the scene has " + std::to_string(sim_->rig().size()) +
                  " devices; only run() drives a rig of several");
    return sim_->rig().engine(0);
  }
  const ServoChannel& channel() const {
    if (!sim_->has_channel()) throw Error("latest: the scene has several devices; read each run's log instead");
    return const_cast<Simulator&>(*sim_).channel();
  }
  std::size_t object_index(const py::object& which) const {
    if (py::isinstance<py::str>(which)) {
      const auto name = which.cast<std::string>();
      for (std::size_t i = 0; i < scene_.objects.size(); ++i)
        if (scene_.objects[i].name == name) return i;
      std::string names;
      for (const auto& o : scene_.objects) names += (names.empty() ? "" : ", ") + o.name;
      throw py::key_error("set_material: no object \"" + name + "\" in the scene (objects: " + names + ")");
    }
    const auto i = which.cast<long long>();
    if (i < 0 || static_cast<std::size_t>(i) >= scene_.objects.size())
      throw py::index_error("set_material: object " + std::to_string(i) + " out of range (the scene has " +
                            std::to_string(scene_.objects.size()) + ")");
    return static_cast<std::size_t>(i);
  }

  static py::dict record_of(const TickRecord& r) {
    py::dict d;
    d["time_s"] = r.time_s;
    d["position"] = Eigen::Vector3d(r.device.position_m);
    d["velocity"] = Eigen::Vector3d(r.device.velocity_m_per_s);
    d["proxy"] = Eigen::Vector3d(r.proxy_m);
    d["commanded_force"] = Eigen::Vector3d(r.commanded_force_N);
    d["applied_force"] = Eigen::Vector3d(r.applied_force_N);
    d["contact_count"] = r.contact_count;
    d["penetration_m"] = r.penetration_m;
    return d;
  }

  // The one copy of the log: recorder rows into one numpy array per column.
  static py::dict log_of(const Recorder& recorder) {
    const auto& names = recorder.columns();
    const std::size_t rows = recorder.rows(), cols = names.size();
    std::vector<py::array_t<double>> arrays;
    std::vector<double*> out;
    for (std::size_t c = 0; c < cols; ++c) {
      arrays.emplace_back(static_cast<py::ssize_t>(rows));
      out.push_back(arrays.back().mutable_data());
    }
    {
      py::gil_scoped_release no_gil;
      // Transposed in blocks of rows that stay in cache: one pass over the
      // recorder, each column written in runs (row by row, the column arrays'
      // equal page offsets made the writes thrash the cache: 10x slower).
      constexpr std::size_t kBlock = 256;
      for (std::size_t r0 = 0; r0 < rows; r0 += kBlock) {
        const std::size_t r1 = std::min(rows, r0 + kBlock);
        for (std::size_t c = 0; c < cols; ++c)
          for (std::size_t r = r0; r < r1; ++r) out[c][r] = recorder.at(r, c);
      }
    }
    py::dict log;
    for (std::size_t c = 0; c < cols; ++c) log[py::str(names[c])] = std::move(arrays[c]);
    return log;
  }

  Scene scene_;
  std::unique_ptr<Simulator> sim_;
  std::vector<Material> materials_;
  std::mutex producer_;
  std::atomic<bool> busy_{false};
  std::atomic<bool> stop_{false};
  std::atomic<bool> realtime_{false};
  bool started_ = false, finished_ = false;
  py::dict report_;
};

}  // namespace

void bind_engine(py::module_& m) {
  py::class_<PyEngine>(m, "Engine", "An engine built from a scene (docs/python.md)")
      .def_static("from_scene", &PyEngine::from_scene, py::arg("scene"), py::arg("stabilizer") = py::none(),
                  "Builds every component the scene names; `stabilizer` replaces the scene's plugin like "
                  "`haptic run --stabilizer` (keys it does not know are dropped)")
      .def("run", &PyEngine::run, py::arg("duration") = py::none(), py::arg("fast") = true,
           py::arg("record") = true,
           "Runs for `duration` s (default: the scene's), fast (simulated) or in real time (fast=False). "
           "Returns the per-tick log as {column: numpy array} (SI), or None with record=False.")
      .def("tick", &PyEngine::tick, py::arg("period") = py::none(),
           "One servo tick of `period` s (default: the device's nominal period); a simulated device "
           "advances by it before the next tick. Starts the engine on the first call; False once it "
           "stopped on a fault.")
      .def("stop", &PyEngine::stop, "Zero force and stop (a run on another thread stops at its next tick)")
      .def("swap_stabilizer", &PyEngine::swap_stabilizer, py::arg("name"), py::arg("settings") = py::none(),
           "Builds stabilizer `name` (its keys in `settings`) and swaps it in at the next tick boundary, "
           "cross-faded, through the servo channel")
      .def("set_material", &PyEngine::set_material, py::arg("object"), py::arg("stiffness") = py::none(),
           py::arg("damping") = py::none(), py::arg("friction") = py::none(),
           "Changes an object's material (by index or name; N/m, N*s/m, Coulomb coefficient) at the next "
           "tick boundary, through the servo channel")
      .def_property_readonly("last", &PyEngine::last, "the last tick (SI), from this thread's view")
      .def("latest", &PyEngine::latest, "the latest tick the servo loop published (safe during a run)")
      .def("record_row", &PyEngine::record_row, "the last tick as one row of `columns`")
      .def_property_readonly("columns", &PyEngine::columns, "column names of the log and of record_row()")
      .def_property_readonly("fault", &PyEngine::fault, "why the engine stopped on its own (\"\" otherwise)")
      .def_property_readonly("rate_hz", &PyEngine::rate_hz, "the device's servo rate, Hz")
      .def_property_readonly("report", &PyEngine::report,
                             "figures of the last run(): ticks, simulated_s, wall_s, realtime_factor, ...");
}

}  // namespace haptic::python
