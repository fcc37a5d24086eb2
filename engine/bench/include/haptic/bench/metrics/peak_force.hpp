#pragma once
// Peak force against the device's limits.
#include <cstddef>

#include "haptic/bench/metrics/contact_trace.hpp"

namespace haptic::bench {

struct PeakForce {
  double peak_N = 0;             // largest |applied force| over the run
  double fraction_of_max = 0;    // peak_N / device peak force (0 when unknown)
  std::size_t saturated_ticks = 0;
};

// From the force vector when recorded, else from the normal force.
PeakForce peak_force(const ContactTrace& trace);

}  // namespace haptic::bench
