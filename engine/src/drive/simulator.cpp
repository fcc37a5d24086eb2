#include "haptic/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "haptic/errors.hpp"
#include "haptic/own_scheduler.hpp"
#include "haptic/percentile.hpp"
#include "realtime_clock.hpp"

namespace haptic {
namespace {

TimeStats time_stats(std::vector<double> samples_us) {
  TimeStats out;
  if (samples_us.empty()) return out;
  std::sort(samples_us.begin(), samples_us.end());
  out.p50_us = nearest_rank(samples_us, 0.50);
  out.p99_us = nearest_rank(samples_us, 0.99);
  out.p99_9_us = nearest_rank(samples_us, 0.999);
  out.max_us = samples_us.back();
  return out;
}

}  // namespace

// What the device's own scheduler thread needs to call step().
struct Simulator::Scheduled {
  Simulator* simulator;
  std::size_t max_ticks;
  std::atomic<bool> done{false};
};

Simulator::Simulator(std::unique_ptr<Rig> rig) : owned_(std::move(rig)), rig_(owned_.get()) {
  if (!rig_) throw Error("simulator: no rig");
  row_.resize(rig_->record_columns().size());
}

Simulator::Simulator(Rig& rig) : rig_(&rig) { row_.resize(rig_->record_columns().size()); }

Simulator::Simulator(Engine& engine) : owned_(std::make_unique<Rig>(Rig::of(engine))), rig_(owned_.get()) {
  row_.resize(rig_->record_columns().size());
}

Simulator::~Simulator() { finish(); }

ServoChannel& Simulator::channel() {
  if (!channel_) {
    if (rig_->size() > 1)
      throw Error("servo loop: a ServoChannel drives one engine; this rig has " + std::to_string(rig_->size()) +
                  " devices");
    channel_ = std::make_unique<ServoChannel>();
  }
  return *channel_;
}

Recorder& Simulator::record(std::size_t max_rows) {
  recorder_ = std::make_unique<Recorder>(rig_->record_columns(), max_rows);
  return *recorder_;
}

void Simulator::observe(Observer observer) { observers_.push_back(std::move(observer)); }

void Simulator::measure_tick_cost(std::size_t max_samples) {
  tick_cost_us_.clear();
  tick_cost_us_.reserve(max_samples);
}

TimeStats Simulator::tick_cost() const { return time_stats(tick_cost_us_); }

double Simulator::nominal_period_s() const { return 1.0 / rig_->engine(0).device().info().rate_hz; }

void Simulator::start() {
  if (started_) return;
  rig_->start();
  started_ = true;
}

bool Simulator::stop_requested() const {
  return (options_ && options_->stop_requested && options_->stop_requested->load(std::memory_order_relaxed)) ||
         (channel_ && channel_->stop_requested());
}

double Simulator::measure_period(std::int64_t start_ns) {
  double period = nominal_period_s();
  if (last_start_ns_ != 0) {
    const double measured = static_cast<double>(start_ns - last_start_ns_) * 1e-9;
    if (errors_us_.size() < errors_us_.capacity()) errors_us_.push_back(std::abs(measured - period) * 1e6);
    period = measured;
  }
  last_start_ns_ = start_ns;
  return period;
}

bool Simulator::step(double period_s) {
  start();
  if (pending_advance_s_ > 0.0) rig_->advance(pending_advance_s_);
  pending_advance_s_ = period_s;
  if (stop_requested()) {
    if (rig_->running()) stopped_on_request_ = true;  // not after a fault
    rig_->emergency_stop("stop requested (signal or application)");
    return false;
  }
  // By the engine's clock, not by ticks: periods skipped after an overrun
  // still count, so a repetition never outruns the scene's script.
  if (options_ && options_->repeat_every_s > 0 && run_ticks_ != 0 &&
      rig_->engine(0).last().time_s + 0.5 * nominal_period_s() > options_->repeat_every_s) {
    try {
      rig_->engine(0).reset(options_->repeat_seed);
    } catch (...) {
      rig_->emergency_stop("the scene could not be reset to repeat it");
      return false;
    }
  }
  if (channel_) channel_->apply(rig_->engine(0));
  bool ok = false;
  if (tick_cost_us_.capacity() > tick_cost_us_.size()) {
    const std::int64_t t0 = realtime::now_ns();
    ok = rig_->tick(period_s);
    tick_cost_us_.push_back(static_cast<double>(realtime::now_ns() - t0) * 1e-3);
  } else {
    ok = rig_->tick(period_s);
  }
  if (!ok) return false;
  if (recorder_) {
    rig_->record_row(row_);
    recorder_->push(row_);
  }
  if (channel_) channel_->publish(rig_->engine(0));
  try {
    for (const auto& observer : observers_) observer(*rig_);
  } catch (...) {
    rig_->emergency_stop("an observer of the run threw");
    return false;
  }
  ++ticks_;
  ++run_ticks_;
  return true;
}

bool Simulator::step() { return step(nominal_period_s()); }

void Simulator::finish() noexcept {
  if (pending_advance_s_ > 0.0) rig_->advance(pending_advance_s_);
  pending_advance_s_ = 0.0;
  rig_->stop();
  if (channel_) {
    try {
      channel_->collect();
    } catch (...) {
    }
  }
}

bool Simulator::scheduler_tick(void* user) noexcept {
  auto& s = *static_cast<Scheduled*>(user);
  if (s.done.load(std::memory_order_relaxed)) return false;
  Simulator& sim = *s.simulator;
  bool more = false;
  try {
    more = sim.step(sim.measure_period(realtime::now_ns())) && sim.run_ticks_ < s.max_ticks;
  } catch (...) {
    sim.rig_->emergency_stop("the servo step threw");
  }
  if (!more) s.done.store(true, std::memory_order_release);
  return more;
}

void Simulator::run_fast(std::size_t max_ticks) {
  // As fast as possible: the simulated devices' clocks are the only clocks.
  const double period = nominal_period_s();
  while (run_ticks_ < max_ticks && step(period)) {
  }
}

void Simulator::run_scheduled(std::size_t max_ticks) {
  OwnScheduler& scheduler = *rig_->engine(0).device().own_scheduler();
  Scheduled context{this, max_ticks};
  scheduler.start_scheduler(&Simulator::scheduler_tick, &context);
  while (!context.done.load(std::memory_order_acquire)) {
    if (stop_requested()) {
      context.done.store(true);
      break;
    }
    if (channel_) channel_->collect();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  scheduler.stop_scheduler();
  if (stop_requested() && rig_->engine(0).running()) {
    stopped_on_request_ = true;
    rig_->engine(0).emergency_stop("stop requested (signal or application)");
  }
}

void Simulator::run_realtime(std::size_t max_ticks, RunReport& report) {
  realtime::prepare_thread();
  const auto period_ns = static_cast<std::int64_t>(std::llround(nominal_period_s() * 1e9));
  std::int64_t next = realtime::now_ns();
  std::size_t consecutive_overruns = 0;
  const auto spin_ns = static_cast<std::int64_t>(options_->spin_before_deadline_us * 1e3);
  for (;;) {
    // Sleep to just before the deadline, then spin the rest: wake-up
    // latency of the scheduler no longer adds to the period error.
    realtime::sleep_until_ns(next - spin_ns);
    while (realtime::now_ns() < next) {
    }
    if (!step(measure_period(realtime::now_ns())) || run_ticks_ >= max_ticks) break;
    next += period_ns;
    const std::int64_t after = realtime::now_ns();
    if (after > next) {
      // Overrun: skip the periods already missed instead of bursting ticks.
      ++report.period.overruns;
      const std::int64_t missed = (after - next) / period_ns + 1;
      report.period.skipped_periods += static_cast<std::size_t>(missed);
      next += missed * period_ns;
      if (++consecutive_overruns >= options_->max_consecutive_overruns) {
        rig_->emergency_stop("too many consecutive overruns of the servo period");
        break;
      }
    } else {
      consecutive_overruns = 0;
    }
  }
}

RunReport Simulator::run(const RunOptions& options) {
  RunReport report;
  const auto wall_start = std::chrono::steady_clock::now();
  Rig& rig = *rig_;
  if (rig.size() > 1) {
    if (options.repeat_every_s > 0)
      throw Error("servo loop: repeating a scene drives one engine; this rig has " + std::to_string(rig.size()) +
                  " devices");
    for (std::size_t i = 0; i < rig.size(); ++i)
      if (rig.engine(i).device().own_scheduler())
        throw Error("servo loop: device \"" + rig.name(i) +
                    "\" runs on its own scheduler (OpenHaptics), which drives one device; a rig of several "
                    "devices needs devices the engine's loop ticks");
  }
  start();  // first: an opened device may report another rate
  const double rate = rig.engine(0).device().info().rate_hz;
  for (std::size_t i = 1; i < rig.size(); ++i)
    if (rig.engine(i).device().info().rate_hz != rate) {
      rig.stop();
      throw Error("servo loop: device \"" + rig.name(i) + "\" runs at " +
                  std::to_string(rig.engine(i).device().info().rate_hz) + " Hz and \"" + rig.name(0) +
                  "\" at " + std::to_string(rate) + " Hz; one loop needs one rate");
    }
  const auto max_ticks = static_cast<std::size_t>(std::llround(options.duration_s * rate));
  options_ = &options;
  run_ticks_ = 0;
  last_start_ns_ = 0;
  stopped_on_request_ = false;
  errors_us_.clear();
  errors_us_.reserve(std::min(max_ticks, kMaxPeriodSamples) + 1);
  try {
    if (max_ticks == 0) {
      // nothing to run
    } else if (rig.engine(0).device().own_scheduler()) {
      run_scheduled(max_ticks);
    } else if (!options.realtime) {
      run_fast(max_ticks);
    } else {
      run_realtime(max_ticks, report);
    }
  } catch (...) {
    options_ = nullptr;
    finish();
    throw;
  }
  options_ = nullptr;
  report.ticks = run_ticks_;
  report.stop_reason = rig.fault();
  report.stopped_on_request = stopped_on_request_;
  finish();
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  report.simulated_s = static_cast<double>(report.ticks) / rate;
  report.period.ticks = report.ticks;
  static_cast<TimeStats&>(report.period) = time_stats(std::move(errors_us_));
  return report;
}

RunReport run(Engine& engine, const RunOptions& options) { return Simulator(engine).run(options); }
RunReport run(Rig& rig, const RunOptions& options) { return Simulator(rig).run(options); }

}  // namespace haptic
