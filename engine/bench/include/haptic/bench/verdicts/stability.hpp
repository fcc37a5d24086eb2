#pragma once
// The stability classifier: a pure function over the recorded signals of one
// contact phase (the operator means to stay in contact from the first touch
// at t_begin to t_end) that says whether it was rendered stably and, if not,
// which kind of instability it was. Definition: docs/metrics.md, "Stability".
//  1. Flights: runs of samples out of contact. A flight whose height (largest
//     |y - y at lift-off|) is below max(min_flight_height_counts * q,
//     min_flight_height_m) is flicker at the boundary and left to step 5.
//  2. Bounces: they died out when contact then held settled_min_s up to
//     t_end: for fewer than six flights (an impact) that is enough; six or
//     more must also have ended while the operator did the same thing (one
//     script segment, when given) from the first flight on. Otherwise they
//     decay when the contacts dissipate (the median restitution, lift-off
//     speed over the previous landing speed, is below 0.99) and the heights
//     fall: six or more by growth_limit from each third of the flights to
//     the next (a sustained bounce after a larger impact does not), fewer
//     from the first to the last; a single flight when it came back.
//     Neither: `bouncing`, even if they stopped once the operator changed
//     what it did (pressed harder).
//  3. The settled contact, from the last flight's end (or t_begin) +
//     settle_s, is cut into blocks of block_s (at least 4 samples); each
//     block's envelope is the peak-to-peak of y after removing the block's
//     least-squares parabola (the operator's voluntary motion).
//     growth = max(E_last, floor) / max(E_first, floor) over the first and
//     last thirds, floor = max(noise_floor_counts q, noise_floor_m).
//  4. `growing` when growth > growth_limit and E_last > max(2 floor, limit / 2);
//     `limit_cycle` when the last third's largest envelope exceeds
//     limit = max(max_peak_to_peak_counts q, min_peak_to_peak_m) and
//     growth >= 1 / growth_limit.
//  5. Felt vibration: the largest rms of the band-passed applied force
//     (felt_vibration.hpp) over chatter_min_s of the settled contact.
//     `force_chatter` when blocks louder than chatter_N follow each other for
//     chatter_min_s, unless they are the impact ringing down: they start
//     within settle_s of the settled contact, their rms falls by growth_limit
//     from the first to the last third, and the operator does the same thing
//     (one segment) throughout.
//  6. Settling time: from t_begin to the end of the last block of the phase
//     with an envelope above the limit, a band rms above settle_N or a
//     flight; NaN when the phase's last block is such a block.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "haptic/bench/metrics/felt_vibration.hpp"

namespace haptic::bench {

enum class Instability { none, growing, limit_cycle, bouncing, force_chatter, fault };

const char* to_string(Instability kind);

struct StabilityOptions {
  double encoder_step_m = 0.0;           // q of the device (0 = unquantized)
  double block_s = 0.1;                  // envelope block length
  double max_peak_to_peak_counts = 4.0;  // sustained oscillation tolerated, in encoder counts
  double min_peak_to_peak_m = 0.1e-3;    // ... and at least this much (for small or zero q)
  double growth_limit = 1.1;             // envelope (or bounce height) ratio beyond which it grows / decays
  double noise_floor_counts = 1.0;       // envelopes below the floor are quiet
  double noise_floor_m = 1e-6;
  double settle_s = 0.3;                 // the impact after the last flight, not judged for oscillation
  double settled_min_s = 0.5;            // contact held this long to the end: the bounces have ended
  double min_flight_height_counts = 2.0; // lower flights are flicker at the boundary
  double min_flight_height_m = 20e-6;
  // A contact dissipates when the median restitution is below this: 1 less
  // the speed estimates' resolution (a 5-sample slope of quantized position).
  double max_dissipative_restitution = 0.99;
  double chatter_N = FeltVibrationOptions{}.chatter_N;   // felt vibration of force chatter, N rms
  double chatter_min_s = 0.5;                             // ... sustained this long
  double settle_N = FeltVibrationOptions{}.detection_N;  // settled below this band rms, N
};

// One phase's signals, one value per tick. `in_contact` (1 = in contact) and
// `vibration_N` (band_force) may be empty: then contact or force is not
// judged; `segment` may be empty.
struct ContactSignals {
  std::span<const double> time_s;
  std::span<const double> position_m;  // along the contact normal (or the penetration)
  std::span<const double> in_contact;
  std::span<const double> vibration_N;
  std::span<const int> segment;  // the operator's script segment per tick (empty: unscripted)
};

struct Flight {
  double begin_s = 0, end_s = 0;  // first sample out of contact; first back in (t_end if not)
  double height_m = 0;            // largest |y - y at lift-off|
  bool returned = false;
  double lift_off_speed = 0, landing_speed = 0;  // |dy/dt| at its ends, m/s (0 for very short flights)
};

struct StabilityResult {
  Instability kind = Instability::none;
  bool stable() const { return kind == Instability::none; }
  std::size_t samples_out_of_contact = 0;
  std::vector<Flight> flights;          // the bounces (flicker left out)
  bool bounces_ended = true;           // contact held settled_min_s after the last flight
  bool bounces_ended_unaided = true;   // ... and the operator did the same thing throughout
  double bounce_decay_early = 0, bounce_decay_late = 0;  // middle / first and last / middle third (>= 6 flights)
  double bounce_restitution = 0;        // median lift-off / previous landing speed (NaN: unmeasured)
  double bounce_height_ratio = 0;       // last third / first third of the flights' heights (0 without 2)
  double settled_begin_s = 0;           // start of the judged settled contact
  double peak_to_peak_m = 0;            // largest envelope in the last third
  double peak_to_peak_counts = 0;       // peak_to_peak_m / q (0 when q = 0)
  double first_envelope_m = 0, last_envelope_m = 0, growth = 1;
  std::size_t blocks = 0;               // 0 when the settled contact was too short to judge
  double felt_vibration_N = 0;          // rms over the loudest chatter_min_s of the settled contact (NaN without)
  double chatter_begin_s = 0, chatter_end_s = 0;  // the chatter's stretch (force_chatter only)
  double settling_time_s = 0;           // NaN when still unsettled at t_end
  std::string reason;                   // one line: why this verdict
};

// Throws std::invalid_argument when the spans disagree in size or the window
// holds fewer than 6 samples.
StabilityResult classify_stability(const ContactSignals& signals, double t_begin_s, double t_end_s,
                                   const StabilityOptions& options = {});

// Time of the first sample with in_contact >= 0.5 (or +inf when none).
double first_contact_time(std::span<const double> time_s, std::span<const double> in_contact);

}  // namespace haptic::bench
