#include "forcedimension_device.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "dhd_device_types.hpp"
#include "dhd_error_table.hpp"
#include "dhd_frame.hpp"
#include "haptic/errors.hpp"

namespace haptic::plugins::forcedimension {
namespace {

constexpr double kPlausibleMaxForce_N[2] = {0.01, 1000.0};  // the warning below says these

double lower_limit(double profile, double device) {
  if (!(device > 0.0)) return profile;
  if (!(profile > 0.0)) return device;
  return std::min(profile, device);
}

}  // namespace

ForceDimensionDevice::ForceDimensionDevice(Settings settings)
    : settings_(std::move(settings)), info_(settings_.profile) {}

ForceDimensionDevice::~ForceDimensionDevice() { close(); }

std::string ForceDimensionDevice::display_name() const {
  if (nominal_.id >= 0) {
    std::string name = nominal_.system_name.empty() ? std::string("Force Dimension device")
                                                    : nominal_.system_name;
    if (nominal_.serial > 0) name += " serial " + std::to_string(nominal_.serial);
    return name + " (DHD ID " + std::to_string(nominal_.id) + ")";
  }
  if (settings_.serial > 0) return "serial " + std::to_string(settings_.serial);
  if (settings_.device_index >= 0) return "device_index " + std::to_string(settings_.device_index);
  return "the first available device";
}

const std::string& ForceDimensionDevice::library_path() const {
  static const std::string none;
  return lib_ ? lib_->path() : none;
}

std::string ForceDimensionDevice::vendor_text(int code) const {
  const char* text = lib_ ? lib_->errorGetStr(code) : nullptr;
  return text ? text : "";
}

void ForceDimensionDevice::warn(const std::string& text) {
  warnings_.push_back(text);
  std::cerr << "haptic: warning: " << text << '\n';
}

void ForceDimensionDevice::open() {
  if (open_) return;
  lib_ = DhdLibrary::load(DhdLibrary::candidates(settings_.library, settings_.scene_dir));
  fault_.store(Fault::none);
  ticks_ = 0;
  warnings_.clear();
  info_ = settings_.profile;
  nominal_ = Nominal{};
  nominal_.sdk_release = lib_->release().text();
  nominal_.status_entries = dhd_status_entries(lib_->release());
  if (settings_.serial > 0 && settings_.device_index >= 0)
    throw DeviceError("forcedimension: device.device_index (" +
                      std::to_string(settings_.device_index) + ") and device.serial (" +
                      std::to_string(settings_.serial) + ") are both set: give one of them");
  open_device();
  open_ = true;
  try {
    read_identity_and_limits();
  } catch (...) {
    close();
    throw;
  }
  report_startup();
}

void ForceDimensionDevice::report_startup() {
  const char* type = dhd_device_type_name(nominal_.system_type);
  const std::string type_text = type ? type : "device type " + std::to_string(nominal_.system_type);
  std::cerr << "haptic: forcedimension: " << display_name() << ", " << type_text
            << ", through Force Dimension SDK " << lib_->release().text(true) << " (" << lib_->path()
            << ")\n";
  if (!type)
    warn("forcedimension: device " + display_name() + " reports device type " +
         std::to_string(nominal_.system_type) + ", which the plugin does not know: it drives it as "
         "a translational device within the force limit in use; check the axes and the force "
         "limit before trusting forces (docs/forcedimension.md)");
}

void ForceDimensionDevice::open_device() {
  const int count = lib_->getDeviceCount();
  if (count < 0) {
    const int code = lib_->errorGetLast();
    throw DeviceError("forcedimension: counting the connected devices (dhdGetDeviceCount) "
                      "failed through " + lib_->path() + ": " +
                      describe_dhd_error(code, lib_->errorGetStr(code)));
  }
  nominal_.device_count = count;
  if (count == 0)
    throw DeviceError("forcedimension: no Force Dimension device found (dhdGetDeviceCount() = 0 "
                      "through " + lib_->path() + "): check that the device is connected by "
                      "USB and powered on, that no other program has it open, and that this "
                      "user may access its USB port (root, or a udev rule for the device)");
  int id = -1;
  std::string call;
  if (settings_.serial > 0) {
    call = "dhdOpenSerial(" + std::to_string(settings_.serial) + ")";
    id = lib_->openSerial(settings_.serial);
  } else if (settings_.device_index >= 0) {
    if (settings_.device_index >= count)
      throw DeviceError("forcedimension: device.device_index is " +
                        std::to_string(settings_.device_index) + ", but " + std::to_string(count) +
                        " device(s) are connected (indices 0 to " + std::to_string(count - 1) + ")");
    call = "dhdOpenID(" + std::to_string(settings_.device_index) + ")";
    id = lib_->openID(static_cast<char>(settings_.device_index));
  } else {
    call = "dhdOpen()";
    id = lib_->open();
  }
  if (id < 0) {
    const int code = lib_->errorGetLast();
    std::string message = "forcedimension: cannot open " + display_name() + " through " +
                          lib_->path() + ": " + call + " failed: " +
                          describe_dhd_error(code, lib_->errorGetStr(code)) + ".";
    if (settings_.serial > 0)
      message += " None of the " + std::to_string(count) + " connected device(s) has serial " +
                 std::to_string(settings_.serial) +
                 " (the serial is on the device's label); or leave device.serial at 0 and set "
                 "device.device_index.";
    throw DeviceError(message);
  }
  nominal_.id = id;
}

void ForceDimensionDevice::read_identity_and_limits() {
  nominal_.system_type = lib_->getSystemType(id());
  if (nominal_.system_type < 0) {
    nominal_.system_type = 0;
    warn("forcedimension: device " + display_name() + " did not report its type (dhdGetSystemType)");
  }
  if (const char* name = lib_->getSystemName(id())) nominal_.system_name = name;
  unsigned short serial = 0;
  if (lib_->getSerialNumber(&serial, id()) < 0) {
    const int code = lib_->errorGetLast();
    warn("forcedimension: device " + display_name() + " did not report its serial number: " +
         describe_dhd_error(code, nullptr));
  } else {
    nominal_.serial = serial;
  }
  nominal_.has_wrist = lib_->hasWrist(id());
  // dhdGetMaxForce: the SDK's current force limit in N; negative = no limit.
  // A limit no device could have (a denormal, 1e300) is a broken answer:
  // taken as the limit, its clamp could round above it. The profile's stands.
  const double max = lib_->getMaxForce(id());
  if (max >= kPlausibleMaxForce_N[0] && max <= kPlausibleMaxForce_N[1])
    nominal_.max_force_N = max;
  else if (max > 0.0)
    warn("forcedimension: device " + display_name() + " reported a force limit of " + std::to_string(max) +
         " N (dhdGetMaxForce), outside the 0.01-1000 N of any device: ignored, the profile's "
         "limit stands");

  // The device's own facts win; the profile fills what the DHD does not
  // report. For force limits the lower of profile and device wins: never
  // command more than either allows.
  if (!nominal_.system_name.empty()) info_.model = nominal_.system_name;
  info_.max_force_N = lower_limit(info_.max_force_N, nominal_.max_force_N);
  info_.continuous_force_N = info_.continuous_force_N > 0.0
                                 ? std::min(info_.continuous_force_N, info_.max_force_N)
                                 : info_.max_force_N;
  info_.dof = std::min(info_.dof, 3);  // translational forces only
  if (!(info_.max_force_N > 0.0))
    throw DeviceError("forcedimension: device " + display_name() +
                      " has no force limit set (dhdGetMaxForce() < 0) and the profile gives "
                      "none: set device.max_force in the scene or its profile");
}

namespace {

// dhdSetWatchdog is in the SDK's expert section: without expert mode the SDK
// refuses it (DHD_ERROR_EXPERT_MODE_DISABLED). Expert mode is process-wide
// and cannot be queried, so it is on for the one call and off again after,
// whatever happens (a failed dhdEnableExpertMode included: the SDK's state
// is then unknown): nothing of the plugin runs in expert mode otherwise.
class ExpertModeScope {
 public:
  explicit ExpertModeScope(const DhdLibrary& lib) : lib_(lib), on_(lib.enableExpertMode() >= 0) {}
  ~ExpertModeScope() { lib_.disableExpertMode(); }
  ExpertModeScope(const ExpertModeScope&) = delete;
  ExpertModeScope& operator=(const ExpertModeScope&) = delete;
  bool on() const { return on_; }

