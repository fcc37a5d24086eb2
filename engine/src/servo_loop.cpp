#include "haptic/servo_loop.hpp"

#include "haptic/errors.hpp"

#include <sched.h>
#include <sys/prctl.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

namespace haptic {
namespace {

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Absolute sleep on the monotonic clock: the time spent in the tick does not
// accumulate as drift, as it would with a relative sleep.
void sleep_until_ns(std::int64_t t) {
  timespec ts{};
  ts.tv_sec = t / 1'000'000'000;
  ts.tv_nsec = t % 1'000'000'000;
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// Real-time settings help but are never required: warn and go on.
void prepare_realtime_thread() {
  // The default 50 us timer slack of normal threads shows up directly as
  // period error; ask for none.
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    std::fprintf(stderr, "haptic: warning: mlockall refused; page faults may delay ticks\n");
  sched_param param{};
  param.sched_priority = 80;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0)
    std::fprintf(stderr,
                 "haptic: warning: SCHED_FIFO refused (needs root, CAP_SYS_NICE or an rtprio "
                 "limit); running at normal priority\n");
}

void fill_percentiles(std::vector<double>& errors_us, PeriodStats& out) {
  if (errors_us.empty()) return;
  std::sort(errors_us.begin(), errors_us.end());
  auto at = [&](double q) {
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(errors_us.size())));
    return errors_us[std::min(rank == 0 ? 0 : rank - 1, errors_us.size() - 1)];
  };
  out.p50_us = at(0.50);
  out.p99_us = at(0.99);
  out.p99_9_us = at(0.999);
  out.max_us = errors_us.back();
}

// Everything one servo tick needs, shared by the three ways of driving it.
struct Loop {
  Rig& rig;
  const RunOptions& options;
  double nominal_s;
  std::size_t max_ticks;
  std::vector<double> row;
  std::vector<double> errors_us;  // reserved: push_back never allocates in the loop
  std::size_t ticks = 0;
  std::int64_t last_start_ns = 0;
  bool stopped_on_request = false;

  bool stop_requested() const {
    return (options.stop_requested && options.stop_requested->load(std::memory_order_relaxed)) ||
           (options.channel && options.channel->stop_requested());
  }

  // Measures the period since the previous tick (nominal for the first).
  double measure_period(std::int64_t start_ns) {
    double period = nominal_s;
    if (last_start_ns != 0) {
      period = static_cast<double>(start_ns - last_start_ns) * 1e-9;
      if (errors_us.size() < errors_us.capacity()) errors_us.push_back(std::abs(period - nominal_s) * 1e6);
    }
    last_start_ns = start_ns;
    return period;
  }

  // One tick at a boundary: commands, tick, log, publish. False = stop.
  bool step(double period_s) {
    if (stop_requested()) {
      if (rig.running()) stopped_on_request = true;  // not after a fault
      rig.emergency_stop("stop requested (signal or application)");
      return false;
    }
    // By the engine's clock, not by ticks: periods skipped after an overrun
    // still count, so a repetition never outruns the scene's script.
    if (options.repeat_every_s > 0 && ticks != 0 &&
        rig.engine(0).last().time_s + 0.5 * nominal_s > options.repeat_every_s) {
      try {
        rig.engine(0).reset(options.repeat_seed);
      } catch (...) {
        rig.emergency_stop("the scene could not be reset to repeat it");
        return false;
      }
    }
    if (options.channel) options.channel->apply(rig.engine(0));
    if (!rig.tick(period_s)) return false;
    if (options.recorder) {
      rig.record_row(row);
      options.recorder->push(row);
    }
    if (options.channel) options.channel->publish(rig.engine(0));
    ++ticks;
    return ticks < max_ticks;
  }
};

struct SchedulerContext {
  Loop* loop;
  std::atomic<bool> done{false};
};

// Called by a device's own scheduler thread (OpenHaptics) once per period.
bool scheduler_tick(void* user) noexcept {
  auto& c = *static_cast<SchedulerContext*>(user);
  if (c.done.load(std::memory_order_relaxed)) return false;
  Loop& loop = *c.loop;
  const bool more = loop.step(loop.measure_period(now_ns()));
  if (!more) c.done.store(true, std::memory_order_release);
  return more;
}

}  // namespace

