#pragma once
// The stability classifier: a pure function over a recorded signal that
// decides whether a contact was rendered stably while the operator held it.
// Definition (docs/metrics.md, "Stability"):
//  1. The hold window [t_begin, t_end] is cut into consecutive blocks of
//     block_s (at least 3 blocks; shorter windows use a third of their length).
//  2. In each block the position along the contact normal is detrended by
//     the line through the means of the block's two halves; the block's
//     envelope e_k is the peak-to-peak of the residual (m). The operator's
//     slow drift is removed, oscillation stays.
//  3. E_first, E_last: mean envelope of the first and of the last third of the
//     blocks; growth = max(E_last, floor) / max(E_first, floor), with
//     floor = max(noise_floor_counts * q, noise_floor_m).
//  4. peak_to_peak = the largest envelope in the last third; limit =
//     max(max_peak_to_peak_counts * q, min_peak_to_peak_m).
//  5. Unstable when any of: contact was lost inside the window (in_contact
//     < 0.5 on any sample, when given); the oscillation is sustained above the
//     limit (peak_to_peak > limit and growth >= 1 / growth_limit); or it grows
//     (growth > growth_limit and E_last > 2 * floor). Stable otherwise.
#include <cstddef>
#include <span>
#include <string>

namespace haptic::bench {

enum class StabilityVerdict { stable, unstable };

const char* to_string(StabilityVerdict verdict);

struct StabilityOptions {
  double encoder_step_m = 0.0;           // q of the device (0 = unquantized)
  double block_s = 0.1;                  // envelope block length
  double max_peak_to_peak_counts = 4.0;  // sustained oscillation tolerated, in encoder counts
  double min_peak_to_peak_m = 0.1e-3;    // ... and at least this much (for small or zero q)
  double growth_limit = 1.1;             // envelope ratio beyond which it grows / decays
  double noise_floor_counts = 1.0;       // envelopes below the floor are quiet
  double noise_floor_m = 1e-6;
};

struct StabilityResult {
  StabilityVerdict verdict = StabilityVerdict::stable;
  bool lost_contact = false;
  std::size_t samples_out_of_contact = 0;
  double peak_to_peak_m = 0.0;       // largest envelope in the last third
  double peak_to_peak_counts = 0.0;  // peak_to_peak_m / q (0 when q = 0)
  double first_envelope_m = 0.0;     // E_first
  double last_envelope_m = 0.0;      // E_last
  double growth = 1.0;
  std::size_t blocks = 0;
  std::string reason;  // one line: why this verdict
};

// `time_s` and `position_m` (measured position along the contact normal, or
// penetration) have one value per tick; `in_contact` is empty (not checked)
// or has one value per tick (1 = in contact). Throws std::invalid_argument
// when the spans disagree in size or the window holds fewer than 6 samples.
StabilityResult classify_stability(std::span<const double> time_s, std::span<const double> position_m,
                                   std::span<const double> in_contact, double t_begin_s, double t_end_s,
                                   const StabilityOptions& options = {});

// Time of the first sample with in_contact >= 0.5 (or +inf when none).
double first_contact_time(std::span<const double> time_s, std::span<const double> in_contact);

}  // namespace haptic::bench
