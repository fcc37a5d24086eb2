// Plugin "none": the plain material spring-damper, no stabilization.
#include "haptic/plugin.hpp"
#include "none_stabilizer.hpp"

namespace haptic::plugins::none {
namespace {

std::unique_ptr<Stabilizer> create(const PluginContext&) { return std::make_unique<NoneStabilizer>(); }

}  // namespace

const PluginDescriptor* descriptor() {
  static const PluginDescriptor d{kPluginAbiVersion,
                                  PluginKind::stabilizer,
                                  "none",
                                  "0.1.0",
                                  "plain spring K*e plus the material's damping along each contact normal",
                                  nullptr,
                                  0,
                                  nullptr,
                                  nullptr,
                                  &create};
  return &d;
}

}  // namespace haptic::plugins::none

HAPTIC_EXPORT_PLUGIN(haptic::plugins::none::descriptor)
