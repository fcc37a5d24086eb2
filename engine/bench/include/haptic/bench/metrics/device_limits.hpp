#pragma once
// Where the device, not the rendered wall, decided what the hand felt: a run
// that sits on the force limit, or that the hand pushed through the object.
// Such a run can be stable by the classifier and still not render its wall
// (docs/metrics.md, "Device limits"); its verdict carries these flags.
#include <span>
#include <string>
#include <vector>

#include "haptic/bench/metrics/contact_trace.hpp"

namespace haptic::bench {

struct DeviceLimitOptions {
  // Longer than a reaction to a touch (about 0.15-0.2 s, docs/metrics.md):
  // a hand feels a wall that keeps giving way, not a clipped peak.
  double sustained_s = 0.2;
  // The softest line a stabilizer renders in contact, as a share of the
  // device's critical stiffness 2 b_m / T (seed eq. 1; SFA's k_v = 0.8 k_p).
  double softest_share_of_critical = 0.8;
};

struct DeviceLimits {
  double limited_s = 0;          // time in contact with the force clamped (peak or continuous limit), s
  double deepest_m = 0;          // largest penetration, m
  double through_depth_m = 0;    // the depth beyond which the hand is through the object, m (0 = unknown)
  bool force_limited = false;    // limited_s >= sustained_s
  bool through_object = false;   // deepest_m > through_depth_m
  std::vector<std::string> flags() const;  // "force_limited", "through_object"
};

// `desired_stiffness` per object (N/m): the softer of the object's wall and
// the softest rendered line sets the depth at which even the device's peak
// force cannot push the hand back out: F_peak / min(K, 0.8 * 2 b_m / T).
DeviceLimits device_limits(const ContactTrace& trace, std::span<const double> desired_stiffness,
                           const DeviceLimitOptions& options = {});

}  // namespace haptic::bench