RunReport run(Engine& engine, const RunOptions& options) {
  Rig rig = Rig::of(engine);
  return run(rig, options);
}

RunReport run(Rig& rig, const RunOptions& options) {
  RunReport report;
  const auto wall_start = std::chrono::steady_clock::now();
  if (rig.size() > 1) {
    if (options.repeat_every_s > 0)
      throw Error("servo loop: repeating a scene drives one engine; this rig has " + std::to_string(rig.size()) +
                  " devices");
    if (options.channel)
      throw Error("servo loop: a ServoChannel drives one engine; this rig has " + std::to_string(rig.size()) +
                  " devices");
    for (std::size_t i = 0; i < rig.size(); ++i)
      if (rig.engine(i).device().has_own_scheduler())
        throw Error("servo loop: device \"" + rig.name(i) +
                    "\" runs on its own scheduler (OpenHaptics), which drives one device; a rig of several "
                    "devices needs devices the engine's loop ticks");
  }
  rig.start();  // first: an opened device may report another rate
  Engine& engine = rig.engine(0);
  const double rate = engine.device().info().rate_hz;
  for (std::size_t i = 1; i < rig.size(); ++i)
    if (rig.engine(i).device().info().rate_hz != rate) {
      rig.stop();
      throw Error("servo loop: device \"" + rig.name(i) + "\" runs at " +
                  std::to_string(rig.engine(i).device().info().rate_hz) + " Hz and \"" + rig.name(0) +
                  "\" at " + std::to_string(rate) + " Hz; one loop needs one rate");
    }
  Loop loop{rig, options, 1.0 / rate,
            static_cast<std::size_t>(std::llround(options.duration_s * rate)),
            std::vector<double>(rig.record_columns().size()), {}};
  loop.errors_us.reserve(std::min(loop.max_ticks, kMaxPeriodSamples) + 1);
  Device& device = engine.device();
  if (loop.max_ticks == 0) {
    // nothing to run
  } else if (device.has_own_scheduler()) {
    SchedulerContext context{&loop};
    device.start_scheduler(&scheduler_tick, &context);
    while (!context.done.load(std::memory_order_acquire)) {
      if (loop.stop_requested()) {
        context.done.store(true);
        break;
      }
      if (options.channel) options.channel->collect();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    device.stop_scheduler();
    if (loop.stop_requested() && engine.running()) {
      loop.stopped_on_request = true;
      engine.emergency_stop("stop requested (signal or application)");
    }
  } else if (!options.realtime) {
    // As fast as possible: the simulated devices' clocks are the only clocks.
    while (loop.step(loop.nominal_s)) rig.advance(loop.nominal_s);
    rig.advance(loop.nominal_s);
  } else {
    prepare_realtime_thread();
    const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / rate));
    std::int64_t next = now_ns();
    std::size_t consecutive_overruns = 0;
    const auto spin_ns = static_cast<std::int64_t>(options.spin_before_deadline_us * 1e3);
    for (;;) {
      // Sleep to just before the deadline, then spin the rest: wake-up
      // latency of the scheduler no longer adds to the period error.
      sleep_until_ns(next - spin_ns);
      while (now_ns() < next) {
      }
      const double period = loop.measure_period(now_ns());
      const bool more = loop.step(period);
      rig.advance(period);
      if (!more) break;
      next += period_ns;
      const std::int64_t after = now_ns();
      if (after > next) {
        // Overrun: skip the periods already missed instead of bursting ticks.
        ++report.period.overruns;
        const std::int64_t missed = (after - next) / period_ns + 1;
        report.period.skipped_periods += static_cast<std::size_t>(missed);
        next += missed * period_ns;
        if (++consecutive_overruns >= options.max_consecutive_overruns) {
          rig.emergency_stop("too many consecutive overruns of the servo period");
          break;
        }
      } else {
        consecutive_overruns = 0;
      }
    }
  }
  report.ticks = loop.ticks;
  report.stop_reason = rig.fault();
  report.stopped_on_request = loop.stopped_on_request;
  rig.stop();
  if (options.channel) options.channel->collect();
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  report.simulated_s = static_cast<double>(report.ticks) / rate;
  report.period.ticks = report.ticks;
  fill_percentiles(loop.errors_us, report.period);
  return report;
}

}  // namespace haptic
