#pragma once
// Parameters of Successive Force Augmentation (seed §IV) and its extension
// (seed §VI), all SI. Built by the sfa and extended_sfa plugin factories.
#include <limits>

namespace haptic::plugins::stabilizers {

enum class OffsetUpdate {
  // Seed eqs. (4)-(5) read literally: the offset moves by +-alpha once, at the
  // first sample of each pressing path (slope k_p for that one sample).
  first_sample,
  // The other reading: the offset grows by (e(n) - e(n-1))*(k_p - k_v) on
  // every sample of a pressing path, so the whole path has slope k_p.
  every_sample,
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
  // bounce of the same touch, not a new contact from free space; it resumes
  // as SFA (k_v, no offset) instead of repeating the k_de first path, s.
  double free_space_time_s = 0.1;
};

}  // namespace haptic::plugins::stabilizers
