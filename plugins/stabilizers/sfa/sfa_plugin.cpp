// Plugin "sfa": Successive Force Augmentation (seed §IV, eqs. 3-5). The
// algorithm is SfaContact (common/sfa_contact.hpp) run per contact by
// SfaStabilizer; this file holds the descriptor and the factory.
#include "common/sfa_config.hpp"
#include "common/sfa_stabilizer.hpp"
#include "haptic/plugin.hpp"

namespace haptic::plugins::sfa {
namespace {

std::unique_ptr<Stabilizer> create(const PluginContext& ctx) {
  return std::make_unique<stabilizers::SfaStabilizer>(stabilizers::sfa_parameters(ctx, false));
}

}  // namespace

const PluginDescriptor* descriptor() {
  static const PluginDescriptor d{
      kPluginAbiVersion, PluginKind::stabilizer, "sfa", "0.1.0",
      "Successive Force Augmentation: k_v spring plus a feed-forward offset updated at pressing-path starts",
      stabilizers::sfa_keys().data(), stabilizers::sfa_keys().size(), nullptr, nullptr, &create};
  return &d;
}

}  // namespace haptic::plugins::sfa

HAPTIC_EXPORT_PLUGIN(haptic::plugins::sfa::descriptor)
