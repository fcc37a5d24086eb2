// The stand-in's test hooks: shape the simulated device and inject faults.
#include <mutex>

#include "standin_device.hpp"

using standin::StandinDevice;

namespace {
StandinDevice& dev() { return StandinDevice::instance(); }
}  // namespace

extern "C" {

void standin_reset(void) { dev().reset(); }

void standin_inject_error(HDerror code, unsigned long after_frames) {
  std::lock_guard lock(dev().mutex);
  dev().pending_error = code;
  dev().pending_after_frames = after_frames;
}

void standin_inject_rate_error(HDerror code) {
  std::lock_guard lock(dev().mutex);
  dev().pending_rate_error = code;
}

void standin_set_calibration(HDenum status, int updates_needed) {
  std::lock_guard lock(dev().mutex);
  dev().calibration_status = status;
  dev().updates_needed = updates_needed;
}

void standin_set_calibration_styles(HDint styles) {
  std::lock_guard lock(dev().mutex);
  dev().calibration_styles = styles;
}

void standin_set_release(const char* release) {
  std::lock_guard lock(dev().mutex);
  dev().release_set = release != nullptr;
  dev().release = release ? release : "";
}

void standin_set_device_name(const char* name) {
  std::lock_guard lock(dev().mutex);
  dev().device_name = name ? name : "";
}

void standin_set_nominal(double max_force_N, double continuous_force_N) {
  std::lock_guard lock(dev().mutex);
  dev().max_force_N = max_force_N;
  dev().continuous_force_N = continuous_force_N;
}

void standin_set_supported_rates(const unsigned long* rates_hz, int count) {
  std::lock_guard lock(dev().mutex);
  dev().rates_hz.assign(rates_hz, rates_hz + count);
}

void standin_set_dynamics(double mass_kg, double damping_N_s_per_m, const double external_force_N[3]) {
  std::lock_guard lock(dev().mutex);
  dev().mass_kg = mass_kg;
  dev().damping_N_s_per_m = damping_N_s_per_m;
  for (int i = 0; i < 3; ++i) dev().external_N[i] = external_force_N[i];
}

void standin_set_state(const double position_mm[3], const double velocity_mm_s[3]) {
  std::lock_guard lock(dev().mutex);
  for (int i = 0; i < 3; ++i) {
    dev().position_m[i] = position_mm[i] / 1000.0;
    dev().velocity_m_per_s[i] = velocity_mm_s[i] / 1000.0;
  }
}

void standin_set_buttons(int buttons) {
  std::lock_guard lock(dev().mutex);
  dev().buttons = buttons;
}

void standin_freeze(int frozen) {
  std::lock_guard lock(dev().mutex);
  dev().frozen = frozen != 0;
}

void standin_attach_device(void* device) {
  std::lock_guard lock(dev().mutex);
  dev().backend = static_cast<haptic::Device*>(device);
  dev().sample_backend();
}

void standin_hold_until_servo(int hold) {
  std::lock_guard lock(dev().mutex);
  dev().hold_until_servo = hold != 0;
}

void standin_set_free_running(int free_running) {
  std::lock_guard lock(dev().mutex);
  dev().free_running = free_running != 0;
}

void standin_output_force(double force_N[3]) {
  std::lock_guard lock(dev().mutex);
  for (int i = 0; i < 3; ++i) force_N[i] = dev().output_N[i];
}

void standin_commanded_force(double force_N[3]) {
  std::lock_guard lock(dev().mutex);
  for (int i = 0; i < 3; ++i) force_N[i] = dev().commanded_N[i];
}

void standin_position(double position_mm[3]) {
  std::lock_guard lock(dev().mutex);
  for (int i = 0; i < 3; ++i) position_mm[i] = dev().position_m[i] * 1000.0;
}

int standin_forces_enabled(void) {
  std::lock_guard lock(dev().mutex);
  return dev().force_output ? 1 : 0;
}

int standin_clamping_enabled(void) {
  std::lock_guard lock(dev().mutex);
  return dev().clamping ? 1 : 0;
}

int standin_device_open(void) {
  std::lock_guard lock(dev().mutex);
  return dev().open ? 1 : 0;
}

int standin_scheduler_running(void) { return dev().running.load() ? 1 : 0; }

int standin_callbacks_scheduled(void) {
  std::lock_guard lock(dev().mutex);
  return static_cast<int>(dev().callbacks.size());
}

unsigned long standin_scheduler_rate(void) {
  std::lock_guard lock(dev().mutex);
  return dev().rate_hz;
}

unsigned long long standin_ticks(void) { return dev().ticks.load(); }

unsigned long long standin_frames(void) {
  std::lock_guard lock(dev().mutex);
  return dev().frames;
}

int standin_calibration_updates(void) {
  std::lock_guard lock(dev().mutex);
  return dev().calibration_updates;
}

HDulong standin_last_priority(void) {
  std::lock_guard lock(dev().mutex);
  return dev().last_priority;
}

}  // extern "C"

#ifdef STANDIN_NEEDS_PHANTOMIO
// Uses the placeholder so the linker keeps the dependency.
extern "C" int standin_phantomio_version();
extern "C" STANDIN_API int standin_needs_phantomio() { return standin_phantomio_version(); }
#endif
