// haptic.load_scene and haptic.Scene: the engine's scene loader, with the
// same overrides as --set and the same errors (haptic.SceneError whose
// message names the file and the JSON path).
#include <pybind11/stl.h>

#include "common.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene.hpp"

namespace haptic::python {
namespace {

// set={"objects.0.material.stiffness": "2 N/mm", "duration": 3} or a list of
// "PATH=VALUE" strings, as --set takes them.
std::vector<std::string> overrides_from(const py::object& set) {
  std::vector<std::string> out;
  if (set.is_none()) return out;
  if (py::isinstance<py::dict>(set)) {
    for (auto [key, value] : set.cast<py::dict>()) {
      const std::string path = py::str(key).cast<std::string>();
      // Strings go as written ("2 N/mm" or JSON text), like --set; the rest as JSON.
      const std::string text = py::isinstance<py::str>(value) ? value.cast<std::string>() : to_json(value).dump();
      out.push_back(path + "=" + text);
    }
    return out;
  }
  if (py::isinstance<py::str>(set)) return {set.cast<std::string>()};
  for (auto item : set) out.push_back(py::str(item).cast<std::string>());
  return out;
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<Scene>(m, "Scene", "A loaded, validated scene (SI); build an engine with Engine.from_scene")
      .def_property_readonly("file", [](const Scene& s) { return s.file.string(); })
      .def_readonly("name", &Scene::name)
      .def_readonly("description", &Scene::description)
      .def_readonly("duration_s", &Scene::duration_s)
      .def_readonly("seed", &Scene::seed)
      .def_property_readonly("device", [](const Scene& s) { return s.devices[0].device.plugin; }, "device plugin name (the first device)")
      .def_property_readonly("stabilizer", [](const Scene& s) { return s.devices[0].stabilizer.plugin; },
                             "stabilizer plugin name")
      .def_property_readonly("device_count", &Scene::device_count)
      .def_property_readonly("objects",
                             [](const Scene& s) {
                               py::list out;
                               for (const auto& o : s.objects) {
                                 py::dict d;
                                 d["name"] = o.name;
                                 d["stiffness"] = o.material.stiffness_N_per_m;
                                 d["damping"] = o.material.damping_N_s_per_m;
                                 d["friction"] = o.material.friction;
                                 out.append(d);
                               }
                               return out;
                             },
                             "name and material of each object (N/m, N*s/m)")
      .def_property_readonly("resolved", [](const Scene& s) { return to_python(s.resolved); },
                             "the whole document after profile merge and overrides, as a dict")
      .def("__repr__", [](const Scene& s) { return "<haptic.Scene " + s.name + " from " + s.file.string() + ">"; });

  m.def(
      "load_scene",
      [](const std::string& path, const py::object& set) { return load_scene(path, overrides_from(set)); },
      py::arg("path"), py::arg("set") = py::none(),
      "Loads a scene file; `set` overrides values like --set (a dict PATH: VALUE, or \"PATH=VALUE\" strings). "
      "Raises haptic.SceneError naming the file and the JSON path.");
}

}  // namespace haptic::python
