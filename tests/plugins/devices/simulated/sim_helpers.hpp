#pragma once
// Builds simulated devices for tests the way the registry would: the JSON
// device section validated against the profile keys plus the plugin's keys.
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/config.hpp"
#include "haptic/device_profile.hpp"
#include "simulated_plugin.hpp"
#include "test_paths.hpp"

namespace haptic::test::sim {

using haptic::plugins::simulated::SimulatedDevice;

inline nlohmann::json load_profile(const std::string& name) {
  std::ifstream in(source_dir() / "devices" / (name + ".json"));
  return nlohmann::json::parse(in);
}

inline std::vector<ConfigKey> all_keys() { return device_keys(haptic::plugins::simulated::plugin_keys()); }

inline Config validate_device(const nlohmann::json& section) {
  const auto keys = all_keys();
  return validate_config(section, keys.data(), keys.size(), "test.json: device", "plugin \"simulated\"");
}

inline std::unique_ptr<SimulatedDevice> make_device(const nlohmann::json& section,
                                                    const nlohmann::json& op = nullptr,
                                                    std::uint64_t seed = 1) {
  const Config config = validate_device(section);
  PluginContext context;
  context.config = &config;
  context.seed = seed;
  auto device = haptic::plugins::simulated::make_simulated_device(context);
  device->set_operator(op, "test.json: operator");
  device->open();
  device->enable_forces();
  return device;
}

// A 1-D unilateral spring wall at y = wall_m (outside above), rendered from
// the measured position: u_y = K * max(0, wall - p_y). One tick: read,
// compute, write, advance(T), as the engine's fast loop does.
struct WallRun {
  std::vector<double> t, y, contact, force;
};

inline WallRun run_wall(SimulatedDevice& d, double stiffness_N_per_m, double duration_s,
                        double wall_m = 0.0) {
  WallRun r;
  const double T = 1.0 / d.info().rate_hz;
  const auto n = static_cast<std::size_t>(duration_s / T + 0.5);
  r.t.reserve(n);
  r.y.reserve(n);
  r.contact.reserve(n);
  r.force.reserve(n);
  DeviceState s;
  for (std::size_t i = 0; i < n; ++i) {
    d.read(s);
    const double e = wall_m - s.position_m.y();
    const double f = e > 0.0 ? stiffness_N_per_m * e : 0.0;
    d.write(Eigen::Vector3d(0.0, f, 0.0));
    r.t.push_back(s.time_s);
    r.y.push_back(s.position_m.y());
    r.contact.push_back(e > 0.0 ? 1.0 : 0.0);
    r.force.push_back(f);
    d.advance(T);
  }
  return r;
}

}  // namespace haptic::test::sim
