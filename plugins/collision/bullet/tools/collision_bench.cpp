// Stand-alone driver of the collision benchmark (the same figures as
// `haptic perf --collision`), plus the sphere-mesh cases with a probe radius:
//   haptic_bullet_collision_bench [--json FILE] [--probe-radius M] [TICKS]
// --probe-radius M (e.g. 0.001) adds, for every sphere-mesh case, a copy with
// `probe_radius` M whose path is moved out by M, so the HIP is still 1 mm
// under the (grown) surface.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "haptic/bench/collision_cost.hpp"
#include "haptic/registry.hpp"

int main(int argc, char** argv) {
  std::string json_file;
  std::size_t ticks = 50000;
  double probe_radius = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) {
      json_file = argv[++i];
    } else if (a == "--probe-radius" && i + 1 < argc) {
      probe_radius = std::stod(argv[++i]);
    } else {
      ticks = std::stoul(a);
    }
  }
  try {
    haptic::PluginRegistry registry;
    const auto dir = std::filesystem::temp_directory_path() / "haptic_collision_bench";
    auto cases = haptic::bench::standard_collision_cases(dir, ticks);
    if (probe_radius > 0.0) {
      const std::size_t n = cases.size();
      for (std::size_t i = 0; i < n; ++i) {
        if (cases[i].triangles == 0) continue;  // the sphere meshes (centred on the origin)
        auto c = cases[i];
        c.name += "_r" + std::to_string(probe_radius * 1e3).substr(0, 4) + "mm";
        c.collision["probe_radius"] = probe_radius;
        for (auto* path : {&c.approach, &c.path})
          for (auto& h : *path) h *= (h.norm() + probe_radius) / h.norm();
        cases.push_back(std::move(c));
      }
    }
    const auto report = haptic::bench::measure_collision_cost(cases, registry);
    std::cout << haptic::bench::format_collision_cost(report);
    if (!json_file.empty()) std::ofstream(json_file) << haptic::bench::to_json(report).dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
