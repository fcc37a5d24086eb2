#pragma once
// Shared by the forcedimension tests: the stand-in's hooks (reached through
// the very file the plugin loads), device settings, a few engine-free ticks,
// the SDK releases the plugin supports.
#include <array>
#include <cstdlib>
#include <map>
#include <string>
#include <type_traits>

#include <boost/dll/shared_library.hpp>

#include "forcedimension_device.hpp"
#include "standin_dhd.h"

namespace haptic::test::forcedimension {

using haptic::plugins::forcedimension::ForceDimensionDevice;

struct Standin {
  explicit Standin(const char* path) : lib(path) {}
#define STANDIN_HOOK(name) decltype(&::name) name = lib.get<std::remove_pointer_t<decltype(&::name)>>(#name)
  boost::dll::shared_library lib;
  STANDIN_HOOK(standin_reset);
  STANDIN_HOOK(standin_set_release);
  STANDIN_HOOK(standin_status_entries);
  STANDIN_HOOK(standin_expert_mode);
  STANDIN_HOOK(standin_fail_expert_mode);
  STANDIN_HOOK(standin_watchdog_refusals);
  STANDIN_HOOK(standin_set_device_count);
  STANDIN_HOOK(standin_set_device);
  STANDIN_HOOK(standin_set_max_force);
  STANDIN_HOOK(standin_set_state);
  STANDIN_HOOK(standin_set_buttons);
  STANDIN_HOOK(standin_lose_device);
  STANDIN_HOOK(standin_saturate);
  STANDIN_HOOK(standin_force_off);
  STANDIN_HOOK(standin_fail_next_set_force);
  STANDIN_HOOK(standin_attach_device);
  STANDIN_HOOK(standin_output_force);
  STANDIN_HOOK(standin_commanded_force);
  STANDIN_HOOK(standin_device_open);
  STANDIN_HOOK(standin_forces_enabled);
  STANDIN_HOOK(standin_watchdog);
  STANDIN_HOOK(standin_set_force_calls);
  STANDIN_HOOK(standin_exceeded_calls);
#undef STANDIN_HOOK

  // DHD frame (x toward the operator, y right, z up).
  Eigen::Vector3d output_force(int index = 0) {
    double f[3];
    standin_output_force(index, f);
    return {f[0], f[1], f[2]};
  }
  Eigen::Vector3d commanded_force(int index = 0) {
    double f[3];
    standin_commanded_force(index, f);
    return {f[0], f[1], f[2]};
  }
};

// A stand-in build (HAPTIC_STANDIN_DHD, or _LEGACY for the releases without
// dhdGetMaxForce), loaded once per process and reset for each test.
inline Standin& fresh_standin(const char* path = HAPTIC_STANDIN_DHD) {
  static auto* loaded = new std::map<std::string, Standin*>;  // stay loaded, like the plugin's copies
  Standin*& s = (*loaded)[path];
  if (!s) s = new Standin(path);
  s->standin_reset();
  return *s;
}

// The SDK releases the plugin supports, one per header the facts come from,
// with how many status ints each writes.
struct SupportedRelease {
  const char* release;
  int status_entries;
};
inline constexpr std::array kSupportedReleases{
    SupportedRelease{"3.10.0", 16}, SupportedRelease{"3.11.1", 17}, SupportedRelease{"3.17.5", 17}};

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

// HAPTIC_DHD_LIBRARY pointing at a stand-in build.
inline ScopedEnv use_standin(const char* path = HAPTIC_STANDIN_DHD) {
  return ScopedEnv("HAPTIC_DHD_LIBRARY", path);
}

inline ForceDimensionDevice::Settings settings(double max_force_N = 8.0) {
  ForceDimensionDevice::Settings s;
  s.profile.model = "profile model";
  s.profile.rate_hz = 1000.0;
  s.profile.max_force_N = max_force_N;
  s.profile.continuous_force_N = std::min(max_force_N, 3.0);
  s.profile.damping_N_s_per_m = 0.6;
  s.library = "libdhd.so";
  return s;
}

// Stands in for the engine's servo loop: `ticks` periods of read + write.
// Returns the number of ticks whose read and write both succeeded.
inline int run_ticks(ForceDimensionDevice& device, const Eigen::Vector3d& force_N, int ticks) {
  int good = 0;
  for (int i = 0; i < ticks; ++i) {
    DeviceState s;
    if (!device.read(s)) {
      device.write(Eigen::Vector3d::Zero());
      break;
    }
    if (!device.write(force_N)) break;
    ++good;
  }
  return good;
}

}  // namespace haptic::test::forcedimension
