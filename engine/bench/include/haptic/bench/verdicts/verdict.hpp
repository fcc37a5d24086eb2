#pragma once
// The stability verdict of a run: the contact phases of the operator, each
// judged by classify_stability (stability.hpp) on the penetration, the
// touching flag and the felt vibration of the applied force.
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "haptic/bench/metrics/contact_trace.hpp"
#include "haptic/bench/verdicts/stability.hpp"

namespace haptic::bench {

// A stretch in which the operator means to stay in contact, from its first
// touching tick (the impact is the classifier's business) to its end.
struct ContactPhase {
  double begin_s = 0, end_s = 0;
};

struct PhaseOptions {
  double min_length_s = 0.6;  // shorter phases are not judged (settle_s plus three 0.1 s blocks)
};

// - scripted hand (trace.operator_segment filled): every maximal run of
//   ticks whose segment is in `hold_segments` (the runner gives the script's
//   press, hold, cycles and drag segments and the index past the end, where
//   the reference holds still), from its first touching tick to its end;
// - otherwise: from the first contact to the end of the trace.
std::vector<ContactPhase> contact_phases(const ContactTrace& trace, const std::set<int>& hold_segments,
                                         const PhaseOptions& options = {});

struct RunVerdict {
  Instability kind = Instability::none;  // of the first unstable phase
  bool stable() const { return kind == Instability::none; }
  std::size_t phases = 0;                // judged
  std::string reason;                    // of the first unstable phase (else the first)
  double peak_to_peak_m = 0;             // largest over the phases (NaN without one)
  double peak_to_peak_counts = 0;
  double growth = 1;                     // of the reported phase
  double felt_vibration_N = 0;           // largest over the phases (NaN without one)
  double settling_time_s = 0;            // largest over the phases; NaN if one never settled
  std::size_t contact_losses = 0;        // bounces (flights above the flicker height), all phases
};

// `intent` is the operator segment per tick as the classifier sees it (a
// hold after a press counts as the press), or empty; `band_force_N` has one
// value per tick. Throws std::invalid_argument when the lengths differ.
RunVerdict judge_phases(const ContactTrace& trace, const std::vector<ContactPhase>& phases,
                        const std::vector<double>& band_force_N, const std::vector<int>& intent,
                        const StabilityOptions& options);

}  // namespace haptic::bench
