// haptic.bench: the matrix `haptic bench` runs (scene x stiffness x
// stabilizer x seed x operator), built from the same defaults as the CLI
// (the scene's _bench lists), run by the same runner, reported as the same
// JSON. Python stabilizers run beside the C++ ones; their runs go on one
// thread (they would only queue for the GIL on more).
#include <algorithm>
#include <cmath>
#include <optional>
#include <thread>

#include <pybind11/stl.h>

#include "common.hpp"
#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/report/report.hpp"
#include "haptic/bench/runner/run_matrix.hpp"
#include "haptic/errors.hpp"

namespace haptic::python {
namespace {

py::object bench(const std::vector<std::string>& files, const std::optional<std::vector<std::string>>& stabilizers,
                 const py::object& stiffness, int seeds, int operators, const std::vector<std::string>& overrides,
                 int jobs, const std::optional<std::string>& csv_dir) {
  if (files.empty()) throw py::value_error("bench: give at least one scene file");
  if (operators < 0 || seeds < 0) throw py::value_error("bench: seeds and operators must be positive");
  // A registry of its own: the runner's threads use it without the GIL,
  // while Python threads may go on using the module's.
  PluginRegistry reg(registry().search_path());
  add_python_stabilizers(reg);

  bench::MatrixRequest request;
  if (stabilizers) request.stabilizers = *stabilizers;
  if (py::isinstance<py::str>(stiffness)) {
    request.stiffness = bench::parse_stiffness_list(stiffness.cast<std::string>());
  } else if (!stiffness.is_none()) {
    nlohmann::json list = to_json(stiffness);
    if (!list.is_array()) list = nlohmann::json::array({list});
    request.stiffness = bench::stiffness_list_from_json(list, "bench(stiffness=...)");
  }
  request.seeds = seeds;
  request.operators = operators;
  request.overrides = overrides;
  const bench::BenchPlan plan = bench::plan_bench(files, request, reg);
  const auto& scenes = plan.scenes;
  const auto& matrix = plan.matrix;
  const auto& all = plan.runs;
  // C++ runs in parallel, Python runs on this thread; records go back in run order.
  std::vector<bench::RunSpec> native, python;
  for (const auto& run : all)
    (is_python_plugin(bench::plugin_of(run.stabilizer, matrix[run.scene].settings)) ? python : native)
        .push_back(run);
  bench::RunnerOptions options;
  options.jobs = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.progress = false;
  if (csv_dir) {
    std::filesystem::create_directories(*csv_dir);
    options.csv_dir = *csv_dir;
  }
  std::vector<nlohmann::json> records(all.size());
  {
    py::gil_scoped_release no_gil;
    auto native_records = bench::run_matrix(scenes, matrix, native, reg, options);
    bench::RunnerOptions one = options;
    one.jobs = 1;
    auto python_records = bench::run_matrix(scenes, matrix, python, reg, one);
    for (std::size_t i = 0; i < native.size(); ++i) records[native[i].index] = std::move(native_records[i]);
    for (std::size_t i = 0; i < python.size(); ++i) records[python[i].index] = std::move(python_records[i]);
  }
  return to_python(bench::make_report(matrix, all.size(), std::move(records)));
}

}  // namespace

void bind_bench(py::module_& m) {
  m.def("_bench", &bench, py::arg("scenes"), py::arg("stabilizers") = py::none(), py::arg("stiffness") = py::none(),
        py::arg("seeds") = 0, py::arg("operators") = 0, py::arg("overrides") = std::vector<std::string>{},
        py::arg("jobs") = 0, py::arg("csv") = py::none(),
        "The report `haptic bench --json` writes, as a dict (haptic.bench wraps it)");
  m.def(
      "_report_table", [](const py::object& report) { return bench::report_table(to_json(report)); },
      "The CLI's side-by-side table of a report");
}

}  // namespace haptic::python
