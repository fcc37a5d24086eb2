#include "haptic/servo_loop.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

namespace haptic {
namespace {

using Clock = std::chrono::steady_clock;

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void sleep_until_ns(std::int64_t t) {
  timespec ts{};
  ts.tv_sec = t / 1'000'000'000;
  ts.tv_nsec = t % 1'000'000'000;
  // Absolute sleep on the monotonic clock: no drift from the time spent in
  // the tick, unlike a relative sleep.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// Real-time niceties that help but are never required: warn and go on.
void prepare_realtime_thread() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    std::fprintf(stderr, "haptic: warning: mlockall refused; page faults may delay ticks\n");
  sched_param param{};
  param.sched_priority = 80;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0)
    std::fprintf(stderr,
                 "haptic: warning: SCHED_FIFO refused (run as root or grant CAP_SYS_NICE / "
                 "rtprio); running at normal priority\n");
}

void percentiles(std::vector<double>& errors_us, PeriodStats& out) {
  if (errors_us.empty()) return;
  std::sort(errors_us.begin(), errors_us.end());
  auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(errors_us.size())) - 1);
    return errors_us[std::min(i, errors_us.size() - 1)];
  };
  out.p50_us = at(0.50);
  out.p99_us = at(0.99);
  out.p99_9_us = at(0.999);
  out.max_us = errors_us.back();
}

bool stop_requested(const RunOptions& o) {
  return o.stop_requested && o.stop_requested->load(std::memory_order_relaxed);
}

struct LoopState {
  Engine* engine;
  const RunOptions* options;
  std::vector<double>* row;
  std::size_t ticks = 0;
  std::size_t max_ticks = 0;
  double nominal_s = 0.0;
  std::int64_t last_ns = 0;
  std::vector<double>* errors_us = nullptr;
  std::atomic<bool> done{false};
};

void record(LoopState& s) {
  if (s.options->recorder) {
    s.engine->record_row(*s.row);
    s.options->recorder->push(*s.row);
  }
}

// One tick driven by the device's own scheduler.
bool scheduler_tick(void* user) noexcept {
  auto& s = *static_cast<LoopState*>(user);
  if (s.done.load(std::memory_order_relaxed)) return false;
  if (stop_requested(*s.options)) {
    s.engine->emergency_stop("stop requested (signal or application)");
    s.done.store(true, std::memory_order_release);
    return false;
  }
  const std::int64_t t = now_ns();
  const double period = s.last_ns ? static_cast<double>(t - s.last_ns) * 1e-9 : s.nominal_s;
  if (s.last_ns && s.errors_us->size() < s.errors_us->capacity())
    s.errors_us->push_back(std::abs(period - s.nominal_s) * 1e6);
  s.last_ns = t;
  const bool ok = s.engine->tick(period);
  if (ok) record(s);
  if (!ok || ++s.ticks >= s.max_ticks) {
    s.done.store(true, std::memory_order_release);
    return false;
  }
  return true;
}

}  // namespace

RunReport run(Engine& engine, const RunOptions& options) {
  RunReport report;
  const double rate = engine.device().info().rate_hz;
  const double nominal_s = 1.0 / rate;
  const auto max_ticks = static_cast<std::size_t>(std::llround(options.duration_s * rate));
  std::vector<double> row(engine.record_columns().size());
  std::vector<double> errors_us;
  errors_us.reserve(max_ticks);
  const auto wall_start = Clock::now();

  engine.start();
  Device& device = engine.device();
  if (device.has_own_scheduler()) {
    LoopState s{&engine, &options, &row};
    s.max_ticks = max_ticks;
    s.nominal_s = nominal_s;
    s.errors_us = &errors_us;
    device.start_scheduler(&scheduler_tick, &s);
    while (!s.done.load(std::memory_order_acquire)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    device.stop_scheduler();
    report.ticks = s.ticks;
  } else if (!options.realtime) {
    for (std::size_t i = 0; i < max_ticks; ++i) {
      if (stop_requested(options)) {
        engine.emergency_stop("stop requested (signal or application)");
        break;
      }
      if (!engine.tick(nominal_s)) break;
      if (options.recorder) {
        engine.record_row(row);
        options.recorder->push(row);
      }
      device.advance(nominal_s);
      ++report.ticks;
    }
  } else {
    prepare_realtime_thread();
    const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / rate));
    std::int64_t next = now_ns();
    std::int64_t last = next - period_ns;
    std::size_t consecutive_overruns = 0;
    for (std::size_t i = 0; i < max_ticks; ++i) {
      sleep_until_ns(next);
      if (stop_requested(options)) {
        engine.emergency_stop("stop requested (signal or application)");
        break;
      }
      const std::int64_t start = now_ns();
      const double period = static_cast<double>(start - last) * 1e-9;
      if (i > 0) errors_us.push_back(std::abs(period - nominal_s) * 1e6);
      last = start;
      if (!engine.tick(period)) break;
      if (options.recorder) {
        engine.record_row(row);
        options.recorder->push(row);
      }
      device.advance(period);
      ++report.ticks;
      next += period_ns;
      const std::int64_t after = now_ns();
      if (after > next) {
        // Overrun: skip the periods already missed instead of bursting ticks.
        ++report.period.overruns;
        const std::int64_t missed = (after - next) / period_ns + 1;
        report.period.skipped_periods += static_cast<std::size_t>(missed);
        next += missed * period_ns;
        if (++consecutive_overruns >= options.max_consecutive_overruns) {
          engine.emergency_stop("too many consecutive overruns of the servo period");
          break;
        }
      } else {
        consecutive_overruns = 0;
      }
    }
  }
  report.stop_reason = engine.fault();
  engine.stop();
  report.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  report.simulated_s = static_cast<double>(report.ticks) * nominal_s;
  report.period.ticks = report.ticks;
  percentiles(errors_us, report.period);
  return report;
}

}  // namespace haptic
