#pragma once
// Parameters of Successive Force Augmentation (seed §IV) and its extension
// (seed §VI), all SI. Built by the sfa and extended_sfa plugin factories.
#include <limits>

#include "common/energy_tank.hpp"

namespace haptic::plugins::stabilizers {

enum class OffsetUpdate {
  // Seed eqs. (4)-(5) read literally: the offset moves by +-alpha once, at the
  // first sample of each pressing path (slope k_p for that one sample).
  first_sample,
  // The other reading: the offset grows by (e(n) - e(n-1))*(k_p - k_v) on
  // every sample of a pressing path, so the whole path has slope k_p.
  every_sample,
  // Energy-budgeted (docs/stabilizers.md, "Energy guard"): each pressing path
  // may raise the offset to the value that would have displayed k_de at the
  // last path's peak force, ramped at offset_rate, as far as the energy tank
  // can pay for the exit it implies. Needs the guard.
  energy_budget,
};

struct SfaParameters {
  double kp_N_per_m = 1000.0;  // critical stiffness 2*b_m/T (seed eq. 1)
  double kv_N_per_m = 800.0;   // rendering stiffness, < kp (seed eq. 3)
  OffsetUpdate offset_update = OffsetUpdate::first_sample;
  double path_hysteresis_m = 0.0;  // see PathDetector
  double max_offset_N = std::numeric_limits<double>::infinity();
  // Extended SFA (seed §VI): k_de on the first pressing path from free space,
  // and the releasing line extended to its x-intercept (seed eq. 7).
  bool extended = false;
  // Extended SFA: a contact that ends and starts again within this time is a
  // bounce of the same touch, not a new contact from free space; it goes on
  // as SFA (below) instead of repeating the k_de first path, s.
  double free_space_time_s = 0.1;
  // Extended SFA: a bounce (above) that left on the releasing line resumes on
  // that line, from the shifted boundary where its force reached zero, with
  // the offset and k_d it left with, instead of on the original boundary
  // with no offset (docs/stabilizers.md, "After a rebound").
  bool resume_bounce = false;
  // Extended SFA: the first pressing path ends only once e has come back
  // this far from its deepest sample (a one-count rebound at impact does
  // not end it), m.
  double first_path_end_m = 0.0;
  // ... or once it is back by any amount with no deeper sample for this
  // many samples (a press that stopped, dithering by one count).
  int first_path_hold_samples = 20;
  // The energy guard: no offset and no release line that the contact's
  // energy balance plus the tank cannot pay for (docs/stabilizers.md).
  bool energy_guard = false;
  // energy_budget: largest offset change per sample, N (offset_rate * T).
  double offset_step_N = 0.02;
  // energy_budget, plain SFA: the offset never brings the hand at the last
  // peak force closer than this to the original boundary, m.
  double boundary_margin_m = 0.0;
  EnergyTankParameters tank;
};

}  // namespace haptic::plugins::stabilizers
