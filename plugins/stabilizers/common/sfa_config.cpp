#include "common/sfa_config.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>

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
              "every_sample = slope k_p over the whole pressing path; energy_budget = toward the offset "
              "that displays k_de, as far as the energy tank pays (turns the energy guard on)",
              -1e300, 1e300, "first_sample|every_sample|energy_budget"},
    ConfigKey{"path_hysteresis", ConfigType::quantity, "m", "auto",
              "reversal needed to start a new path; auto = one encoder count of the device", 0.0, 0.01},
    ConfigKey{"max_offset", ConfigType::quantity, "N", "auto",
              "largest feed-forward offset; auto = the device's peak force", 0.0, 1e6},
    ConfigKey{"tank_capacity", ConfigType::quantity, "J", "auto",
              "capacity of the energy guard's tank (extended_sfa, or offset_update = energy_budget; ignored "
              "otherwise); auto = F_cont^2/(2 k_v), the energy of the k_v line at the device's continuous "
              "force (choice)",
              0.0, 10.0},
    ConfigKey{"offset_rate", ConfigType::quantity, "N/s", "20 N/s",
              "offset_update = energy_budget only: how fast the offset ramps to its target (choice: 1.4 N in "
              "70 ms, a push rather than a knock)",
              1e-6, 1e6},
    ConfigKey{"boundary_margin", ConfigType::quantity, "m", "auto",
              "sfa with offset_update = energy_budget only: the offset never puts the hand at its last peak "
              "force closer than this to the boundary, where plain SFA drops the offset; auto = 3 encoder "
              "counts (choice)",
              0.0, 0.01},
    // extended_sfa only (from here on):
    ConfigKey{"energy_guard", ConfigType::boolean, "", "true",
              "true = the release line and the offset stay within what the contact absorbed plus the energy "
              "tank; false = the seed's section VI release unguarded (an active first cycle on every touch from "
              "free space)",
              -1e300, 1e300},
    ConfigKey{"free_space_time", ConfigType::quantity, "s", "0.1 s",
              "a re-contact sooner than this after leaving is a bounce and resumes as SFA, not as a new "
              "k_de first path (choice: shorter than a deliberate lift-and-return of the hand; 0 = every "
              "re-contact gets one, docs/stabilizers.md)",
              0.0, 10.0},
    ConfigKey{"rebound", ConfigType::string, "", "resume",
              "a bounce (back within free_space_time) after leaving on the releasing line: resume = comes back on "
              "that line, from the shifted boundary of eq. 7, keeping its offset; plain_sfa = starts again on the "
              "original boundary with no offset (choice: seed section VI says nothing of re-contacts; "
              "docs/stabilizers.md, \"After a rebound\")",
              -1e300, 1e300, "resume|plain_sfa"},
    ConfigKey{"first_path_end", ConfigType::quantity, "m", "auto",
              "the first pressing path ends once e has come back this far from its deepest sample; "
              "auto = two encoder counts (a one-count rebound at impact does not end it)",
              0.0, 0.01},
    ConfigKey{"first_path_hold", ConfigType::quantity, "s", "20 ms",
              "... or once e is back from its deepest sample and no deeper sample came for this long (a held "
              "press dithering by one count; choice: longer than an impact's rebound, a few ms)",
              0.0, 1.0},
};
constexpr std::size_t kSfaKeys = 8;
static_assert(std::string_view(kKeys[kSfaKeys - 1].name) == "boundary_margin" &&
                  std::string_view(kKeys[kSfaKeys].name) == "energy_guard",
              "sfa's keys are the first kSfaKeys; extended_sfa's own keys follow");

std::string si(double v, const char* unit) {
  std::ostringstream s;
  s << v << ' ' << unit;
  return s.str();
}

}  // namespace

std::span<const ConfigKey> sfa_keys() { return std::span<const ConfigKey>(kKeys).first(kSfaKeys); }
std::span<const ConfigKey> extended_sfa_keys() { return kKeys; }

