#pragma once
// The driver: the one place a rig is stepped in a loop. Every client (the
// CLI's run, the benchmark's runs, the soak, the tick-cost measure, Python,
// an embedding application) drives a rig through a Simulator.
//
// Like Drake's Simulator over a System and its Context, it holds the rig
// (the engines and their state) and what the run needs around it: the
// servo channel other threads talk through, the per-tick recorder and the
// observers. One step of one servo period:
//
//   advance the simulated devices by the previous step's period
//     (the force written then held: zero-order hold)
//   stop requested?         -> emergency stop, zero force, false
//   repeat due?             -> reset the engine with repeat_seed
//   channel: apply commands (swaps, materials, stop)
//   rig.tick(period)        (timed when measuring the tick cost)
//   recorder: push the row
//   channel: publish the tick
//   observers(rig)          (on the servo thread: must not allocate in real time)
//
// run() repeats step() for a duration, as fast as possible (simulated
// devices), in real time on the monotonic clock, or from the device's own
// scheduler (own_scheduler.hpp), and stops the rig at the end.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/config.hpp>

#include "haptic/engine.hpp"
#include "haptic/recorder.hpp"
#include "haptic/rig.hpp"
#include "haptic/servo_channel.hpp"

namespace haptic {

// Distribution of measured times, us (nearest rank, percentile.hpp).
struct TimeStats {
  double p50_us = 0.0, p99_us = 0.0, p99_9_us = 0.0, max_us = 0.0;
};

struct PeriodStats : TimeStats {  // |period - nominal|
  std::size_t overruns = 0;       // ticks that started a whole period late
  std::size_t skipped_periods = 0;
  std::size_t ticks = 0;
};

struct RunOptions {
  double duration_s = 10.0;
  bool realtime = false;  // false: simulate as fast as possible
  std::size_t max_consecutive_overruns = 10;  // then stop with zero force
  // Real time: sleep until this long before each deadline, then spin (costs
  // this much CPU per period, removes the scheduler's wake-up latency).
  double spin_before_deadline_us = 30.0;
  // Set by another thread or a signal handler: the loop zeroes the force and
  // stops at the next tick.
  const std::atomic<bool>* stop_requested = nullptr;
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
  std::string stop_reason;          // "" when the duration elapsed
  bool stopped_on_request = false;  // a stop request (not a fault) ended the run
};

class BOOST_SYMBOL_VISIBLE Simulator {
 public:
  using Observer = std::function<void(const Rig&)>;

  explicit Simulator(std::unique_ptr<Rig> rig);
  // Drives a rig or an engine it does not own (they must outlive it).
  explicit Simulator(Rig& rig);
  explicit Simulator(Engine& engine);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  Rig& rig() { return *rig_; }
  const Rig& rig() const { return *rig_; }

  // What a run has around the rig; set up before the first step.
  // The channel to the servo thread (created on first use; a rig of one).
  ServoChannel& channel();
  bool has_channel() const { return channel_ != nullptr; }
  // A per-tick log of the rig's record_columns(), at most max_rows rows.
  Recorder& record(std::size_t max_rows);
  Recorder* recorder() { return recorder_.get(); }
  // The log, for the caller to keep after the simulator is gone.
  std::unique_ptr<Recorder> take_recorder() { return std::move(recorder_); }
  const Recorder* recorder() const { return recorder_.get(); }
  // Called after every tick that succeeded.
  void observe(Observer observer);
  // Times every rig.tick() (the compute of one servo tick, without the
  // device's physics), for at most max_samples ticks.
  void measure_tick_cost(std::size_t max_samples);
  TimeStats tick_cost() const;

  // Starts the rig (once; may throw DeviceError).
  void start();
  // One servo period, in the order above. Starts the rig on the first call.
  // False once the rig has stopped (fault, end of input, stop request).
  bool step(double period_s);
  bool step();  // the nominal period of the first device
  // Steps for options.duration_s, then stops the rig. Throws Error for a rig
  // it cannot drive that way (several devices with a channel, a repeat or
  // their own scheduler; devices at different rates).
  RunReport run(const RunOptions& options);
  // Applies the last step's pending advance, stops the rig (zero force) and
  // deletes stabilizers retired through the channel. Idempotent.
  void finish() noexcept;

  std::size_t ticks() const { return ticks_; }
  double nominal_period_s() const;

 private:
  struct Scheduled;
  static bool scheduler_tick(void* user) noexcept;
  bool stop_requested() const;
  double measure_period(std::int64_t start_ns);
  void run_fast(std::size_t max_ticks);
  void run_realtime(std::size_t max_ticks, RunReport& report);
  void run_scheduled(std::size_t max_ticks);

  std::unique_ptr<Rig> owned_;
  Rig* rig_ = nullptr;
  std::unique_ptr<ServoChannel> channel_;
  std::unique_ptr<Recorder> recorder_;
  std::vector<double> row_;
  std::vector<Observer> observers_;
  std::vector<double> tick_cost_us_;  // reserved: push_back never allocates in the loop
  std::vector<double> errors_us_;     // period errors of the current run, reserved
  const RunOptions* options_ = nullptr;  // the current run's, during run()
  std::size_t ticks_ = 0;
  std::size_t run_ticks_ = 0;
  std::int64_t last_start_ns_ = 0;
  double pending_advance_s_ = 0.0;
  bool started_ = false;
  bool stopped_on_request_ = false;
};

// Shorthands for a run of an engine or rig the caller owns.
BOOST_SYMBOL_VISIBLE RunReport run(Engine& engine, const RunOptions& options);
BOOST_SYMBOL_VISIBLE RunReport run(Rig& rig, const RunOptions& options);

}  // namespace haptic
