#pragma once
// Every figure of one benchmark run, computed from its ContactTrace
// (docs/metrics.md defines each).
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "haptic/bench/metrics/boundary_shift.hpp"
#include "haptic/bench/metrics/contact_trace.hpp"
#include "haptic/bench/metrics/cycles_to_converge.hpp"
#include "haptic/bench/metrics/device_limits.hpp"
#include "haptic/bench/metrics/displayed_stiffness.hpp"
#include "haptic/bench/metrics/energy_generated.hpp"
#include "haptic/bench/metrics/exit_force_jump.hpp"
#include "haptic/bench/metrics/peak_force.hpp"
#include "haptic/bench/metrics/pressing_paths.hpp"
#include "haptic/bench/metrics/rate_hardness.hpp"
#include "haptic/bench/verdicts/verdict.hpp"

namespace haptic::bench {

struct MetricsOptions {
  DisplayedStiffnessOptions stiffness;
  ConvergenceOptions convergence;
  RateHardnessOptions rate_hardness;
  PhaseOptions phases;
  DeviceLimitOptions limits;
  StabilityOptions stability;  // encoder_step_m is taken from the trace
  FeltVibrationOptions vibration;
  double path_hysteresis_m = 0;  // 0 = default_path_hysteresis(trace)
  // Only the verdict (judge_run's fields) and the displayed stiffness (with
  // its slope, per axis and null reason); every other metric keeps its
  // default. What the Z-width search and the stability map read.
  bool verdict_and_stiffness_only = false;
};

struct ObjectMetrics {
  int object = -1;
  std::string name;
  double desired_stiffness = 0;  // N/m
  double displayed_stiffness = 0, displayed_stiffness_slope = 0, rate_hardness = 0;
  double first_touch_rate_hardness = 0;  // N/m, its first contact's first pressing path
  double boundary_shift = 0, exit_force_jump = 0;
  std::optional<int> cycles_to_converge;
  std::size_t pressing_paths = 0, contacts = 0;
};

struct RunMetrics {
  bool stable = true;                    // instability == none
  Instability instability = Instability::none;
  std::string stability_reason;
  double felt_vibration = 0;             // N rms, largest over the judged phases (NaN without one)
  double settling_time = 0;              // s, largest over the phases (NaN: one never settled)
  std::size_t contact_losses = 0;        // bounces in the judged phases
  double displayed_stiffness = 0;        // N/m, median secant of the last paths
  double displayed_stiffness_slope = 0;  // N/m
  double displayed_stiffness_axes[3] = {0, 0, 0};
  double rate_hardness = 0;              // N/m, mean over every contact from free space
  double first_touch_rate_hardness = 0;  // N/m, seed eq. 6: the run's first contact, its first pressing path
  double recontact_rate_hardness = 0;    // N/m, mean over the later contacts (bounces, new touches)
  std::size_t recontacts = 0;            // contacts after the first
  std::vector<double> rate_hardness_per_contact;  // N/m, per contact episode (NaN: no usable onset)
  DeviceLimits limits;                   // force held at the limit, pushed through the object
  double peak_force = 0;                 // N
  double peak_force_fraction = 0;
  std::size_t saturated_ticks = 0;
  EnergyGenerated energy;
  double oscillation_peak_to_peak = 0;   // m
  double oscillation_peak_to_peak_counts = 0;
  double oscillation_growth = 1;
  std::size_t contact_phases = 0;
  double boundary_shift = 0;             // m
  double exit_force_jump = 0;            // N, last exit
  double exit_force_jump_max = 0;        // N
  std::optional<int> cycles_to_converge;
  std::size_t pressing_paths = 0, contacts = 0;
  std::vector<ObjectMetrics> objects;    // per touched object
  // Why a metric is null (NaN / absent), by its JSON name.
  std::map<std::string, std::string> null_reasons;
};

// The scene context the metrics need: desired stiffness and name of every
// object, and which operator segments are contact phases (see contact_phases).
struct MetricsContext {
  std::vector<double> desired_stiffness;  // per object, N/m
  std::vector<std::string> object_names;
  std::set<int> hold_segments;
  // Segments that continue what the one before them did (a hold right after
  // a press to a force: the press ends because the force was reached); the
  // classifier sees them as that segment. Maps segment -> the one it continues.
  std::map<int, int> continues;
};

RunMetrics compute_metrics(const ContactTrace& trace, const MetricsContext& context,
                           const MetricsOptions& options = {});
// The stability verdict compute_metrics gives (stable, instability, stability_reason
// and the phase figures): judge_phases over the operator's contact phases.
RunVerdict judge_run(const ContactTrace& trace, const MetricsContext& context, const MetricsOptions& options = {});

}  // namespace haptic::bench
