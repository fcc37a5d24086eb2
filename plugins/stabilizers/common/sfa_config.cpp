#include "common/sfa_config.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/device_defaults.hpp"
#include "haptic/errors.hpp"

namespace haptic::plugins::stabilizers {
namespace {

constexpr std::array kKeys{
    ConfigKey{"kp", ConfigType::quantity, "N/m", "auto",
              "critical stiffness k_p; auto = 2*b_m/(T + 2*delay) of the device (seed eq. 1, Colgate)",
              1e-9, 1e12},
    ConfigKey{"kv", ConfigType::quantity, "N/m", "auto",
              "rendering stiffness k_v < k_p; auto = 0.8*k_p (seed V-A: 0.8 N/mm for k_p = 1 N/mm)",
              1e-9, 1e12},
    ConfigKey{"offset_update", ConfigType::string, "", "first_sample",
              "first_sample = seed eqs. 4-5 literally (offset moves once per pressing path); "
              "every_sample = slope k_p over the whole pressing path",
              -1e300, 1e300, "first_sample|every_sample"},
    ConfigKey{"path_hysteresis", ConfigType::quantity, "m", "auto",
              "reversal needed to start a new path; auto = one encoder count of the device", 0.0, 0.01},
    ConfigKey{"max_offset", ConfigType::quantity, "N", "auto",
              "largest feed-forward offset; auto = the device's peak force", 0.0, 1e6},
    // extended_sfa only (the last key):
    ConfigKey{"free_space_time", ConfigType::quantity, "s", "0.1 s",
              "a re-contact sooner than this after leaving is a bounce and resumes as SFA, not as a new "
              "k_de first path (choice: shorter than a deliberate lift-and-return of the hand)",
              0.0, 10.0},
};

std::string si(double v, const char* unit) {
  std::ostringstream s;
  s << v << ' ' << unit;
  return s.str();
}

}  // namespace

std::span<const ConfigKey> sfa_keys() { return std::span<const ConfigKey>(kKeys).first(kKeys.size() - 1); }
std::span<const ConfigKey> extended_sfa_keys() { return kKeys; }

SfaParameters sfa_parameters(const PluginContext& ctx, bool extended) {
  SfaParameters p;
  p.extended = extended;
  p.kp_N_per_m = number_or_auto(ctx, "kp", [&] { return critical_stiffness(ctx, "kp"); });
  p.kv_N_per_m = number_or_auto(ctx, "kv", [&] { return 0.8 * p.kp_N_per_m; });
  if (!(p.kv_N_per_m < p.kp_N_per_m))
    throw SceneError(key_where(ctx, "kv") + ": must be below kp = " + si(p.kp_N_per_m, "N/m") +
                     " (SFA renders k_v < k_p, seed eq. 3), found " + si(p.kv_N_per_m, "N/m"));
  p.offset_update = ctx.config->string("offset_update") == "every_sample" ? OffsetUpdate::every_sample
                                                                          : OffsetUpdate::first_sample;
  p.path_hysteresis_m = number_or_auto(
      ctx, "path_hysteresis", [&] { return require_device(ctx, "path_hysteresis").encoder_resolution_m; });
  p.max_offset_N = number_or_auto(ctx, "max_offset", [&] {
    const double f = require_device(ctx, "max_offset").max_force_N;
    return f > 0.0 ? f : std::numeric_limits<double>::infinity();
  });
  if (extended) p.free_space_time_s = ctx.config->number("free_space_time");
  return p;
}

}  // namespace haptic::plugins::stabilizers
