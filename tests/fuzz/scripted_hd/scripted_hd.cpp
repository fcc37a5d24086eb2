// The scripted libHD.so (see scripted_hd.h). Single-threaded by design: the
// harness runs the scheduler's frames itself, so nothing here locks.
#include "scripted_hd.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "script_reader.hpp"
#include "scripted_frame.h"
#include "standin_hd.h"

namespace {

using haptic::fuzz::Pick;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::array<double, 12> kSpecialDoubles = {
    kNaN, kInf, -kInf, 0.0, -0.0, 1e300, -1e300, 4.9e-324, 1e6, -1e6, -1.0, 1e-9};
constexpr std::array<int, 10> kSpecialInts = {
    0, -1, std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), 1, 2, 3, 6, 7, 0xFF};
constexpr std::array<HDerror, 22> kErrors = {
    HD_INVALID_ENUM, HD_INVALID_VALUE, HD_INVALID_OPERATION, HD_INVALID_INPUT_TYPE, HD_BAD_HANDLE,
    HD_WARM_MOTORS, HD_EXCEEDED_MAX_FORCE, HD_EXCEEDED_MAX_FORCE_IMPULSE, HD_EXCEEDED_MAX_VELOCITY,
    HD_FORCE_ERROR, HD_DEVICE_FAULT, HD_DEVICE_ALREADY_INITIATED, HD_COMM_ERROR,
    HD_COMM_CONFIG_ERROR, HD_TIMER_ERROR, HD_ILLEGAL_BEGIN, HD_ILLEGAL_END, HD_FRAME_ERROR,
    HD_INVALID_PRIORITY, HD_SCHEDULER_FULL, HD_INVALID_LICENSE, 0xFFFF};
// HD_VERSION of a healthy device: the release its control byte picks, the
// first (control byte 0) the one the plugin was checked against; some the
// plugin supports, some it refuses, some in other spellings.
constexpr std::array<const char*, 12> kReleases = {
    "3.30", "3.00", "3.4.0", "3.5.0", "3.3", "3.30.0", "OpenHaptics 3.30", "3.30 build 66",
    "2.0", "3.60", "4.0.1", "3.x"};

struct Callback {
  HDSchedulerCallback function;
  void* data;
  HDSchedulerHandle handle;
};

struct Hd {
  haptic::fuzz::ScriptReader in;
  HHD handle = HD_INVALID_HANDLE;
  bool open = false;
  bool scheduler = false;
  bool force_output = false;
  int frame_depth = 0;
  bool in_servo_frame = false;
  std::vector<Callback> callbacks;
  HDSchedulerHandle next_handle = 1;
  unsigned long long frames = 0;
  ScriptedFrame frame{};  // the last servo frame's
  std::string misuse;

  void misused(const std::string& what) {
    if (misuse.empty()) misuse = what;
  }
  bool check_device(HHD h, const char* function) {
    if (!open) misused(std::string(function) + " on a device that is not open");
    else if (h != handle) misused(std::string(function) + " with a handle hdInitDevice did not return");
    return open && h == handle;
  }
};

Hd& hd() {
  static Hd* instance = new Hd;  // never destroyed: the plugin may call in at exit
  return *instance;
}

// What a healthy Premium 1.5 says: the tip moves down 0.01 mm per frame from
// y = 1 mm, through the scene's floor at y = 0.
double nominal_double(HDenum pname, int i) {
  switch (pname) {
    case HD_CURRENT_POSITION: return i == 1 ? 1.0 - 0.01 * static_cast<double>(hd().frames) : 0.0;
    case HD_CURRENT_VELOCITY: return i == 1 ? -10.0 : 0.0;
    case HD_NOMINAL_MAX_FORCE: return 8.5;
    case HD_NOMINAL_MAX_CONTINUOUS_FORCE: return 1.4;
    case HD_NOMINAL_MAX_STIFFNESS: return 3.5;
    case HD_NOMINAL_MAX_DAMPING: return 0.005;
    default: return 0.0;
  }
}

int nominal_int(HDenum pname) {
  switch (pname) {
    case HD_INPUT_DOF: return 6;
    case HD_OUTPUT_DOF: return 3;
    case HD_CALIBRATION_STYLE: return HD_CALIBRATION_ENCODER_RESET;
    default: return 0;
  }
}