SfaParameters sfa_parameters(const PluginContext& ctx, bool extended) {
  SfaParameters p;
  p.extended = extended;
  p.kp_N_per_m = number_or_auto(ctx, "kp", [&] { return critical_stiffness(ctx, "kp"); });
  p.kv_N_per_m = number_or_auto(ctx, "kv", [&] { return 0.8 * p.kp_N_per_m; });
  if (!(p.kv_N_per_m < p.kp_N_per_m))
    throw SceneError(key_where(ctx, "kv") + ": must be below kp = " + si(p.kp_N_per_m, "N/m") +
                     " (SFA renders k_v < k_p, seed eq. 3), found " + si(p.kv_N_per_m, "N/m"));
  const std::string update = ctx.config->string("offset_update");
  p.offset_update = update == "every_sample"    ? OffsetUpdate::every_sample
                    : update == "energy_budget" ? OffsetUpdate::energy_budget
                                                : OffsetUpdate::first_sample;
  p.path_hysteresis_m = number_or_auto(
      ctx, "path_hysteresis", [&] { return require_device(ctx, "path_hysteresis").encoder_resolution_m; });
  p.max_offset_N = number_or_auto(ctx, "max_offset", [&] {
    const double f = require_device(ctx, "max_offset").max_force_N;
    return f > 0.0 ? f : std::numeric_limits<double>::infinity();
  });
  p.energy_guard = extended ? ctx.config->boolean("energy_guard") : false;
  p.energy_guard = p.energy_guard || p.offset_update == OffsetUpdate::energy_budget;
  if (extended) {
    p.free_space_time_s = ctx.config->number("free_space_time");
    p.resume_bounce = ctx.config->string("rebound") == "resume";
    p.first_path_end_m = number_or_auto(
        ctx, "first_path_end", [&] { return 2.0 * require_device(ctx, "first_path_end").encoder_resolution_m; });
    p.first_path_hold_samples = static_cast<int>(
        std::lround(ctx.config->number("first_path_hold") / sample_period_s(require_device(ctx, "first_path_hold"))));
  }
  if (p.offset_update == OffsetUpdate::energy_budget) {
    p.offset_step_N = ctx.config->number("offset_rate") * sample_period_s(require_device(ctx, "offset_update"));
    p.boundary_margin_m = number_or_auto(
        ctx, "boundary_margin", [&] { return 3.0 * require_device(ctx, "boundary_margin").encoder_resolution_m; });
  }
  if (p.energy_guard) {
    const char* why = p.offset_update == OffsetUpdate::energy_budget ? "offset_update" : "energy_guard";
    const DeviceInfo& dev = require_device(ctx, why);
    p.tank.capacity_J = number_or_auto(ctx, "tank_capacity", [&] {
      const double f = dev.continuous_force_N > 0.0 ? dev.continuous_force_N : dev.max_force_N;
      if (!(f > 0.0))
        throw SceneError(key_where(ctx, "tank_capacity") + ": \"auto\" needs the continuous or peak force of "
                         "the device \"" + dev.model + "\", which its profile leaves unknown; set tank_capacity");
      return f * f / (2.0 * p.kv_N_per_m);
    });
    if (!std::isfinite(dev.damping_N_s_per_m))
      throw SceneError(key_where(ctx, why) + ": the energy guard credits what the device's physical damping b_m "
                       "dissipates, and the device \"" + dev.model + "\" leaves it unknown; set the device's "
                       "damping (e.g. \"damping\": \"0.5 N*s/m\")" +
                       (p.offset_update == OffsetUpdate::energy_budget ? std::string(" or another offset_update")
                                                                      : std::string(" or energy_guard: false")));
    p.tank.damping_N_s_per_m = dev.damping_N_s_per_m;
    p.tank.friction_N = std::isfinite(dev.friction_N) ? dev.friction_N : 0.0;
    p.tank.encoder_resolution_m = dev.encoder_resolution_m;
    // 30 ms: long enough that the one count it takes off is a slow 1 mm/s
    // on a 0.03 mm encoder, short against a 1-5 Hz hand cycle (choice).
    p.tank.window_samples = std::clamp(static_cast<int>(std::lround(0.03 * dev.rate_hz)), 1, EnergyTank::kMaxWindow);
  }
  return p;
}

}  // namespace haptic::plugins::stabilizers
