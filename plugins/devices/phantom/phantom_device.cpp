#include "phantom_device.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "haptic/errors.hpp"
#include "hd_error_table.hpp"
#include "hd_release.hpp"

namespace haptic::plugins::phantom {
namespace {

// The HD boundary: positions in mm, velocities in mm/s, forces in N,
// stiffness in N/mm, damping in N*s/mm.
constexpr double kMetrePerMillimetre = 1e-3;
constexpr double kPerMillimetreToPerMetre = 1e3;  // N/mm -> N/m, N*s/mm -> N*s/m
constexpr hd::HDulong kFallbackRateHz = 1000;   // every Phantom model runs at 1 kHz
constexpr int kMaxCalibrationUpdates = 100;

// True on the HD scheduler thread while one of this plugin's callbacks runs.
// The engine may stop (disable, close) from inside its tick; the HD cannot
// unschedule, stop its scheduler or close the device from its own thread, so
// those steps wait for the next call from another thread.
thread_local bool t_in_hd_callback = false;
struct InCallback {
  InCallback() { t_in_hd_callback = true; }
  ~InCallback() { t_in_hd_callback = false; }
};

std::string hex(unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%X", value);
  return text;
}

const char* manual_calibration_instructions(hd::HDint style) {
  if (style & hd::HD_CALIBRATION_INKWELL)
    return "put the stylus into its inkwell (the holder on the base) and keep it there while "
           "the device opens, then run again";
  if (style & hd::HD_CALIBRATION_ENCODER_RESET)
    return "hold the arm in its reset (home) position as the device's manual shows, reset "
           "the encoders there (the vendor's PHANToM Test / diagnostic tool does it), then run "
           "again";
  if (style & hd::HD_CALIBRATION_AUTO)
    return "move the arm slowly through its whole workspace, to every limit, until the "
           "device has seen its range, then run again";
  return "calibrate it with the vendor's diagnostic tool (PHANToM Test / Touch diagnostic), "
         "then run again";
}

}  // namespace

PhantomDevice::PhantomDevice(Settings settings)
    : settings_(std::move(settings)), info_(settings_.profile) {}

PhantomDevice::~PhantomDevice() { close(); }

std::string PhantomDevice::display_name() const {
  return settings_.device_name.empty() ? std::string("HD_DEFAULT_DEVICE")
                                       : "\"" + settings_.device_name + "\"";
}

const std::string& PhantomDevice::library_path() const {
  static const std::string none;
  return lib_ ? lib_->path() : none;
}

void PhantomDevice::warn(const std::string& text) {
  warnings_.push_back(text);
  std::cerr << "haptic: warning: " << text << '\n';
}

void PhantomDevice::drain_errors() noexcept {
  if (!lib_) return;
  for (int i = 0; i < 32; ++i)  // bounded: a broken library must not hang us
    if (lib_->getError().errorCode == hd::HD_SUCCESS) return;
}

void PhantomDevice::check(const char* doing) {
  const hd::HDErrorInfo e = lib_->getError();
  if (e.errorCode == hd::HD_SUCCESS) return;
  drain_errors();
  throw DeviceError("phantom: " + std::string(doing) + " failed on device " + display_name() +
                    " (" + lib_->path() + "): " +
                    describe_hd_error(e.errorCode, e.internalErrorCode,
                                      lib_->getErrorString(e.errorCode)));
}

void PhantomDevice::open() {
  if (open_) return;
  lib_ = HdLibrary::load(HdLibrary::candidates(settings_.library, settings_.scene_dir));
  drain_errors();
  fault_.store(Fault::none);
  ticks_.store(0);
  warnings_.clear();
  calibration_updates_ = 0;
  info_ = settings_.profile;
  nominal_ = Nominal{};

  const char* name = settings_.device_name.empty() ? nullptr : settings_.device_name.c_str();
  handle_ = lib_->initDevice(name);
  const hd::HDErrorInfo e = lib_->getError();
  if (e.errorCode != hd::HD_SUCCESS || handle_ == hd::HD_INVALID_HANDLE) {
    drain_errors();
    // A handle that came with an error may still hold the device open.
    if (handle_ != hd::HD_INVALID_HANDLE) {
      lib_->disableDevice(handle_);
      drain_errors();
      handle_ = hd::HD_INVALID_HANDLE;
    }
    throw DeviceError(
        "phantom: cannot open device " + display_name() + " through " + lib_->path() + ": " +
        (e.errorCode != hd::HD_SUCCESS
             ? describe_hd_error(e.errorCode, e.internalErrorCode, lib_->getErrorString(e.errorCode))
             : std::string("hdInitDevice returned HD_INVALID_HANDLE")) +
        ". The name must be one configured with PHANToM Configuration / Touch_Setup; set it "
        "with the scene's device.device_name (e.g. --set device.device_name=\"Default PHANToM\").");
  }
  open_ = true;
  try {
    lib_->makeCurrentDevice(handle_);
    check("making the device current");
    check_release();
    read_identity_and_limits();
    set_rate();
    lib_->startScheduler();
    check("starting the HD scheduler (hdStartScheduler)");
    hd_scheduler_running_ = true;
    calibrate();
    lib_->scheduleSynchronous(&initial_state_callback, this, hd::HD_MAX_SCHEDULER_PRIORITY);
    check("reading the initial position");
  } catch (...) {
    close();
    throw;
  }
  std::cerr << "haptic: phantom: device " << display_name() << " (" << info_.model
            << "), through OpenHaptics " << nominal_.hd_release << " (" << lib_->path() << ")\n";
}

// Before anything else is read: a release the plugin does not support is
// refused, and open() closes the device again, its force output never on.
void PhantomDevice::check_release() {
  const char* reported = lib_->getString(hd::HD_VERSION);
  const std::string shown = printable_hd_string(reported);
  const hd::HDErrorInfo e = lib_->getError();
  const std::string advice = std::string(". Supported: ") + hd_supported_releases() +
                             ". Install a supported OpenHaptics and point HAPTIC_HD_LIBRARY at its "
                             "libHD.so (docs/phantom.md).";
  if (e.errorCode != hd::HD_SUCCESS) {
    drain_errors();
    throw DeviceError("phantom: " + lib_->path() + " did not report its OpenHaptics release: "
                      "hdGetString(HD_VERSION) failed: " +
                      describe_hd_error(e.errorCode, e.internalErrorCode, nullptr) + advice);
  }
  HdRelease release;
  if (!parse_hd_release(reported, release))
    throw DeviceError("phantom: " + lib_->path() + " reports OpenHaptics release \"" + shown +
                      "\" (HD_VERSION), which the plugin cannot read as one" + advice);
  switch (hd_support(release)) {
    case HdSupport::refused:
      throw DeviceError("phantom: " + lib_->path() + " is OpenHaptics " + release.text() +
                        " (HD_VERSION \"" + shown + "\"), which this plugin does not support" + advice);
    case HdSupport::unconfirmed:
      warn("phantom: " + lib_->path() + " is OpenHaptics " + release.text() + " (HD_VERSION \"" + shown +
           "\"): the plugin's HD declarations were checked against the 3.30 headers, not this "
           "release's. Before trusting forces, make the hardware checks of docs/phantom.md");
      break;
    case HdSupport::supported: break;
  }
  nominal_.hd_release = release.text();
}

namespace {
constexpr double kPlausibleForceN[2] = {0.01, 1000.0};  // limits a Phantom can report, N
}  // namespace

void PhantomDevice::read_identity_and_limits() {
  auto text = [&](hd::HDenum what, const char* label) {
    const char* s = lib_->getString(what);
    std::string value = s ? s : "";
    const hd::HDErrorInfo e = lib_->getError();
    if (e.errorCode != hd::HD_SUCCESS) {
      drain_errors();
      warn(std::string("phantom: the device did not report its ") + label + ": " +
           describe_hd_error(e.errorCode, e.internalErrorCode, nullptr));
      return std::string();
    }
    return value;
  };
  auto number = [&](hd::HDenum what, const char* label) {
    double v = std::numeric_limits<double>::quiet_NaN();
    lib_->getDoublev(what, &v);
    const hd::HDErrorInfo e = lib_->getError();
    if (e.errorCode != hd::HD_SUCCESS) {
      drain_errors();
      warn(std::string("phantom: the device did not report its ") + label + "; using the profile");
      return std::numeric_limits<double>::quiet_NaN();
    }
    return v;
  };
  auto integer = [&](hd::HDenum what) {
    hd::HDint v = 0;
    lib_->getIntegerv(what, &v);
    if (lib_->getError().errorCode != hd::HD_SUCCESS) {
      drain_errors();
      return 0;
    }
    return static_cast<int>(v);
  };

  nominal_.model = text(hd::HD_DEVICE_MODEL_TYPE, "model");
  nominal_.serial = text(hd::HD_DEVICE_SERIAL_NUMBER, "serial number");
  nominal_.max_force_N = number(hd::HD_NOMINAL_MAX_FORCE, "nominal maximum force");
  nominal_.continuous_force_N =
      number(hd::HD_NOMINAL_MAX_CONTINUOUS_FORCE, "nominal continuous force");
  nominal_.max_stiffness_N_per_m =
      number(hd::HD_NOMINAL_MAX_STIFFNESS, "nominal maximum stiffness") * kPerMillimetreToPerMetre;
  nominal_.max_damping_N_s_per_m =
      number(hd::HD_NOMINAL_MAX_DAMPING, "nominal maximum damping") * kPerMillimetreToPerMetre;
  nominal_.input_dof = integer(hd::HD_INPUT_DOF);
  nominal_.output_dof = integer(hd::HD_OUTPUT_DOF);

  // The device's own facts win; the profile fills what the HD does not
  // report (damping, mass, friction, encoder resolution, delay). For force
  // limits the lower of profile and device wins: never command more than
  // either allows.
  if (!nominal_.model.empty()) info_.model = nominal_.model;
  // A reported limit outside what any Phantom has (a denormal, 1e300) is a
  // broken answer, not a limit: the profile's stands. N.
  auto lower = [&](double profile, double device) {
    if (!(device > 0.0)) return profile;
    if (!(device >= kPlausibleForceN[0] && device <= kPlausibleForceN[1])) {
      warn("phantom: the device reported a force limit of " + std::to_string(device) +
           " N, outside any Phantom's; using the profile's");
      return profile;
    }
    if (!(profile > 0.0)) return device;
    return std::min(profile, device);
  };
  info_.max_force_N = lower(info_.max_force_N, nominal_.max_force_N);
  info_.continuous_force_N =
      std::min(lower(info_.continuous_force_N, nominal_.continuous_force_N), info_.max_force_N);
  if (nominal_.output_dof > 0) info_.dof = std::min(info_.dof, std::min(3, nominal_.output_dof));
  if (!(info_.max_force_N > 0.0))
    throw DeviceError("phantom: device " + display_name() +
                      " reports no maximum force and the profile gives none: set "
                      "device.max_force in the scene or its profile");
}

void PhantomDevice::set_rate() {
  const auto wanted = static_cast<hd::HDulong>(std::lround(info_.rate_hz));
  lib_->setSchedulerRate(wanted);
  const hd::HDErrorInfo e = lib_->getError();
  if (e.errorCode == hd::HD_SUCCESS) {
    info_.rate_hz = static_cast<double>(wanted);
    return;
  }
  drain_errors();
  const bool refused = e.errorCode == hd::HD_INVALID_VALUE || e.errorCode == hd::HD_TIMER_ERROR;
  if (!refused || wanted == kFallbackRateHz)
    throw DeviceError("phantom: setting the servo rate to " + std::to_string(wanted) +
                      " Hz failed on device " + display_name() + ": " +
                      describe_hd_error(e.errorCode, e.internalErrorCode,
                                        lib_->getErrorString(e.errorCode)));
  warn("phantom: device " + display_name() + " refused a servo rate of " +
       std::to_string(wanted) + " Hz (" +
       describe_hd_error(e.errorCode, e.internalErrorCode, nullptr) + "); running at " +
       std::to_string(kFallbackRateHz) + " Hz instead");
  lib_->setSchedulerRate(kFallbackRateHz);
  check("setting the fallback servo rate of 1000 Hz");
  info_.rate_hz = static_cast<double>(kFallbackRateHz);
}

hd::HDCallbackCode PhantomDevice::calibration_status_callback(void* self) noexcept {
  const InCallback scope;
  auto& d = *static_cast<PhantomDevice*>(self);
  d.lib_->beginFrame(d.handle_);
  d.calibration_status_ = d.lib_->checkCalibration();
  d.lib_->endFrame(d.handle_);
  return hd::HD_CALLBACK_DONE;
}

void PhantomDevice::calibrate() {
  hd::HDint styles = 0;
  lib_->getIntegerv(hd::HD_CALIBRATION_STYLE, &styles);
  if (lib_->getError().errorCode != hd::HD_SUCCESS) {
    drain_errors();
    styles = 0;
  }
  // Prefer automatic, then inkwell, then encoder reset (least user effort).
  hd::HDint style = 0;
  if (styles & hd::HD_CALIBRATION_ENCODER_RESET) style = hd::HD_CALIBRATION_ENCODER_RESET;
  if (styles & hd::HD_CALIBRATION_INKWELL) style = hd::HD_CALIBRATION_INKWELL;
  if (styles & hd::HD_CALIBRATION_AUTO) style = hd::HD_CALIBRATION_AUTO;

  for (int attempt = 0;; ++attempt) {
    // The status is read inside a frame on the scheduler thread.
    lib_->scheduleSynchronous(&calibration_status_callback, this, hd::HD_MAX_SCHEDULER_PRIORITY);
    check("checking the calibration (hdCheckCalibration)");
    const hd::HDenum status = calibration_status_;
    if (status == hd::HD_CALIBRATION_OK) return;
    if (status == hd::HD_CALIBRATION_NEEDS_MANUAL_INPUT)
      throw DeviceError("phantom: device " + display_name() +
                        " needs manual calibration (HD_CALIBRATION_NEEDS_MANUAL_INPUT): " +
                        manual_calibration_instructions(style ? style : styles) +
                        ". Forces stay off until it is calibrated.");
    if (status != hd::HD_CALIBRATION_NEEDS_UPDATE)
      throw DeviceError("phantom: device " + display_name() +
                        " answered hdCheckCalibration with an unknown status " + hex(status));
    if (attempt >= kMaxCalibrationUpdates)
      throw DeviceError("phantom: device " + display_name() + " still needs a calibration update "
                        "after " + std::to_string(kMaxCalibrationUpdates) +
                        " updates (HD_CALIBRATION_NEEDS_UPDATE); recalibrate it with the "
                        "vendor's diagnostic tool");
    lib_->updateCalibration(static_cast<hd::HDenum>(style));
    check("updating the calibration (hdUpdateCalibration)");
    ++calibration_updates_;
  }
}

void PhantomDevice::read_state_in_frame() noexcept {
  double p[3] = {0, 0, 0}, v[3] = {0, 0, 0};
  hd::HDint buttons = 0;
  lib_->getDoublev(hd::HD_CURRENT_POSITION, p);
  lib_->getDoublev(hd::HD_CURRENT_VELOCITY, v);
  lib_->getIntegerv(hd::HD_CURRENT_BUTTONS, &buttons);
  state_.position_m = Eigen::Vector3d(p[0], p[1], p[2]) * kMetrePerMillimetre;
  state_.velocity_m_per_s = Eigen::Vector3d(v[0], v[1], v[2]) * kMetrePerMillimetre;
  state_.buttons = static_cast<std::uint32_t>(buttons);
  state_.time_s = static_cast<double>(ticks_.load(std::memory_order_relaxed)) / info_.rate_hz;
}

hd::HDCallbackCode PhantomDevice::initial_state_callback(void* self) noexcept {
  const InCallback scope;
  auto& d = *static_cast<PhantomDevice*>(self);
  d.lib_->beginFrame(d.handle_);
  d.read_state_in_frame();
  d.lib_->endFrame(d.handle_);
  return hd::HD_CALLBACK_DONE;
}

hd::HDCallbackCode PhantomDevice::zero_force_callback(void* self) noexcept {
  const InCallback scope;
  auto& d = *static_cast<PhantomDevice*>(self);
  const double zero[3] = {0, 0, 0};
  d.lib_->beginFrame(d.handle_);
  d.lib_->setDoublev(hd::HD_CURRENT_FORCE, zero);
  d.lib_->endFrame(d.handle_);
  return hd::HD_CALLBACK_DONE;
}

void PhantomDevice::record_fault(const hd::HDErrorInfo& error) noexcept {
  // Keep the first fault: it is the cause, later ones are consequences.
  if (fault_.load(std::memory_order_relaxed) != Fault::none) return;
  fault_code_.store(error.errorCode, std::memory_order_relaxed);
  fault_internal_.store(error.internalErrorCode, std::memory_order_relaxed);
  fault_.store(Fault::hd_error, std::memory_order_release);
}

// The servo tick, on the HD scheduler thread at maximum priority.
hd::HDCallbackCode PhantomDevice::servo_callback(void* self) noexcept {
  const InCallback scope;
  auto& d = *static_cast<PhantomDevice*>(self);
  const HdLibrary& hd = *d.lib_;
  const double zero[3] = {0, 0, 0};
  hd.beginFrame(d.handle_);
  if (d.stop_requested_.load(std::memory_order_acquire)) {
    hd.setDoublev(hd::HD_CURRENT_FORCE, zero);
    hd.endFrame(d.handle_);
    d.drain_errors();
    return hd::HD_CALLBACK_DONE;
  }
  d.read_state_in_frame();
  hd::HDErrorInfo e = hd.getError();
  if (e.errorCode != hd::HD_SUCCESS) d.record_fault(e);

  // The engine's tick calls read() and write(); with a fault recorded,
  // read() fails and the engine stops itself (and tells run() to finish).
  const bool go = d.tick_ ? d.tick_(d.user_) : true;
  bool faulted = d.fault_.load(std::memory_order_acquire) != Fault::none;
  const bool stopping = d.stop_requested_.load(std::memory_order_acquire);  // set by the tick?
  const double force[3] = {d.command_N_.x(), d.command_N_.y(), d.command_N_.z()};
  hd.setDoublev(hd::HD_CURRENT_FORCE, (go && !faulted && !stopping) ? force : zero);
  hd.endFrame(d.handle_);

  if (!faulted) {
    e = hd.getError();
    if (e.errorCode != hd::HD_SUCCESS) {
      d.record_fault(e);
      faulted = true;
      // One more engine tick outside the frame: read() reports the fault so
      // the engine zeroes its command and stops; nothing reaches the motors.
      if (d.tick_) d.tick_(d.user_);
    }
  }
  if (faulted) {
    d.command_N_.setZero();
    hd.disable(hd::HD_FORCE_OUTPUT);  // the device keeps zero force until re-enabled
    d.drain_errors();
    return hd::HD_CALLBACK_DONE;
  }
  d.ticks_.fetch_add(1, std::memory_order_relaxed);
  return (go && !stopping) ? hd::HD_CALLBACK_CONTINUE : hd::HD_CALLBACK_DONE;
}

void PhantomDevice::enable_forces() {
  if (!open_) throw DeviceError("phantom: enable_forces() before open()");
  lib_->enable(hd::HD_FORCE_OUTPUT);
  check("enabling force output (hdEnable(HD_FORCE_OUTPUT))");
  if (settings_.max_force_clamping) {
    lib_->enable(hd::HD_MAX_FORCE_CLAMPING);
    if (lib_->getError().errorCode != hd::HD_SUCCESS) {
      drain_errors();
      warn("phantom: the device refused HD_MAX_FORCE_CLAMPING; the plugin still clamps to " +
           std::to_string(info_.max_force_N) + " N");
    }
  }
}

void PhantomDevice::zero_force_now() noexcept {
  // command_N_ belongs to the servo thread while the servo is scheduled;
  // from outside, stop_requested_ (set by the callers) makes it send zero.
  if (t_in_hd_callback || !servo_scheduled_) command_N_.setZero();
  // Inside a callback the servo frame itself writes zero (stop_requested_).
  if (open_ && hd_scheduler_running_ && !t_in_hd_callback) {
    lib_->scheduleSynchronous(&zero_force_callback, this, hd::HD_MAX_SCHEDULER_PRIORITY);
    drain_errors();
  }
}

void PhantomDevice::disable_forces() noexcept {
  if (!open_) return;
  // Forces off ends the servo callback too: it sends zero and finishes.
  if (t_in_hd_callback || servo_scheduled_) stop_requested_.store(true, std::memory_order_release);
  zero_force_now();
  lib_->disable(hd::HD_FORCE_OUTPUT);
  if (!t_in_hd_callback) drain_errors();  // the servo callback drains its own
}

void PhantomDevice::start_scheduler(ServoCallback tick, void* user) {
  if (!open_) throw DeviceError("phantom: start_scheduler() before open()");
  if (close_pending_) throw DeviceError("phantom: start_scheduler() after the device was closed");
  if (servo_scheduled_) throw DeviceError("phantom: the servo callback is already scheduled");
  tick_ = tick;
  user_ = user;
  stop_requested_.store(false, std::memory_order_release);
  servo_handle_ = lib_->scheduleAsynchronous(&servo_callback, this, hd::HD_MAX_SCHEDULER_PRIORITY);
  try {
    check("scheduling the servo callback (hdScheduleAsynchronous)");
  } catch (...) {
    // The handle that came with the error may still be scheduled.
    lib_->unschedule(servo_handle_);
    drain_errors();
    tick_ = nullptr;
    user_ = nullptr;
    throw;
  }
  servo_scheduled_ = true;
}

void PhantomDevice::stop_scheduler() noexcept {
  if (!open_) return;
  if (t_in_hd_callback) {
    // The servo callback sees this, writes zero and returns HD_CALLBACK_DONE.
    stop_requested_.store(true, std::memory_order_release);
    command_N_.setZero();
    return;
  }
  if (servo_scheduled_) {
    stop_requested_.store(true, std::memory_order_release);
    zero_force_now();
    lib_->unschedule(servo_handle_);
    drain_errors();
    servo_scheduled_ = false;
    command_N_.setZero();  // the servo no longer runs: this thread owns it again
    tick_ = nullptr;
    user_ = nullptr;
  }
  if (close_pending_) close();
}

void PhantomDevice::close() noexcept {
  if (!open_) return;
  if (t_in_hd_callback) {
    // Zero force and forces off now; the rest from the next outside call
    // (stop_scheduler(), close() or the destructor).
    disable_forces();
    stop_scheduler();
    close_pending_ = true;
    return;
  }
  close_pending_ = false;
  stop_scheduler();
  disable_forces();
  if (hd_scheduler_running_) {
    lib_->stopScheduler();
    hd_scheduler_running_ = false;
  }
  lib_->disableDevice(handle_);
  drain_errors();
  handle_ = hd::HD_INVALID_HANDLE;
  open_ = false;
}

bool PhantomDevice::read(DeviceState& out) noexcept {
  if (!open_ || fault_.load(std::memory_order_acquire) != Fault::none) return false;
  out = state_;
  return true;
}

bool PhantomDevice::write(const Eigen::Vector3d& force_N) noexcept {
  if (!force_N.allFinite()) {
    command_N_.setZero();
    if (fault_.load(std::memory_order_relaxed) == Fault::none)
      fault_.store(Fault::non_finite_force, std::memory_order_release);
    return false;
  }
  // Never command more than the device (or its profile) allows.
  const double norm = force_N.norm();
  command_N_ = norm > info_.max_force_N ? Eigen::Vector3d(force_N * (info_.max_force_N / norm))
                                        : force_N;
  return open_ && fault_.load(std::memory_order_acquire) == Fault::none;
}

std::string PhantomDevice::last_error() const {
  switch (fault_.load(std::memory_order_acquire)) {
    case Fault::hd_error: {
      const unsigned code = fault_code_.load();
      return "phantom: device " + display_name() + " (" + info_.model + "): " +
             describe_hd_error(code, fault_internal_.load(),
                               lib_ ? lib_->getErrorString(code) : nullptr) +
             ". Forces were switched off.";
    }
    case Fault::non_finite_force:
      return "phantom: a non-finite force (NaN or Inf) was commanded; forces were zeroed";
    case Fault::none: break;
  }
  if (!open_) return "phantom: device " + display_name() + " is not open";
  return {};
}

}  // namespace haptic::plugins::phantom
