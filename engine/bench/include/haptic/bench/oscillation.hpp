#pragma once
// Oscillation peak-to-peak and the stability verdict of a run: the hold
// windows of the operator, each judged by classify_stability (stability.hpp).
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "haptic/bench/contact_trace.hpp"
#include "haptic/bench/stability.hpp"

namespace haptic::bench {

struct HoldWindow {
  double begin_s = 0, end_s = 0;
};

struct HoldWindowOptions {
  double settle_s = 0.3;       // skipped at the start of each scripted contact phase
  double min_length_s = 0.3;   // shorter holds are not judged
  double push_settle_s = 0.5;  // unscripted operator: judged from first contact + this
};

// Windows where the operator means to stay in contact, holding still or
// moving slowly:
// - scripted hand (trace.operator_segment filled): every maximal run of
//   ticks whose segment is in `hold_segments` (the runner gives the script's
//   press, hold, cycles and drag segments and the index past the end, where
//   the reference holds still), from its first touching tick + settle_s
//   (the impact) to its end, kept when at least min_length_s long;
// - otherwise: from the first contact + push_settle_s to the end.
std::vector<HoldWindow> hold_windows(const ContactTrace& trace, const std::set<int>& hold_segments,
                                     const HoldWindowOptions& options = {});

struct OscillationResult {
  bool stable = true;
  std::size_t windows = 0;
  double peak_to_peak_m = 0;       // largest over the windows (NaN without a window)
  double peak_to_peak_counts = 0;  // / encoder step (0 when unquantized)
  double growth = 1;               // envelope ratio of the worst window
  std::string reason;              // of the worst window (the first unstable one)
};

OscillationResult oscillation(const ContactTrace& trace, const std::vector<HoldWindow>& windows,
                              const StabilityOptions& options);

}  // namespace haptic::bench
