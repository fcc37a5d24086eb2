// The HD functions of the stand-in libHD.so (C linkage, the vendor's names).
#include <cmath>
#include <cstring>
#include <mutex>

#include "standin_device.hpp"

using standin::StandinDevice;

namespace {

StandinDevice& dev() { return StandinDevice::instance(); }
constexpr double kMmPerM = 1000.0;

bool check_handle(StandinDevice& d, HHD h) {
  if (d.open && h == d.handle) return true;
  d.push_error(HD_BAD_HANDLE);
  return false;
}

}  // namespace

extern "C" {

HHD hdInitDevice(HDstring pConfigName) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  if (d.open) {
    d.push_error(HD_DEVICE_ALREADY_INITIATED);
    return HD_INVALID_HANDLE;
  }
  // NULL is HD_DEFAULT_DEVICE: like many real installations, the stand-in
  // knows its device only by its configured name.
  if (pConfigName == nullptr || d.device_name != pConfigName) {
    d.push_error(HD_DEVICE_FAULT, -1);
    return HD_INVALID_HANDLE;
  }
  d.open = true;
  d.handle = 1;
  d.force_output = false;
  return d.handle;
}

void hdDisableDevice(HHD hHD) {
  auto& d = dev();
  {
    std::lock_guard lock(d.mutex);
    if (!check_handle(d, hHD)) return;
  }
  d.stop_scheduler();
  std::lock_guard lock(d.mutex);
  d.open = false;
  d.force_output = false;
  d.output_N = {0, 0, 0};
  d.callbacks.clear();
}

void hdMakeCurrentDevice(HHD hHD) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  check_handle(d, hHD);
}

HHD hdGetCurrentDevice(void) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  return d.open ? d.handle : HD_INVALID_HANDLE;
}

void hdBeginFrame(HHD hHD) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  if (!check_handle(d, hHD)) return;
  if (std::this_thread::get_id() != d.scheduler_thread_id || !d.running) {
    d.push_error(HD_ILLEGAL_BEGIN);
    return;
  }
  if (d.frame_depth++ == 0) d.sample_backend();  // frames nest; the outermost end commits
}

void hdEndFrame(HHD hHD) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  if (!check_handle(d, hHD)) return;
  if (d.frame_depth == 0) {
    d.push_error(HD_ILLEGAL_END);
    return;
  }
  if (--d.frame_depth == 0) d.end_frame_commit();
}

HDErrorInfo hdGetError(void) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  return d.pop_error();
}

HDstring hdGetErrorString(HDerror errorCode) {
  switch (errorCode) {
    case HD_SUCCESS: return "stand-in: no error";
    case HD_COMM_ERROR: return "stand-in: communication error";
    case HD_EXCEEDED_MAX_FORCE: return "stand-in: exceeded max force";
    case HD_DEVICE_FAULT: return "stand-in: device fault";
    case HD_INVALID_VALUE: return "stand-in: invalid value";
    case HD_TIMER_ERROR: return "stand-in: timer error";
    default: return "stand-in: error";
  }
}

void hdEnable(HDenum cap) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  if (cap == HD_FORCE_OUTPUT) {
    if (d.open) d.force_output = true;
    else d.push_error(HD_INVALID_OPERATION);
  } else if (cap == HD_MAX_FORCE_CLAMPING) {
    d.clamping = true;
  } else if (cap != HD_FORCE_RAMPING && cap != HD_SOFTWARE_FORCE_LIMIT && cap != HD_ONE_FRAME_LIMIT) {
    d.push_error(HD_INVALID_ENUM);
  }
}

void hdDisable(HDenum cap) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  if (cap == HD_FORCE_OUTPUT) {
    d.force_output = false;
    d.output_N = {0, 0, 0};
  } else if (cap == HD_MAX_FORCE_CLAMPING) {
    d.clamping = false;
  } else if (cap != HD_FORCE_RAMPING && cap != HD_SOFTWARE_FORCE_LIMIT && cap != HD_ONE_FRAME_LIMIT) {
    d.push_error(HD_INVALID_ENUM);
  }
}

void hdGetDoublev(HDenum pname, HDdouble* p) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  switch (pname) {
    case HD_CURRENT_POSITION:
    case HD_LAST_POSITION:
      for (int i = 0; i < 3; ++i) p[i] = d.position_m[i] * kMmPerM;
      return;
    case HD_CURRENT_VELOCITY:
      for (int i = 0; i < 3; ++i) p[i] = d.velocity_m_per_s[i] * kMmPerM;
      return;
    case HD_CURRENT_TRANSFORM:
    case HD_LAST_TRANSFORM:  // column-major 4x4, translation in mm
      for (int i = 0; i < 16; ++i) p[i] = (i % 5 == 0) ? 1.0 : 0.0;
      for (int i = 0; i < 3; ++i) p[12 + i] = d.position_m[i] * kMmPerM;
      return;
    case HD_CURRENT_FORCE:
    case HD_LAST_FORCE:
      for (int i = 0; i < 3; ++i) p[i] = d.output_N[i];
      return;
    case HD_NOMINAL_MAX_FORCE: *p = d.max_force_N; return;
    case HD_NOMINAL_MAX_CONTINUOUS_FORCE: *p = d.continuous_force_N; return;
    case HD_NOMINAL_MAX_STIFFNESS: *p = d.max_stiffness_N_per_mm; return;
    case HD_NOMINAL_MAX_DAMPING: *p = d.max_damping_N_s_per_mm; return;
    case HD_INSTANTANEOUS_UPDATE_RATE: *p = static_cast<double>(d.rate_hz); return;
    case HD_MAX_WORKSPACE_DIMENSIONS:
    case HD_USABLE_WORKSPACE_DIMENSIONS: {  // minx, miny, minz, maxx, maxy, maxz (mm)
      const double box[6] = {-190, -130, -75, 190, 270, 75};
      std::memcpy(p, box, sizeof box);
      return;
    }
    default: d.push_error(HD_INVALID_ENUM);
  }
}

