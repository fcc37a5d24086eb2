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

double SfaContact::step(const SfaParameters& p, double e_m, double k_de) noexcept {
  const double kv = p.kv_N_per_m;
  const bool augment = k_de > kv;  // SFA only raises a stiffness above k_v
  const double de = e_m - e_prev_;
  const PathDetector::Event event = detector_.update(e_m);

  if (event == PathDetector::Event::release_start) {
    // End of a pressing path: the stiffness comparator samples k_d at the
    // deepest point, from the original boundary.
    if (peak_e_ > 0.0) {
      kd_ = peak_f_ / peak_e_;
      kd_known_ = true;
    } else if (peak_f_ > 0.0) {
      // Pushing while outside the original boundary (extended SFA's shifted
      // boundary): stiffer than any k_de, so the offset must come down.
      kd_ = std::numeric_limits<double>::infinity();
      kd_known_ = true;
    }
    if (phase_ == SfaPhase::first_press) {
      // Continue the force: the releasing line k_v*e + dO passes through
      // the last pressing point (e_i, k_de*e_i).
      offset_ = std::clamp(peak_f_ - kv * peak_e_, 0.0, p.max_offset_N);
    }
    shifted_boundary_ = kv > 0.0 ? (kv * peak_e_ - peak_f_) / kv : 0.0;
    phase_ = SfaPhase::releasing;
    sign_ = 0;
  } else if (event == PathDetector::Event::press_start) {
    phase_ = SfaPhase::pressing;
    ++paths_;
    peak_e_ = -std::numeric_limits<double>::infinity();
    sign_ = 0;
    last_alpha_ = 0.0;
    if (kd_known_ && augment) {
      sign_ = kd_ <= k_de ? 1 : -1;
      const double rise = p.offset_update == OffsetUpdate::first_sample ? de : e_m - detector_.origin();
      const double alpha = rise * (p.kp_N_per_m - kv);
      const double before = offset_;
      add_offset(p, sign_ * alpha);
      last_alpha_ = offset_ - before;
      ++updates_;
    }
  } else if (phase_ == SfaPhase::pressing && sign_ != 0 && p.offset_update == OffsetUpdate::every_sample) {
    add_offset(p, sign_ * de * (p.kp_N_per_m - kv));
  }

  e_prev_ = e_m;
  return render(p, e_m, k_de);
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
  if ((phase_ == SfaPhase::first_press || phase_ == SfaPhase::pressing) && e_m > peak_e_) {
    peak_e_ = e_m;
    peak_f_ = f;
  }
  force_ = f;
  return f;
}

}  // namespace haptic::plugins::stabilizers