 private:
  const DhdLibrary& lib_;
  bool on_;
};

}  // namespace

void ForceDimensionDevice::set_watchdog() {
  if (!(settings_.watchdog_s > 0.0)) return;
  const int ticks = std::clamp(static_cast<int>(std::lround(settings_.watchdog_s / dhd::kWatchdogTick_s)),
                               1, dhd::kWatchdogMaxTicks);
  int result = 0, code = dhd::DHD_NO_ERROR;
  {
    const ExpertModeScope expert(*lib_);
    if (!expert.on()) {
      code = lib_->errorGetLast();
      throw DeviceError("forcedimension: turning on the SDK's expert mode (dhdEnableExpertMode), "
                        "which dhdSetWatchdog needs, failed on device " + display_name() + ": " +
                        describe_dhd_error(code, lib_->errorGetStr(code)) +
                        ". Set device.watchdog = 0 to leave the device's watchdog as it is (a "
                        "stalled servo loop then leaves the last force on until the engine stops).");
    }
    result = lib_->setWatchdog(static_cast<unsigned char>(ticks), id());
    if (result < 0) code = lib_->errorGetLast();  // before dhdDisableExpertMode sets its own
  }
  if (result < 0) {
    if (code == dhd::DHD_ERROR_NOT_AVAILABLE || code == dhd::DHD_ERROR_NOT_IMPLEMENTED) {
      warn("forcedimension: device " + display_name() + " has no watchdog (" +
           describe_dhd_error(code, nullptr) +
           "): if the servo loop stalls, the last force stays applied until the engine stops");
      return;
    }
    throw DeviceError("forcedimension: setting the watchdog (dhdSetWatchdog(" +
                      std::to_string(ticks) + " x 125 us)) failed on device " + display_name() +
                      ": " + describe_dhd_error(code, lib_->errorGetStr(code)));
  }
  nominal_.watchdog_ticks = ticks;
}

void ForceDimensionDevice::enable_forces() {
  if (!open_) throw DeviceError("forcedimension: enable_forces() before open()");
  set_watchdog();
  if (lib_->setForce(0.0, 0.0, 0.0, id()) < 0 || lib_->enableForce(dhd::DHD_ON, id()) < 0) {
    const int code = lib_->errorGetLast();
    throw DeviceError("forcedimension: enabling forces (dhdEnableForce(DHD_ON)) failed on device " +
                      display_name() + ": " + describe_dhd_error(code, lib_->errorGetStr(code)));
  }
  forces_enabled_ = true;
}

void ForceDimensionDevice::zero_force_now() noexcept {
  if (!open_ || !lib_) return;
  // Zero, then forces off: the device keeps zero until re-enabled. Either
  // call may fail on a lost device; nothing more can be done from here.
  lib_->setForce(0.0, 0.0, 0.0, id());
  lib_->enableForce(dhd::DHD_OFF, id());
  forces_enabled_ = false;
}

void ForceDimensionDevice::disable_forces() noexcept { zero_force_now(); }

void ForceDimensionDevice::close() noexcept {
  if (!open_) return;
  disable_forces();
  lib_->close(id());
  open_ = false;
}

void ForceDimensionDevice::record_fault(Fault fault, int code, const char* call) noexcept {
  // Keep the first fault: it is the cause, later ones are consequences.
  if (fault_.load(std::memory_order_relaxed) != Fault::none) return;
  fault_code_.store(code, std::memory_order_relaxed);
  fault_call_.store(call, std::memory_order_relaxed);
  fault_.store(fault, std::memory_order_release);
}

void ForceDimensionDevice::record_dhd_fault(const char* call) noexcept {
  // dhdErrorGetLast is per thread: this is the thread that made the call.
  record_fault(Fault::dhd_error, lib_->errorGetLast(), call);
}

// The indices read are below the shortest release's length (15, in 3.5.1).
static_assert(dhd::DHD_STATUS_FORCE < 15 && dhd::DHD_STATUS_FORCEOFFCAUSE < 15);

bool ForceDimensionDevice::poll_status() noexcept {
  // Room for any release's status array (15 to 17 ints): the SDK writes its
  // whole DHD_MAX_STATUS whatever the buffer, and the plugin reads only the
  // entries every release has.
  int status[dhd::kStatusBufferEntries] = {};
  if (lib_->getStatus(status, id()) < 0) {
    record_dhd_fault("dhdGetStatus");
    return false;
  }
  if (status[dhd::DHD_STATUS_FORCE] == 0) {
    record_fault(Fault::forces_off, status[dhd::DHD_STATUS_FORCEOFFCAUSE], "dhdGetStatus");
    return false;
  }
  return true;
}

bool ForceDimensionDevice::read(DeviceState& out) noexcept {
  if (!open_ || fault_.load(std::memory_order_acquire) != Fault::none) return false;
  double p[3], v[3];
  if (lib_->getPosition(&p[0], &p[1], &p[2], id()) < 0) {
    record_dhd_fault("dhdGetPosition");
    zero_force_now();
    return false;
  }
  if (lib_->getLinearVelocity(&v[0], &v[1], &v[2], id()) < 0) {
    record_dhd_fault("dhdGetLinearVelocity");
    zero_force_now();
    return false;
  }
  const Eigen::Vector3d position = from_dhd(p[0], p[1], p[2]);
  const Eigen::Vector3d velocity = from_dhd(v[0], v[1], v[2]);
  if (!position.allFinite() || !velocity.allFinite()) {
    record_fault(Fault::non_finite_position, 0,
                 position.allFinite() ? "dhdGetLinearVelocity" : "dhdGetPosition");
    zero_force_now();
    return false;
  }
  if (forces_enabled_ && ticks_ % kStatusPollTicks == 0 && !poll_status()) {
    zero_force_now();
    return false;
  }
  out.position_m = position;
  out.velocity_m_per_s = velocity;
  out.buttons = lib_->getButtonMask(id());
  out.time_s = static_cast<double>(ticks_) / info_.rate_hz;
  ++ticks_;
  return true;
}

bool ForceDimensionDevice::write(const Eigen::Vector3d& force_N) noexcept {
  if (!force_N.allFinite()) {
    record_fault(Fault::non_finite_force, 0, "write");
    zero_force_now();
    return false;
  }
  if (!open_ || fault_.load(std::memory_order_acquire) != Fault::none) {
    zero_force_now();
    return false;
  }
  // Never command more than the device (or its profile) allows.
  const double norm = force_N.norm();
  const Eigen::Vector3d command =
      norm > info_.max_force_N ? Eigen::Vector3d(force_N * (info_.max_force_N / norm)) : force_N;
  const Eigen::Vector3d f = to_dhd(command);
  const int result = lib_->setForce(f.x(), f.y(), f.z(), id());
  if (result < 0) {
    record_dhd_fault("dhdSetForce");
    zero_force_now();
    return false;
  }
  if (result == dhd::DHD_MOTOR_SATURATED && settings_.stop_on_motor_saturation) {
    record_fault(Fault::motor_saturated, result, "dhdSetForce");
    zero_force_now();
    return false;
  }
  return true;
}

std::string ForceDimensionDevice::last_error() const {
  const std::string device = "forcedimension: device " + display_name();
  const int code = fault_code_.load(std::memory_order_relaxed);
  const std::string call = fault_call_.load(std::memory_order_relaxed);
  switch (fault_.load(std::memory_order_acquire)) {
    case Fault::dhd_error:
      return device + ": " + call + " failed: " + describe_dhd_error(code, vendor_text(code).c_str()) +
             ". Forces were switched off.";
    case Fault::non_finite_position:
      return device + ": " + call + " reported a non-finite value (NaN or Inf); forces were "
             "switched off (an encoder or USB fault, or the device lost its calibration)";
    case Fault::non_finite_force:
      return device + ": a non-finite force (NaN or Inf) was commanded; forces were zeroed";
    case Fault::forces_off:
      return device + " left FORCE mode by itself: " + describe_force_off_cause(code) +
             ". Forces were switched off.";
    case Fault::motor_saturated:
      return device + ": dhdSetForce answered DHD_MOTOR_SATURATED: a motor reached its limit, so "
             "the device could not output the commanded force (at most " +
             std::to_string(info_.max_force_N) + " N here) in this pose. Lower device.max_force or "
             "the scene's forces, or set device.stop_on_motor_saturation=false. Forces were "
             "switched off.";
    case Fault::none: break;
  }
  if (!open_) return device + " is not open";
  return {};
}

}  // namespace haptic::plugins::forcedimension