void hdGetIntegerv(HDenum pname, HDint* p) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  switch (pname) {
    case HD_CURRENT_BUTTONS: *p = d.buttons; return;
    case HD_CURRENT_SAFETY_SWITCH: *p = 1; return;
    case HD_INPUT_DOF: *p = 6; return;
    case HD_OUTPUT_DOF: *p = 3; return;
    case HD_CALIBRATION_STYLE: *p = d.calibration_styles; return;
    case HD_UPDATE_RATE: *p = static_cast<HDint>(d.rate_hz); return;
    default: d.push_error(HD_INVALID_ENUM);
  }
}

HDstring hdGetString(HDenum pname) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  switch (pname) {
    case HD_DEVICE_MODEL_TYPE: return "PHANToM Premium 1.5 (haptic stand-in)";
    case HD_DEVICE_SERIAL_NUMBER: return "STANDIN-0001";
    case HD_VERSION:
      if (d.release_set) return d.release.c_str();
      d.push_error(HD_INVALID_ENUM);
      return nullptr;
    default: d.push_error(HD_INVALID_ENUM); return nullptr;
  }
}

void hdSetDoublev(HDenum pname, const HDdouble* p) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  if (pname != HD_CURRENT_FORCE) {
    d.push_error(pname == HD_CURRENT_TORQUE ? HD_INVALID_OPERATION : HD_INVALID_ENUM);
    return;
  }
  if (d.frame_depth == 0) {  // forces are commanded inside a frame only
    d.push_error(HD_INVALID_OPERATION);
    return;
  }
  for (int i = 0; i < 3; ++i) d.commanded_N[i] = p[i];
}

HDenum hdCheckCalibration(void) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  return d.calibration_status;
}

#ifndef STANDIN_OMIT_UPDATE_CALIBRATION
void hdUpdateCalibration(HDenum style) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  if ((static_cast<HDint>(style) & d.calibration_styles) == 0) {
    d.push_error(HD_INVALID_VALUE);
    return;
  }
  ++d.calibration_updates;
  if (d.calibration_status == HD_CALIBRATION_NEEDS_UPDATE && --d.updates_needed <= 0)
    d.calibration_status = HD_CALIBRATION_OK;
}
#endif

void hdStartScheduler(void) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  d.start_scheduler();
}

void hdStopScheduler(void) { dev().stop_scheduler(); }

void hdSetSchedulerRate(HDulong nRate) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  if (d.pending_rate_error != HD_SUCCESS) {
    d.push_error(d.pending_rate_error);
    d.pending_rate_error = HD_SUCCESS;
    return;
  }
  for (unsigned long r : d.rates_hz)
    if (r == nRate) {
      d.rate_hz = nRate;
      return;
    }
  d.push_error(HD_INVALID_VALUE);
}

void hdScheduleSynchronous(HDSchedulerCallback pCallback, void* pUserData, HDushort nPriority) {
  auto& d = dev();
  std::unique_lock lock(d.mutex);
  if (!d.running) {
    d.push_error(HD_INVALID_OPERATION);
    return;
  }
  if (std::this_thread::get_id() == d.scheduler_thread_id) {  // from a callback: run now
    while (pCallback(pUserData) != HD_CALLBACK_DONE) {
    }
    return;
  }
  bool done = false;
  if (!d.add_callback({d.next_handle++, pCallback, pUserData, nPriority, true, &done})) {
    d.push_error(HD_SCHEDULER_FULL);
    return;
  }
  d.sync_done.wait(lock, [&] { return done; });
}

HDSchedulerHandle hdScheduleAsynchronous(HDSchedulerCallback pCallback, void* pUserData,
                                         HDushort nPriority) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  const HDSchedulerHandle h = d.next_handle++;
  if (!d.add_callback({h, pCallback, pUserData, nPriority, false, nullptr})) {
    d.push_error(HD_SCHEDULER_FULL);
    return 0;
  }
  d.last_priority = nPriority;
  return h;
}

void hdUnschedule(HDSchedulerHandle hHandle) {
  auto& d = dev();
  std::lock_guard lock(d.mutex);
  // An already finished callback is not an error (it returned DONE itself).
  std::erase_if(d.callbacks, [&](const standin::Callback& c) { return c.handle == hHandle && !c.synchronous; });
}

}  // extern "C"
