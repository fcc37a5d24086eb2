#pragma once
// The monotonic clock of the real-time loop (internal to the driver).
#include <cstdint>

namespace haptic::realtime {

std::int64_t now_ns();
// Absolute sleep on the monotonic clock: the time spent in the tick does not
// accumulate as drift, as it would with a relative sleep.
void sleep_until_ns(std::int64_t t_ns);
// Real-time settings help but are never required: warns and goes on when
// refused (timer slack, memory locking, SCHED_FIFO).
void prepare_thread();

}  // namespace haptic::realtime
