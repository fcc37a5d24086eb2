#pragma once
// Felt vibration: the part of the applied force that a hand holding the
// handle feels as vibration rather than as force (docs/metrics.md, "Felt
// vibration", with the sources of the band and the thresholds).
//
// The applied force vector is band-passed per axis by a 4th-order Butterworth
// high-pass at `low_Hz` (below it the hand feels force and follows it with
// the arm) and, when `high_Hz` is below 0.45 of the servo rate, a 4th-order
// low-pass there; the felt vibration of a stretch of ticks is the rms of the
// band-passed vector's magnitude, N.
#include <cstddef>
#include <span>
#include <vector>

#include "haptic/bench/metrics/contact_trace.hpp"

namespace haptic::bench {

struct FeltVibrationOptions {
  double low_Hz = 20.0;    // force/vibration boundary (kinesthetic bandwidth 20-30 Hz)
  double high_Hz = 1000.0; // Pacinian range; above 0.45 of the rate no low-pass is applied
  // Detection threshold of a stylus held in a pen grip, N rms (about 0.01 N
  // at 10-20 Hz, falling towards 160 Hz). Used for the settling time.
  double detection_N = 0.01;
  // Sustained felt vibration above this is force chatter, N rms: 10 dB above
  // the detection threshold (a clearly felt buzz).
  double chatter_N = 0.03;
};

// Per tick, the magnitude of the band-passed applied force, N. Uses the
// force vector (force_x/y/z_N) when the trace has it, else force_N.
std::vector<double> band_force(const ContactTrace& trace, const FeltVibrationOptions& options = {});

// The part of a signal below `cutoff_Hz` (what the hand feels as force, not
// vibration): a 2nd-order Butterworth low-pass run forwards and backwards
// (zero phase, 4th-order magnitude), started at rest on the first value.
// Each run of finite values is filtered on its own; NaN stays NaN.
std::vector<double> kinesthetic_part(const std::vector<double>& values, double period_s, double cutoff_Hz);

// rms of band_force over [begin, end), N (NaN when empty).
double band_rms(std::span<const double> band_force_N, std::size_t begin, std::size_t end);

}  // namespace haptic::bench
