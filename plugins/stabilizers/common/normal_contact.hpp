#pragma once
// One contact seen as a 1-D problem along its normal: penetration e (m, > 0
// inside), its rate (m/s, > 0 while pressing in) and a scalar force f (N,
// > 0 pushes the device out along the normal).
#include <algorithm>

#include "haptic/collision.hpp"
#include "haptic/device.hpp"

namespace haptic::plugins::stabilizers {

// de/dt from the device's measured velocity: moving against the outward
// normal deepens the penetration.
inline double penetration_rate(const Contact& c, const DeviceState& d) noexcept {
  return -c.normal_world.dot(d.velocity_m_per_s);
}

// The plain spring-damper of a material, unilateral (never pulls), 0 outside.
inline double spring_damper_force(double e_m, double e_rate_m_per_s, double k_N_per_m,
                                  double b_N_s_per_m) noexcept {
  if (e_m <= 0.0) return 0.0;
  return std::max(0.0, k_N_per_m * e_m + b_N_s_per_m * e_rate_m_per_s);
}

}  // namespace haptic::plugins::stabilizers
