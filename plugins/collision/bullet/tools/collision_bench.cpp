// Stand-alone driver of the collision benchmark (the same figures as
// `haptic perf --collision`):  haptic_bullet_collision_bench [--json FILE] [TICKS]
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
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) {
      json_file = argv[++i];
    } else {
      ticks = std::stoul(a);
    }
  }
  try {
    haptic::PluginRegistry registry;
    const auto dir = std::filesystem::temp_directory_path() / "haptic_collision_bench";
    const auto report = haptic::bench::measure_collision_cost(haptic::bench::standard_collision_cases(dir, ticks), registry);
    std::cout << haptic::bench::format_collision_cost(report);
    if (!json_file.empty()) std::ofstream(json_file) << haptic::bench::to_json(report).dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
