#pragma once
// Runs an engine (or a rig of several) for a duration: as fast as possible (simulated devices), in
// real time on the monotonic clock, or driven by the device's own scheduler.
#include <atomic>
#include <cstddef>
#include <string>

#include <boost/config.hpp>

#include "haptic/engine.hpp"
#include "haptic/recorder.hpp"
#include "haptic/rig.hpp"
#include "haptic/servo_channel.hpp"

namespace haptic {

struct PeriodStats {
  double p50_us = 0.0, p99_us = 0.0, p99_9_us = 0.0, max_us = 0.0;  // |period - nominal|
  std::size_t overruns = 0;      // ticks that started a whole period late
  std::size_t skipped_periods = 0;
  std::size_t ticks = 0;
};

struct RunOptions {
  double duration_s = 10.0;
  bool realtime = false;       // false: simulate as fast as possible
  Recorder* recorder = nullptr;
  std::size_t max_consecutive_overruns = 10;  // then stop with zero force
  // Real time: sleep until this long before each deadline, then spin (costs
  // this much CPU per period, removes the scheduler's wake-up latency).
  double spin_before_deadline_us = 30.0;
  // Set by another thread or a signal handler: the loop zeroes the force and
  // stops at the next tick.
  const std::atomic<bool>* stop_requested = nullptr;
  // Commands from application threads, applied at tick boundaries, and the
  // latest tick published back (optional).
  ServoChannel* channel = nullptr;
  // One engine: every `repeat_every_s` of run time the engine is reset with
  // `repeat_seed` (device, proxy, stabilizer state; a swapped stabilizer and
  // changed materials stay), so a simulated hand's script plays again. 0 =
  // never. The reset runs on the servo thread between two ticks; it is for
  // simulated devices, whose reset is not held to the tick's no-allocation rule.
  double repeat_every_s = 0.0;
  std::uint64_t repeat_seed = 0;
};

// Period statistics cover at most this many ticks (the first ones): a run
// without end must not grow its memory.
inline constexpr std::size_t kMaxPeriodSamples = 1'000'000;

struct RunReport {
  std::size_t ticks = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  PeriodStats period;
  std::string stop_reason;  // "" when the duration elapsed
  bool stopped_on_request = false;  // a stop request (not a fault) ended the run
};

BOOST_SYMBOL_VISIBLE RunReport run(Engine& engine, const RunOptions& options);
// Several devices at one period, ticked in the rig's order (all of them
// simulated or all ticked by this loop: a device with its own scheduler
// runs alone). The channel, when given, needs a rig of one.
BOOST_SYMBOL_VISIBLE RunReport run(Rig& rig, const RunOptions& options);

}  // namespace haptic
