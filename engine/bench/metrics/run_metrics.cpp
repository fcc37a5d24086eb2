#include "haptic/bench/metrics/run_metrics.hpp"

#include <cmath>
#include <limits>

namespace haptic::bench {

RunVerdict judge_run(const ContactTrace& trace, const MetricsContext& ctx, const MetricsOptions& o) {
  StabilityOptions so = o.stability;
  so.encoder_step_m = trace.encoder_step_m;
  std::vector<int> intent = trace.operator_segment;
  for (int& s : intent)
    if (const auto it = ctx.continues.find(s); it != ctx.continues.end()) s = it->second;
  return judge_phases(trace, contact_phases(trace, ctx.hold_segments, o.phases), band_force(trace, o.vibration),
                      intent, so);
}

RunMetrics compute_metrics(const ContactTrace& trace, const MetricsContext& ctx, const MetricsOptions& o) {
  RunMetrics m;
  const auto episodes = contact_episodes(trace);
  const double h = o.path_hysteresis_m > 0 ? o.path_hysteresis_m : default_path_hysteresis(trace);
  const auto paths = pressing_paths(trace, episodes, h);
  const auto stiff = path_stiffness(trace, paths, o.stiffness);
  const std::size_t last = o.stiffness.summary_paths;

  m.contacts = episodes.size();
  m.pressing_paths = paths.size();
  m.displayed_stiffness = displayed_stiffness(stiff, -1, last);
  m.displayed_stiffness_slope = displayed_stiffness_slope(stiff, -1, last);
  for (int a = 0; a < 3; ++a) m.displayed_stiffness_axes[a] = displayed_stiffness_axis(stiff, a, last);
  const double q = trace.encoder_step_m;
  if (std::isnan(m.displayed_stiffness))
    m.null_reasons["displayed_stiffness"] =
        paths.empty() ? "no pressing path"
                      : "no pressing path reached " +
                            std::string(q > 0 ? "2 encoder counts" : "the minimum depth") + " unsaturated";
  const RunVerdict v = judge_run(trace, ctx, o);
  m.instability = v.kind;
  m.stable = v.stable();
  m.stability_reason = v.reason;
  m.felt_vibration = v.felt_vibration_N;
  m.settling_time = v.settling_time_s;
  m.contact_losses = v.contact_losses;
  m.oscillation_peak_to_peak = v.peak_to_peak_m;
  m.oscillation_peak_to_peak_counts = v.peak_to_peak_counts;
  m.oscillation_growth = v.growth;
  m.contact_phases = v.phases;
  if (v.phases == 0) m.null_reasons["felt_vibration"] = v.reason;
  else if (std::isnan(m.settling_time)) m.null_reasons["settling_time"] = "still above the perception threshold at the end of a contact phase";
  if (o.verdict_and_stiffness_only) return m;

  const auto onsets = contact_onsets(trace, episodes, paths, o.rate_hardness);
  m.rate_hardness = rate_hardness(onsets);
  m.first_touch_rate_hardness = first_touch_rate_hardness(onsets, episodes);
  m.recontact_rate_hardness = recontact_rate_hardness(onsets, episodes);
  m.recontacts = episodes.empty() ? 0 : episodes.size() - 1;
  m.rate_hardness_per_contact.assign(episodes.size(), std::numeric_limits<double>::quiet_NaN());
  for (const auto& onset : onsets)
    if (!onset.noisy) m.rate_hardness_per_contact[onset.episode] = onset.rate_hardness_N_per_m;
  m.limits = device_limits(trace, ctx.desired_stiffness, o.limits);
  const PeakForce pf = peak_force(trace);
  m.peak_force = pf.peak_N;
  m.peak_force_fraction = pf.fraction_of_max;
  m.saturated_ticks = pf.saturated_ticks;
  m.energy = energy_generated(trace, episodes, paths);
  m.boundary_shift = boundary_shift(trace, episodes);
  const ExitForceJump jump = exit_force_jump(trace, episodes);
  m.exit_force_jump = jump.last_N;
  m.exit_force_jump_max = jump.max_N;

  // Null metrics say why.
  if (std::isnan(m.rate_hardness))
    m.null_reasons["rate_hardness"] =
        episodes.empty() ? "no contact"
        : !onsets.empty()
            ? "the force at every contact onset scatters by more than a quarter of its rise (the controller's noise, "
              "not a rise)"
            : "no contact from free space with " + std::to_string(o.rate_hardness.min_samples) +
                  " samples of rising penetration before its first pressing path ended";
  if (std::isnan(m.first_touch_rate_hardness))
    m.null_reasons["first_touch_rate_hardness"] =
        episodes.empty() ? "no contact"
                         : "the first contact has no usable onset (not from free space, fewer than " +
                               std::to_string(o.rate_hardness.min_samples) +
                               " samples of rising penetration, or the controller's noise)";
  if (std::isnan(m.energy.per_cycle_trend_J)) m.null_reasons["energy_per_cycle_trend"] = "fewer than 3 in-contact cycles";

  // Per touched object, in object order.
  std::vector<bool> touched(ctx.desired_stiffness.size(), false);
  for (const auto& ep : episodes)
    if (ep.object >= 0 && static_cast<std::size_t>(ep.object) < touched.size()) touched[ep.object] = true;
  double desired_all = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < touched.size(); ++k) {
    if (!touched[k]) continue;
    const int obj = static_cast<int>(k);
    ObjectMetrics om;
    om.object = obj;
    om.name = k < ctx.object_names.size() ? ctx.object_names[k] : std::to_string(k);
    om.desired_stiffness = ctx.desired_stiffness[k];
    om.displayed_stiffness = displayed_stiffness(stiff, obj, last);
    om.displayed_stiffness_slope = displayed_stiffness_slope(stiff, obj, last);
    om.rate_hardness = rate_hardness(onsets, obj);
    om.first_touch_rate_hardness = first_touch_rate_hardness(onsets, episodes, obj);
    om.boundary_shift = boundary_shift(trace, episodes, obj);
    om.exit_force_jump = exit_force_jump(trace, episodes, obj).last_N;
    om.cycles_to_converge = cycles_to_converge(stiff, om.desired_stiffness, obj, o.convergence);
    for (const auto& p : paths) om.pressing_paths += p.object == obj;
    for (const auto& ep : episodes) om.contacts += ep.object == obj;
    if (std::isnan(desired_all)) desired_all = om.desired_stiffness;
    m.objects.push_back(om);
  }
  // Over all objects: converged when every touched object converged (the
  // largest count); a single object gives its own count.
  m.cycles_to_converge.reset();
  bool all = !m.objects.empty();
  int worst = 0;
  for (const auto& om : m.objects) {
    if (!om.cycles_to_converge) all = false;
    else worst = std::max(worst, *om.cycles_to_converge);
  }
  if (all) m.cycles_to_converge = worst;
  return m;
}

}  // namespace haptic::bench
