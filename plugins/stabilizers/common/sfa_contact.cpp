#include "common/sfa_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace haptic::plugins::stabilizers {

double SfaContact::begin(const SfaParameters& p, double e_m, double k_de, bool first_press) noexcept {
  *this = SfaContact{};
  detector_.set_hysteresis(p.path_hysteresis_m);
  detector_.start(e_m);
  phase_ = p.extended && first_press ? SfaPhase::first_press : SfaPhase::pressing;
  paths_ = 1;
  e_prev_ = e_m;
  peak_e_ = -std::numeric_limits<double>::infinity();
  return render(p, e_m, k_de);
}

void SfaContact::add_offset(const SfaParameters& p, double delta_N) noexcept {
  offset_ = std::clamp(offset_ + delta_N, 0.0, p.max_offset_N);
}

double SfaContact::boundary_shift_m(const SfaParameters& p) const noexcept {
  return p.kv_N_per_m > 0.0 ? offset_ / p.kv_N_per_m : 0.0;
}

double SfaContact::step(const SfaParameters& p, double e_m, double k_de, double margin_J) noexcept {
  const double kv = p.kv_N_per_m;
  const bool augment = k_de > kv;  // SFA only raises a stiffness above k_v
  const double de = e_m - e_prev_;
  PathDetector::Event event = detector_.update(e_m);

  if (phase_ == SfaPhase::first_press) {
    // The first path ends only once e is first_path_end back from its
    // deepest sample: the detector's one-count flips (an impact rebound)
    // are not an end, and a press after one is still the first path.
    event = PathDetector::Event::none;
    const double back = peak_e_ - e_m;
    const bool released = back > 0.0 && back >= p.first_path_end_m * (1.0 - 1e-6);
    // A press that stopped: back from the deepest sample and no deeper one
    // for first_path_hold (a held hand dithering by one count would
    // otherwise stay on k_de, where each count is k_de*q of force).
    const bool stalled = back > 0.0 && since_peak_ >= p.first_path_hold_samples;
    if (released || stalled) {
      detector_.resume_releasing(peak_e_, e_m);
      end_first_path(p, e_m, k_de);
    }
  } else if (event == PathDetector::Event::release_start) {
    sample_displayed_stiffness();
    shifted_boundary_ = kv > 0.0 ? (kv * peak_e_ - peak_f_) / kv : 0.0;
    phase_ = SfaPhase::releasing;
    sign_ = 0;
  } else if (event == PathDetector::Event::press_start) {
    phase_ = SfaPhase::pressing;
    ++paths_;
    const double last_peak_f = peak_f_;
    peak_e_ = -std::numeric_limits<double>::infinity();
    sign_ = 0;
    last_alpha_ = 0.0;
    target_offset_ = offset_;
    if (kd_known_ && augment) {
      sign_ = kd_ <= k_de ? 1 : -1;
      const double before = offset_;
      if (p.offset_update == OffsetUpdate::energy_budget && sign_ > 0) {
        // Toward the offset that would have displayed k_de at the last
        // peak's force; ramped below, as far as the budget allows.
        // Never so much that the hand at that force would sit closer than
        // boundary_margin to the original boundary, where plain SFA drops
        // the offset: a tremor across it would make a relay of the wall.
        const double at_kde = last_peak_f * (1.0 - kv / k_de);
        const double clear_of_boundary = p.extended ? at_kde : last_peak_f - kv * p.boundary_margin_m;
        target_offset_ = std::clamp(std::min(at_kde, clear_of_boundary), 0.0, p.max_offset_N);
      } else {
        const double rise = p.offset_update == OffsetUpdate::every_sample ? e_m - detector_.origin() : de;
        add_offset(p, sign_ * rise * (p.kp_N_per_m - kv));
      }
      last_alpha_ = offset_ - before;
      ++updates_;
    }
  } else if (phase_ == SfaPhase::pressing && sign_ != 0 && p.offset_update == OffsetUpdate::every_sample) {
    add_offset(p, sign_ * de * (p.kp_N_per_m - kv));
  }
  if (p.offset_update == OffsetUpdate::energy_budget && phase_ == SfaPhase::pressing && sign_ > 0 &&
      offset_ < target_offset_) {
    // Toward the target at offset_step per sample while the path presses
    // (raising it while releasing would push the hand out harder as it
    // goes: a pump), in time rather than at one sample, so the force ramps
    // instead of stepping; the guard below stops it where the budget ends.
    const double before = offset_;
    add_offset(p, std::min(target_offset_ - offset_, p.offset_step_N));
    last_alpha_ += offset_ - before;
  }

  if (p.energy_guard && phase_ != SfaPhase::first_press) guard(p, e_m, de, k_de, margin_J);
  e_prev_ = e_m;
  return render(p, e_m, k_de);
}

