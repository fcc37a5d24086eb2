#pragma once
// Shared by the phantom tests: the stand-in's hooks (reached through the very
// file the plugin loads), device settings, an engine-free servo probe.
// Include after the plugin's headers: standin_hd.h #defines the HD names.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include <boost/dll/shared_library.hpp>

#include "phantom_device.hpp"
#include "standin_hd.h"

namespace haptic::test::phantom {

using haptic::plugins::phantom::PhantomDevice;

struct Standin {
#define STANDIN_HOOK(name) decltype(&::name) name = lib.get<std::remove_pointer_t<decltype(&::name)>>(#name)
  boost::dll::shared_library lib{HAPTIC_STANDIN_HD};
  STANDIN_HOOK(standin_reset);
  STANDIN_HOOK(standin_set_release);
  STANDIN_HOOK(standin_inject_error);
  STANDIN_HOOK(standin_inject_rate_error);
  STANDIN_HOOK(standin_set_calibration);
  STANDIN_HOOK(standin_set_calibration_styles);
  STANDIN_HOOK(standin_set_device_name);
  STANDIN_HOOK(standin_set_nominal);
  STANDIN_HOOK(standin_set_supported_rates);
  STANDIN_HOOK(standin_set_dynamics);
  STANDIN_HOOK(standin_set_state);
  STANDIN_HOOK(standin_set_buttons);
  STANDIN_HOOK(standin_freeze);
  STANDIN_HOOK(standin_set_free_running);
  STANDIN_HOOK(standin_hold_until_servo);
  STANDIN_HOOK(standin_attach_device);
  STANDIN_HOOK(standin_output_force);
  STANDIN_HOOK(standin_commanded_force);
  STANDIN_HOOK(standin_position);
  STANDIN_HOOK(standin_forces_enabled);
  STANDIN_HOOK(standin_clamping_enabled);
  STANDIN_HOOK(standin_device_open);
  STANDIN_HOOK(standin_scheduler_running);
  STANDIN_HOOK(standin_callbacks_scheduled);
  STANDIN_HOOK(standin_scheduler_rate);
  STANDIN_HOOK(standin_ticks);
  STANDIN_HOOK(standin_frames);
  STANDIN_HOOK(standin_calibration_updates);
  STANDIN_HOOK(standin_last_priority);
#undef STANDIN_HOOK

  Eigen::Vector3d output_force() {
    double f[3];
    standin_output_force(f);
    return {f[0], f[1], f[2]};
  }
  Eigen::Vector3d commanded_force() {
    double f[3];
    standin_commanded_force(f);
    return {f[0], f[1], f[2]};
  }
};

// The stand-in, loaded once per process and reset for each test.
inline Standin& fresh_standin() {
  static Standin* s = new Standin;  // stays loaded, like the plugin's copy
  s->standin_reset();
  return *s;
}

// Sets (or with null, unsets) an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    if (value) setenv(name, value, 1);
    else unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_) setenv(name_.c_str(), old_.c_str(), 1);
    else unsetenv(name_.c_str());
  }

 private:
  std::string name_, old_;
  bool had_ = false;
};

// HAPTIC_HD_LIBRARY pointing at the stand-in.
inline ScopedEnv use_standin() { return ScopedEnv("HAPTIC_HD_LIBRARY", HAPTIC_STANDIN_HD); }

inline PhantomDevice::Settings settings(double max_force_N = 8.5) {
  PhantomDevice::Settings s;
  s.profile.model = "profile model";
  s.profile.rate_hz = 1000.0;
  s.profile.max_force_N = max_force_N;
  s.profile.continuous_force_N = std::min(max_force_N, 3.0);
  s.profile.damping_N_s_per_m = 0.6;
  s.profile.mass_kg = 0.1;
  s.profile.friction_N = 0.05;
  s.library = "libHD.so";
  return s;
}

// The OpenHaptics releases the plugin runs on, as HD_VERSION may report
// them; the last two are accepted with a warning (headers not checked).
inline constexpr std::array<const char*, 4> kSupportedReleases{"3.00", "3.30", "3.4.0", "3.5.0"};

// Waits for `done`; the timeout only bounds a hang, it is no speed test.
template <class Predicate>
bool wait_until(Predicate done, double timeout_s = 30.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// Stands in for the engine's tick: reads the device and writes `force`.
struct Probe {
  PhantomDevice* device = nullptr;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  long stop_after = -1;  // return false at this tick (-1: never)
  std::atomic<long> ticks{0};
  std::atomic<long> failed_reads{0};
  DeviceState last;

  static bool tick(void* self) noexcept {
    auto& p = *static_cast<Probe*>(self);
    DeviceState s;
    if (!p.device->read(s)) {
      p.failed_reads.fetch_add(1);
      p.device->write(Eigen::Vector3d::Zero());
      return false;
    }
    p.last = s;
    p.device->write(p.force);
    const long n = p.ticks.fetch_add(1) + 1;
    return p.stop_after < 0 || n < p.stop_after;
  }
};

}  // namespace haptic::test::phantom
