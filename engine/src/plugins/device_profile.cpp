#include "haptic/device_profile.hpp"

#include <array>
#include <limits>

#include "haptic/errors.hpp"

namespace haptic {
namespace {
constexpr double kInf = 1e300;
constexpr std::array kKeys{
    ConfigKey{"model", ConfigType::string, "", "\"unnamed device\"", "device model, for reports"},
    ConfigKey{"dof", ConfigType::integer, "", "3", "actuated axes (x, then y, then z)", 1, 3},
    ConfigKey{"rate", ConfigType::quantity, "Hz", "1 kHz", "servo rate", 1.0, 100000.0},
    ConfigKey{"encoder_resolution", ConfigType::quantity, "m", "0 m",
              "position quantum at the tip (0 = none)", 0.0, 0.01},
    ConfigKey{"damping", ConfigType::quantity, "N*s/m", "auto",
              "physical viscous damping b_m (auto = unknown)", 0.0, kInf},
    ConfigKey{"mass", ConfigType::quantity, "kg", "auto", "apparent tip mass (auto = unknown)",
              1e-6, 100.0},
    ConfigKey{"friction", ConfigType::quantity, "N", "auto",
              "Coulomb friction at the tip (auto = unknown)", 0.0, 100.0},
    ConfigKey{"max_force", ConfigType::quantity, "N", "", "peak force", 0.0, 1000.0},
    ConfigKey{"continuous_force", ConfigType::quantity, "N", "auto",
              "sustainable force (auto = max_force)", 0.0, 1000.0},
    ConfigKey{"delay_samples", ConfigType::integer, "", "0",
              "computation delay of the force path, whole samples", 0, 100},
    ConfigKey{"workspace", ConfigType::vector3, "m", "auto",
              "extents of the box the handle can reach (its end stops), centred on workspace_center "
              "(auto = unbounded)"},
    ConfigKey{"workspace_center", ConfigType::vector3, "m", "[0, 0, 0]",
              "centre of the workspace box in the device frame"},
};
constexpr std::array kSimulationKeys{
    ConfigKey{"initial_position", ConfigType::vector3, "m", "[0, 0, 0]",
              "simulated device: true handle position at t = 0 (a real device ignores it: the arm is where "
              "the user holds it)"},
    ConfigKey{"initial_velocity", ConfigType::vector3, "m/s", "[0, 0, 0]",
              "simulated device: true handle velocity at t = 0 (ignored by a real device)"},
    ConfigKey{"substeps", ConfigType::integer, "", "8",
              "simulated device: exact integration pieces per sample, the operator force held over each "
              "(ignored by a real device)",
              1, 10000},
    ConfigKey{"thermal_time_constant", ConfigType::quantity, "s", "10 s",
              "simulated device: low-pass time constant of |F|^2 of the continuous-force model "
              "(docs/operators.md; a real device reports its own motor temperature)",
              1e-3, 1e6},
    ConfigKey{"velocity_filter", ConfigType::quantity, "Hz", "0 Hz",
              "simulated device: first-order cutoff of the velocity estimate, 0 = raw backward difference "
              "(a real device estimates velocity itself)",
              0.0, 1e6},
};
}  // namespace

std::span<const ConfigKey> device_profile_keys() { return kKeys; }
std::span<const ConfigKey> device_simulation_keys() { return kSimulationKeys; }

std::vector<ConfigKey> device_keys(std::span<const ConfigKey> own) {
  std::vector<ConfigKey> keys(kKeys.begin(), kKeys.end());
  keys.insert(keys.end(), kSimulationKeys.begin(), kSimulationKeys.end());
  keys.insert(keys.end(), own.begin(), own.end());
  return keys;
}

DeviceInfo device_info_from_config(const Config& config, nlohmann::json* derived) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  DeviceInfo info;
  info.model = config.string("model");
  info.dof = static_cast<int>(config.integer("dof"));
  info.rate_hz = config.number("rate");
  info.encoder_resolution_m = config.number("encoder_resolution");
  info.damping_N_s_per_m = config.number_or("damping", nan);
  info.mass_kg = config.number_or("mass", nan);
  info.friction_N = config.number_or("friction", nan);
  info.max_force_N = config.number("max_force");
  info.continuous_force_N = config.number_or("continuous_force", info.max_force_N);
  info.delay_samples = static_cast<int>(config.integer("delay_samples"));
  if (config.has("workspace")) {
    const Eigen::Vector3d size = config.vector("workspace");
    if (!(size.minCoeff() > 0.0) || !size.allFinite())
      throw SceneError(config.where() + ".workspace: each extent must be a positive finite length");
    const Eigen::Vector3d centre = config.vector("workspace_center");
    info.workspace_min_m = centre - 0.5 * size;
    info.workspace_max_m = centre + 0.5 * size;
  }
  if (derived != nullptr) {
    const auto report = [&](const char* key, const nlohmann::json& value) {
      if (!config.has(key)) (*derived)[key] = value;
    };
    report("damping", info.damping_N_s_per_m);
    report("mass", info.mass_kg);
    report("friction", info.friction_N);
    report("continuous_force", info.continuous_force_N);
    const double inf = std::numeric_limits<double>::infinity();
    report("workspace", nlohmann::json::array({inf, inf, inf}));
  }
  return info;
}

}  // namespace haptic