int element_count(HDenum pname) {
  switch (pname) {
    case HD_CURRENT_POSITION: case HD_CURRENT_VELOCITY: case HD_CURRENT_FORCE:
    case HD_CURRENT_TORQUE: case HD_LAST_POSITION: case HD_LAST_FORCE: return 3;
    case HD_MAX_WORKSPACE_DIMENSIONS: case HD_USABLE_WORKSPACE_DIMENSIONS: return 6;
    case HD_CURRENT_TRANSFORM: case HD_LAST_TRANSFORM: return 16;
    default: return 1;
  }
}

}  // namespace

extern "C" {

void scripted_hd_begin(const uint8_t* script, size_t size) {
  Hd& d = hd();
  d = Hd{};
  if (size > 0) d.in.reset(script, size);
}

int scripted_hd_servo_frame(void) {
  Hd& d = hd();
  const double position[3] = {d.frame.position[0], d.frame.position[1], d.frame.position[2]};
  d.frame = ScriptedFrame{};
  std::copy(position, position + 3, d.frame.position);  // kept until a frame reads one
  if (!d.scheduler) return 0;
  int ran = 0;
  d.in_servo_frame = true;
  // Callbacks may unschedule themselves (or others) while running: walk a copy.
  const std::vector<Callback> now = d.callbacks;
  for (const Callback& c : now) {
    if (std::none_of(d.callbacks.begin(), d.callbacks.end(),
                     [&](const Callback& k) { return k.handle == c.handle; }))
      continue;
    ++ran;
    if (c.function(c.data) == HD_CALLBACK_DONE)
      std::erase_if(d.callbacks, [&](const Callback& k) { return k.handle == c.handle; });
  }
  d.in_servo_frame = false;
  if (d.frame_depth != 0) d.misused("a servo callback returned inside an open frame");
  ++d.frames;
  return ran;
}

void scripted_hd_report(ScriptedHdReport* out) {
  const Hd& d = hd();
  *out = ScriptedHdReport{};
  out->device_open = d.open;
  out->scheduler_running = d.scheduler;
  out->force_output = d.force_output;
  out->callbacks_scheduled = static_cast<int>(d.callbacks.size());
  out->frames = d.frames;
  out->frame = d.frame;
  std::snprintf(out->misuse, sizeof out->misuse, "%s", d.misuse.c_str());
}

HHD hdInitDevice(HDstring) {
  Hd& d = hd();
  if (d.open) d.misused("hdInitDevice on a device that is already open");
  d.handle = d.in.answer<HHD>(1, std::array<HHD, 3>{HD_INVALID_HANDLE, 0, 2});
  d.open = d.handle != HD_INVALID_HANDLE;
  return d.handle;
}

void hdDisableDevice(HHD h) {
  Hd& d = hd();
  if (!d.check_device(h, "hdDisableDevice")) return;
  if (!d.callbacks.empty()) d.misused("hdDisableDevice with a servo callback still scheduled");
  d.open = false;
  d.force_output = false;
  d.scheduler = false;
  d.callbacks.clear();
}

void hdMakeCurrentDevice(HHD h) { hd().check_device(h, "hdMakeCurrentDevice"); }
HHD hdGetCurrentDevice(void) { return hd().handle; }

void hdBeginFrame(HHD h) {
  Hd& d = hd();
  d.check_device(h, "hdBeginFrame");
  if (!d.scheduler) d.misused("hdBeginFrame outside the scheduler");
  ++d.frame_depth;
}

void hdEndFrame(HHD h) {
  Hd& d = hd();
  d.check_device(h, "hdEndFrame");
  if (d.frame_depth == 0) d.misused("hdEndFrame without hdBeginFrame");
  else --d.frame_depth;
}

HDErrorInfo hdGetError(void) {
  Hd& d = hd();
  HDErrorInfo e{HD_SUCCESS, 0, d.handle};
  switch (d.in.pick()) {
    case Pick::nominal: break;
    case Pick::special: e.errorCode = d.in.special(kErrors); break;
    case Pick::raw:
      e.errorCode = d.in.raw<HDerror>();
      e.internalErrorCode = d.in.raw<int>();
      break;
  }
  if (e.errorCode != HD_SUCCESS && d.in_servo_frame && !d.frame.force_set) d.frame.poisoned = 1;
  return e;
}

HDstring hdGetErrorString(HDerror) {
  Hd& d = hd();
  switch (d.in.pick()) {
    case Pick::nominal: return "scripted HD error";
    case Pick::special: return nullptr;
    case Pick::raw: break;
  }
  return d.in.raw_text();
}

void hdEnable(HDenum cap) {
  if (cap == HD_FORCE_OUTPUT) hd().force_output = hd().open;
}

void hdDisable(HDenum cap) {
  if (cap == HD_FORCE_OUTPUT) hd().force_output = false;
}

void hdGetDoublev(HDenum pname, HDdouble* params) {
  Hd& d = hd();
  const bool reading = pname == HD_CURRENT_POSITION || pname == HD_CURRENT_VELOCITY;
  for (int i = 0; i < element_count(pname); ++i) {
    const double v = d.in.answer(nominal_double(pname, i), kSpecialDoubles);
    params[i] = v;
    if (reading && !std::isfinite(v) && d.in_servo_frame && !d.frame.force_set) d.frame.poisoned = 1;
    if (pname == HD_CURRENT_POSITION && i < 3 && d.in_servo_frame) d.frame.position[i] = v;
  }
}

void hdGetIntegerv(HDenum pname, HDint* params) {
  params[0] = hd().in.answer(nominal_int(pname), kSpecialInts);
}

HDstring hdGetString(HDenum pname) {
  static constexpr const char* kModel[] = {"PHANToM Premium 1.5"};
  static constexpr const char* kSerial[] = {"SCRIPTED-1"};
  static constexpr const char* kOther[] = {""};
  auto& in = hd().in;
  switch (pname) {
    case HD_VERSION: return in.text(kReleases);
    case HD_DEVICE_MODEL_TYPE: return in.text(kModel);
    case HD_DEVICE_SERIAL_NUMBER: return in.text(kSerial);
    default: return in.text(kOther);
  }
}

void hdSetDoublev(HDenum pname, const HDdouble* params) {
  Hd& d = hd();
  if (pname != HD_CURRENT_FORCE) return;
  if (d.frame_depth == 0) d.misused("HD_CURRENT_FORCE set outside hdBeginFrame/hdEndFrame");
  if (d.in_servo_frame) {
    std::copy(params, params + 3, d.frame.force);
    d.frame.force_set = 1;
  }
}

HDenum hdCheckCalibration(void) {
  return hd().in.answer<HDenum>(HD_CALIBRATION_OK, std::array<HDenum, 4>{HD_CALIBRATION_NEEDS_UPDATE,
                                                                       HD_CALIBRATION_NEEDS_MANUAL_INPUT, 0,
                                                                       0xFFFFFFFF});
}

void hdUpdateCalibration(HDenum) {}

void hdStartScheduler(void) {
  Hd& d = hd();
  if (!d.open) d.misused("hdStartScheduler before hdInitDevice");
  d.scheduler = true;
}

void hdStopScheduler(void) { hd().scheduler = false; }
void hdSetSchedulerRate(HDulong) {}

void hdScheduleSynchronous(HDSchedulerCallback callback, void* data, HDushort) {
  Hd& d = hd();
  if (!d.scheduler) {
    d.misused("hdScheduleSynchronous while the scheduler is stopped");
    return;
  }
  // The HD repeats a callback until it answers DONE; a bounded number here.
  for (int i = 0; i < 16 && callback(data) != HD_CALLBACK_DONE; ++i) {
  }
}

HDSchedulerHandle hdScheduleAsynchronous(HDSchedulerCallback callback, void* data, HDushort) {
  Hd& d = hd();
  if (!d.scheduler) d.misused("hdScheduleAsynchronous while the scheduler is stopped");
  if (d.callbacks.size() >= 8) d.misused("more than 8 asynchronous callbacks scheduled");
  d.callbacks.push_back(Callback{callback, data, d.next_handle});
  return d.next_handle++;
}

void hdUnschedule(HDSchedulerHandle h) {
  std::erase_if(hd().callbacks, [&](const Callback& c) { return c.handle == h; });
}

}  // extern "C"
