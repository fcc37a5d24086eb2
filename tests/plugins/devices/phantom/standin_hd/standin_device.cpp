#include "standin_device.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

namespace standin {

StandinDevice& StandinDevice::instance() {
  static StandinDevice* device = new StandinDevice;  // lives for the process
  return *device;
}

StandinDevice::StandinDevice() { reset(); }

void StandinDevice::reset() {
  stop_scheduler();
  std::lock_guard lock(mutex);
  // A Phantom Premium 1.5's nominal figures (vendor data sheet).
  device_name = "Default PHANToM";
  const char* wanted = std::getenv("HAPTIC_STANDIN_HD_RELEASE");
  release = wanted && *wanted ? wanted : "3.30";  // the headers' numbering: HD_VERSION_MINOR_NUMBER 30
  release_set = true;
  max_force_N = 8.5;
  continuous_force_N = 1.4;
  max_stiffness_N_per_mm = 3.5;
  max_damping_N_s_per_mm = 0.005;
  rates_hz = {500, 1000, 2000};
  calibration_styles = HD_CALIBRATION_ENCODER_RESET;
  calibration_status = HD_CALIBRATION_OK;
  updates_needed = 0;
  mass_kg = 0.1;
  damping_N_s_per_m = 1.0;
  external_N = {0, 0, 0};
  frozen = false;
  backend = nullptr;
  hold_until_servo = false;
  free_running = false;
  buttons = 0;
  open = false;
  handle = 0;
  force_output = false;
  clamping = false;
  frame_depth = 0;
  position_m = {0, 0, 0};
  velocity_m_per_s = {0, 0, 0};
  commanded_N = {0, 0, 0};
  output_N = {0, 0, 0};
  errors.clear();
  pending_error = HD_SUCCESS;
  pending_after_frames = 0;
  pending_rate_error = HD_SUCCESS;
  calibration_updates = 0;
  frames = 0;
  rate_hz = 1000;
  callbacks.clear();
  callbacks.reserve(kMaxCallbacks);  // no allocation in the scheduler's ticks
  // Above 2^32 on purpose: a driver that keeps the handle in 32 bits
  // unschedules the wrong callback (or none).
  next_handle = 0x100000000UL + 7;
  last_priority = 0;
  ticks = 0;
}

bool StandinDevice::add_callback(const Callback& c) {
  if (callbacks.size() >= kMaxCallbacks) return false;
  // After every callback of the same or higher priority: stable order.
  auto at = std::find_if(callbacks.begin(), callbacks.end(),
                         [&](const Callback& x) { return x.priority < c.priority; });
  callbacks.insert(at, c);
  return true;
}

void StandinDevice::push_error(HDerror code, int internal) {
  errors.push_back(HDErrorInfo{code, internal, handle});
  if (errors.size() > 64) errors.pop_front();
}

HDErrorInfo StandinDevice::pop_error() {
  if (errors.empty()) return HDErrorInfo{HD_SUCCESS, 0, handle};
  const HDErrorInfo e = errors.front();
  errors.pop_front();
  return e;
}

// Commits the frame's force: what the motors output until the next frame.
void StandinDevice::end_frame_commit() {
  ++frames;
  if (pending_error != HD_SUCCESS) {
    if (pending_after_frames == 0) {
      push_error(pending_error, 1);
      pending_error = HD_SUCCESS;
      force_output = false;  // like the real device: a fault switches forces off
    } else {
      --pending_after_frames;
    }
  }
  std::array<double, 3> f = commanded_N;
  const double norm = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  if (norm > max_force_N) {
    if (clamping) {
      for (double& c : f) c *= max_force_N / norm;
    } else if (force_output) {
      push_error(HD_EXCEEDED_MAX_FORCE, 2);
      force_output = false;
    }
  }
  output_N = force_output ? f : std::array<double, 3>{0, 0, 0};
}

void StandinDevice::sample_backend() {
  if (!backend) return;
  haptic::DeviceState st;
  backend->read(st);
  for (int i = 0; i < 3; ++i) {
    position_m[i] = st.position_m[i];
    velocity_m_per_s[i] = st.velocity_m_per_s[i];
  }
}

void StandinDevice::step(double dt_s) {
  if (backend) {
    // Once per tick, so a delay line in the backend sees one sample per period.
    backend->write(Eigen::Vector3d(output_N[0], output_N[1], output_N[2]));
    if (haptic::Simulation* simulation = backend->simulation()) simulation->advance(dt_s);
    return;
  }
  if (frozen) return;
  for (int i = 0; i < 3; ++i) {
    // Semi-implicit Euler: velocity first, then position with the new velocity.
    const double a = (output_N[i] + external_N[i] - damping_N_s_per_m * velocity_m_per_s[i]) / mass_kg;
    velocity_m_per_s[i] += a * dt_s;
    position_m[i] += velocity_m_per_s[i] * dt_s;
  }
}

void StandinDevice::start_scheduler() {
  if (running.exchange(true)) return;
  thread = std::thread([this] { run_scheduler(); });
  scheduler_thread_id = thread.get_id();  // callers hold `mutex`
}

void StandinDevice::stop_scheduler() {
  if (!running.exchange(false)) return;
  if (thread.joinable()) thread.join();
  std::lock_guard lock(mutex);
  scheduler_thread_id = {};
  // Release anyone still waiting for a synchronous callback.
  for (auto& c : callbacks)
    if (c.synchronous) *c.done = true;
  callbacks.erase(std::remove_if(callbacks.begin(), callbacks.end(),
                                 [](const Callback& c) { return c.synchronous; }),
                  callbacks.end());
  sync_done.notify_all();
}

void StandinDevice::tick() {
  std::lock_guard lock(mutex);
  ticks.fetch_add(1);
  // A snapshot, without allocating (callbacks may unschedule each other);
  // `callbacks` is kept sorted by priority, highest first (see add_callback).
  std::array<Callback, kMaxCallbacks> pending;
  const std::size_t n = std::min(callbacks.size(), pending.size());
  std::copy_n(callbacks.begin(), n, pending.begin());
  for (std::size_t i = 0; i < n; ++i) {
    const Callback& c = pending[i];
    auto it = std::find_if(callbacks.begin(), callbacks.end(),
                           [&](const Callback& x) { return x.handle == c.handle; });
    if (it == callbacks.end()) continue;
    const HDCallbackCode code = c.function(c.data);
    if (frame_depth != 0) {  // a callback left a frame open: close it for it
      frame_depth = 0;
      push_error(HD_FRAME_ERROR);
      end_frame_commit();
    }
    if (code == HD_CALLBACK_DONE) {
      it = std::find_if(callbacks.begin(), callbacks.end(),
                        [&](const Callback& x) { return x.handle == c.handle; });
      if (it != callbacks.end()) {
        if (it->synchronous) *it->done = true;
        callbacks.erase(it);
      }
    }
  }
  // The force committed in this tick acts until the next one (zero-order
  // hold), as the engine's own loop does: read, write, advance.
  bool servo_running = false;
  for (const Callback& c : callbacks) servo_running = servo_running || !c.synchronous;
  if (servo_running || !hold_until_servo) step(1.0 / static_cast<double>(rate_hz));
  sync_done.notify_all();
}

void StandinDevice::run_scheduler() {
  using Clock = std::chrono::steady_clock;
  auto next = Clock::now();
  while (running.load()) {
    unsigned long rate;
    bool fast;
    {
      std::lock_guard lock(mutex);
      rate = rate_hz;
      fast = free_running;
    }
    tick();
    if (fast) {
      std::this_thread::yield();
      continue;
    }
    next += std::chrono::nanoseconds(1'000'000'000 / rate);
    const auto now = Clock::now();
    if (next < now - std::chrono::milliseconds(20)) next = now;  // far behind: do not burst
    std::this_thread::sleep_until(next);
  }
}

}  // namespace standin
