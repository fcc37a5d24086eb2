#pragma once
// A Force Dimension device (omega, sigma, delta, lambda, Falcon through the
// DHD) driven through the vendor's libdhd.so, loaded at run time. The DHD has
// no scheduler of its own: the engine's real-time loop calls read() and
// write() once per period, and each is one DHD call (plus a status poll every
// few ticks). The DHD works in SI already (m, m/s, N); only the axes are
// permuted here (dhd_frame.hpp).
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dhd_library.hpp"
#include "haptic/device.hpp"

namespace haptic::plugins::forcedimension {

class ForceDimensionDevice final : public Device {
 public:
  struct Settings {
    DeviceInfo profile;                   // from the scene's device section (SI)
    std::string library = "libdhd.so";    // $HAPTIC_DHD_LIBRARY wins over this
    int device_index = -1;                // -1: the first available device (dhdOpen)
    int serial = 0;                       // > 0: open the device with this serial instead
    double watchdog_s = 0.004;            // device-side force timeout, s (0 = leave as is)
    bool stop_on_motor_saturation = true; // DHD_MOTOR_SATURATED stops the run
    std::filesystem::path scene_dir;      // relative library paths resolve here
  };

  // What the DHD reported at open().
  struct Nominal {
    int id = -1;                 // the DHD's device ID, the trailing argument of every call
    int device_count = 0;        // dhdGetDeviceCount at open
    int system_type = 0;         // DHD_DEVICE_*
    std::string system_name;     // dhdGetSystemName
    int serial = 0;              // 0 = not reported
    bool has_wrist = false;      // orientation available (omega.6/.7, sigma.7, ...)
    double max_force_N = std::numeric_limits<double>::quiet_NaN();  // dhdGetMaxForce; NaN = no limit set
    int watchdog_ticks = 0;      // what dhdSetWatchdog was given (125 us each); 0 = not set
    std::string sdk_release;     // dhdGetSDKVersion: "3.11.1"
    int status_entries = 0;      // how many ints this release's dhdGetStatus writes
  };

  // Ticks between two dhdGetStatus polls (a device that left FORCE mode, by
  // its watchdog or button, is noticed within this many periods).
  static constexpr std::uint64_t kStatusPollTicks = 10;

  explicit ForceDimensionDevice(Settings settings);
  ~ForceDimensionDevice() override;

  const DeviceInfo& info() const override { return info_; }
  void open() override;
  void enable_forces() override;
  void disable_forces() noexcept override;
  void close() noexcept override;
  bool read(DeviceState& out) noexcept override;
  bool write(const Eigen::Vector3d& force_N) noexcept override;
  std::string last_error() const override;

  const Nominal& nominal() const { return nominal_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  const std::string& library_path() const;
  bool forces_enabled() const { return forces_enabled_; }

 private:
  enum class Fault : int {
    none,
    dhd_error,            // a DHD call failed: fault_call_, fault_code_
    non_finite_position,  // the DHD reported NaN / Inf
    non_finite_force,     // the engine commanded NaN / Inf
    forces_off,           // the device left FORCE mode by itself: fault_code_ = cause
    motor_saturated,      // dhdSetForce answered DHD_MOTOR_SATURATED
  };

  void open_device();
  void read_identity_and_limits();
  void set_watchdog();
  void report_startup();
  void record_dhd_fault(const char* call) noexcept;
  void record_fault(Fault fault, int code, const char* call) noexcept;
  void zero_force_now() noexcept;
  bool poll_status() noexcept;
  void warn(const std::string& text);
  std::string display_name() const;
  std::string vendor_text(int code) const;
  char id() const { return static_cast<char>(nominal_.id); }

  Settings settings_;
  DeviceInfo info_;
  Nominal nominal_;
  std::vector<std::string> warnings_;
  std::unique_ptr<DhdLibrary> lib_;
  bool open_ = false;
  bool forces_enabled_ = false;
  std::uint64_t ticks_ = 0;  // successful reads since open

  // Set by the servo thread, read by last_error() from any thread.
  std::atomic<Fault> fault_{Fault::none};
  std::atomic<int> fault_code_{0};
  std::atomic<const char*> fault_call_{""};
};

}  // namespace haptic::plugins::forcedimension
