// The stand-in's test hooks: shape the devices, inject faults, observe.
#include "standin_device.hpp"

using standin::Standin;
using standin::SimDevice;

namespace {

std::unique_lock<std::recursive_mutex> lock() {
  return std::unique_lock<std::recursive_mutex>(Standin::instance().mutex);
}

SimDevice& device(int index) { return Standin::instance().devices.at(static_cast<std::size_t>(index)); }

void copy3(const std::array<double, 3>& from, double to[3]) {
  for (int i = 0; i < 3; ++i) to[i] = from[i];
}

}  // namespace

extern "C" {

void standin_reset(void) {
  const auto l = lock();
  Standin::instance().reset();
}

int standin_set_release(const char* release) {
  const auto l = lock();
  standin::Release r;
  if (!standin::parse_release(release, r) || !standin::playable(r)) return -1;
  Standin::instance().release = r;
  return 0;
}

int standin_status_entries(void) {
  const auto l = lock();
  return Standin::instance().release.status_entries;
}

int standin_expert_mode(void) {
  const auto l = lock();
  return Standin::instance().expert_mode ? 1 : 0;
}

void standin_fail_expert_mode(int code) {
  const auto l = lock();
  Standin::instance().fail_expert_mode = code;
}

unsigned long standin_watchdog_refusals(void) {
  const auto l = lock();
  return Standin::instance().watchdog_refusals;
}

void standin_set_device_count(int count) {
  const auto l = lock();
  Standin::instance().count = count < 0 ? 0 : (count > standin::kMaxDevices ? standin::kMaxDevices : count);
}

void standin_set_device(int index, int serial, int type, const char* name, int has_wrist) {
  const auto l = lock();
  SimDevice& d = device(index);
  d.serial = serial;
  d.type = type;
  d.name = name ? name : "";
  d.has_wrist = has_wrist != 0;
}

void standin_set_max_force(int index, double max_force_N) {
  const auto l = lock();
  device(index).max_force_N = max_force_N;
}

void standin_set_state(int index, const double position_m[3], const double velocity_m_s[3]) {
  const auto l = lock();
  SimDevice& d = device(index);
  for (int i = 0; i < 3; ++i) {
    d.position_m[i] = position_m[i];
    d.velocity_m_s[i] = velocity_m_s[i];
  }
}

void standin_set_buttons(int index, unsigned int mask) {
  const auto l = lock();
  device(index).buttons = mask;
}

void standin_lose_device(int index, unsigned long after_calls) {
  const auto l = lock();
  device(index).lost_after = after_calls;
}

void standin_saturate(int index, int saturated) {
  const auto l = lock();
  device(index).saturated = saturated != 0;
}

void standin_force_off(int index, int cause) {
  const auto l = lock();
  SimDevice& d = device(index);
  d.force_off_cause = cause;
  d.output_N = {0, 0, 0};
}

void standin_fail_next_set_force(int index, int code) {
  const auto l = lock();
  device(index).fail_next_set_force = code;
}

void standin_attach_device(void* haptic_device, double period_s) {
  const auto l = lock();
  auto& s = Standin::instance();
  s.backend = static_cast<haptic::Device*>(haptic_device);
  s.backend_period_s = period_s;
}

void standin_output_force(int index, double force_N[3]) {
  const auto l = lock();
  copy3(device(index).output_N, force_N);
}

void standin_commanded_force(int index, double force_N[3]) {
  const auto l = lock();
  copy3(device(index).commanded_N, force_N);
}

int standin_device_open(int index) {
  const auto l = lock();
  return device(index).open ? 1 : 0;
}

int standin_forces_enabled(int index) {
  const auto l = lock();
  return device(index).forces_enabled ? 1 : 0;
}

int standin_watchdog(int index) {
  const auto l = lock();
  return device(index).watchdog;
}

unsigned long standin_set_force_calls(int index) {
  const auto l = lock();
  return device(index).set_force_calls;
}

unsigned long standin_exceeded_calls(int index) {
  const auto l = lock();
  return device(index).exceeded_calls;
}

}  // extern "C"
