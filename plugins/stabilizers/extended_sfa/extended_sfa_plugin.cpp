// Plugin "extended_sfa": SFA with the desired stiffness k_de on the first
// pressing path from free space and the releasing line extended to its
// x-intercept (seed §VI, eq. 7). The algorithm is SfaContact with
// SfaParameters::extended (common/sfa_contact.hpp); this file holds the
// descriptor and the factory.
#include "common/sfa_config.hpp"
#include "common/sfa_stabilizer.hpp"
#include "haptic/plugin.hpp"

namespace haptic::plugins::extended_sfa {
namespace {

std::unique_ptr<Stabilizer> create(const PluginContext& ctx) {
  return std::make_unique<stabilizers::SfaStabilizer>(stabilizers::sfa_parameters(ctx, true));
}

}  // namespace

const PluginDescriptor* descriptor() {
  static const PluginDescriptor d{
      kPluginAbiVersion, PluginKind::stabilizer, "extended_sfa", "0.1.0",
      "extended SFA: k_de on the first pressing path, then SFA, release extended to the shifted boundary",
      stabilizers::extended_sfa_keys().data(), stabilizers::extended_sfa_keys().size(), nullptr, nullptr, &create};
  return &d;
}

}  // namespace haptic::plugins::extended_sfa

HAPTIC_EXPORT_PLUGIN(haptic::plugins::extended_sfa::descriptor)
