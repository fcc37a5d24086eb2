// The `phantom` device plugin: descriptor, configuration keys and factory.
#include <array>
#include <vector>

#include "haptic/device_profile.hpp"
#include "haptic/plugin.hpp"
#include "phantom_device.hpp"
#include "phantom_plugin.hpp"

namespace haptic::plugins::phantom {
namespace {

// Plugin keys beside device_profile_keys() (which the registry adds).
constexpr std::array kKeys{
    ConfigKey{"library", ConfigType::string, "", "\"libHD.so\"",
              "OpenHaptics' HD library: a file name (dynamic loader search) or a path "
              "(relative to the scene); $HAPTIC_HD_LIBRARY wins"},
    ConfigKey{"device_name", ConfigType::string, "", "\"Default PHANToM\"",
              "device name as configured with PHANToM Configuration / Touch_Setup "
              "(\"\" = HD_DEFAULT_DEVICE)"},
    ConfigKey{"max_force_clamping", ConfigType::boolean, "", "true",
              "also enable the HD's own clamping to its nominal maximum force"},
    // The simulated device's keys, accepted and ignored, so a scene written
    // for it runs on a Phantom with only device.plugin changed.
    ConfigKey{"initial_position", ConfigType::vector3, "m", "[0, 0, 0]",
              "simulated device only; ignored (the arm is where the user holds it)"},
    ConfigKey{"initial_velocity", ConfigType::vector3, "m/s", "[0, 0, 0]",
              "simulated device only; ignored"},
    ConfigKey{"substeps", ConfigType::integer, "", "10", "simulated device only; ignored", 1,
              10000},
    ConfigKey{"thermal_time_constant", ConfigType::quantity, "s", "10 s",
              "simulated device only; ignored (the HD reports HD_WARM_MOTORS itself)", 1e-3, 1e6},
    ConfigKey{"velocity_filter", ConfigType::quantity, "Hz", "0 Hz",
              "simulated device only; ignored (the HD estimates velocity itself)", 0.0, 1e6},
};

std::unique_ptr<Device> create(const PluginContext& context) {
  const Config& config = *context.config;
  PhantomDevice::Settings settings;
  settings.profile = device_info_from_config(config);
  settings.library = config.string("library");
  settings.device_name = config.string("device_name");
  settings.max_force_clamping = config.boolean("max_force_clamping");
  settings.scene_dir = context.scene_dir;
  return std::make_unique<PhantomDevice>(std::move(settings));
}

}  // namespace

const PluginDescriptor* descriptor() {
  static const PluginDescriptor d{kPluginAbiVersion,
                                  PluginKind::device,
                                  "phantom",
                                  "0.1.0",
                                  "Phantom / Touch devices through OpenHaptics' libHD.so, loaded at "
                                  "run time",
                                  kKeys.data(),
                                  kKeys.size(),
                                  &create,
                                  nullptr,
                                  nullptr};
  return &d;
}

}  // namespace haptic::plugins::phantom

HAPTIC_EXPORT_PLUGIN(haptic::plugins::phantom::descriptor)