void SfaContact::sample_displayed_stiffness() noexcept {
  // The stiffness comparator samples k_d at the deepest point of the path,
  // from the original boundary.
  if (peak_e_ > 0.0) {
    kd_ = peak_f_ / peak_e_;
    kd_known_ = true;
  } else if (peak_f_ > 0.0) {
    // Pushing while outside the original boundary (extended SFA's shifted
    // boundary): stiffer than any k_de, so the offset must come down.
    kd_ = std::numeric_limits<double>::infinity();
    kd_known_ = true;
  }
}

void SfaContact::end_first_path(const SfaParameters& p, double e_m, double k_de) noexcept {
  const double kv = p.kv_N_per_m;
  sample_displayed_stiffness();
  // Continue the force: the releasing line k_v*e + dO passes through the
  // current point of the first path (e, k_de*e), so the force does not jump
  // at the switch.
  const double f_now = std::max(0.0, k_de * e_m);
  offset_ = std::clamp(f_now - kv * e_m, 0.0, p.max_offset_N);
  shifted_boundary_ = kv > 0.0 ? (kv * e_m - f_now) / kv : 0.0;
  phase_ = SfaPhase::releasing;
  sign_ = 0;
}

double SfaContact::affordable_offset_N(const SfaParameters& p, double k_de, double e_m, double de,
                                       double margin_J) const noexcept {
  // The largest offset with which the contact can still leave within the
  // margin M, counting the zero-order hold: leaving at d per sample (the
  // last change of e, when releasing), each force is held over d.
  // +inf margin: no guard (the default); NaN counts as nothing left.
  if (margin_J == std::numeric_limits<double>::infinity()) return margin_J;
  const double m = std::isnan(margin_J) ? 0.0 : std::max(0.0, margin_J);
  const double kv = p.kv_N_per_m;
  const double d = std::max(0.0, -de);
  if (!p.extended) {
    // Plain SFA leaves along k_v*e + dO and drops dO at the boundary; from e
    // that gives back dO e + k_v e^2/2 + k_v e d/2.
    if (e_m <= 0.0) return std::numeric_limits<double>::infinity();
    return (m - 0.5 * kv * e_m * e_m - 0.5 * kv * e_m * d) / e_m;
  }
  // Extended SFA may bend its release down as steeply as the first path's
  // line, slope k = max(k_de, k_v), to zero force: from force f the forces
  // f, f - kd, ... give back d (f + (f - kd) + ...) = f^2/(2k) + f d/2, so
  // f^2 + k d f <= 2kM:  f <= (sqrt((kd)^2 + 8kM) - kd)/2 (to within k d^2/8).
  const double k = std::max(k_de, kv);
  if (!std::isfinite(k)) return 0.0;
  const double kd = k * d;
  return 0.5 * (std::sqrt(kd * kd + 8.0 * k * m) - kd) - kv * e_m;
}

void SfaContact::guard(const SfaParameters& p, double e_m, double de, double k_de, double margin_J) noexcept {
  // The floor follows the offset down (the seed's -alpha), so that what is
  // raised again above it is guarded.
  guard_floor_ = std::min(guard_floor_, offset_);
  const double cap = affordable_offset_N(p, k_de, e_m, de, margin_J);
  if (offset_ <= cap) return;
  // The offset cannot go below the floor (0, or the offset a resumed bounce
  // came back with): what the k_v spring alone gives back beyond the margin
  // (its sampled surplus, small since k_v < k_p) is not the guard's to cut,
  // and becomes the tank's debt.
  const double before = offset_;
  offset_ = std::max(guard_floor_, cap);
  guard_cut_ += before - offset_;
}

double SfaContact::render(const SfaParameters& p, double e_m, double k_de) noexcept {
  const double kv = std::min(p.kv_N_per_m, k_de);
  double f = 0.0;
  if (phase_ == SfaPhase::first_press) {
    f = e_m > 0.0 ? k_de * e_m : 0.0;
  } else {
    const double spring = kv * e_m + offset_;
    if (e_m >= 0.0)
      f = spring;
    else if (p.extended)
      f = spring;  // the releasing line extended to its x-intercept (eq. 7)
    finished_ = e_m < 0.0 && f <= 0.0;
  }
  f = std::max(0.0, f);
  ++since_peak_;
  if ((phase_ == SfaPhase::first_press || phase_ == SfaPhase::pressing) && e_m > peak_e_) {
    peak_e_ = e_m;
    peak_f_ = f;
    since_peak_ = 0;
  }
  force_ = f;
  return f;
}

}  // namespace haptic::plugins::stabilizers
