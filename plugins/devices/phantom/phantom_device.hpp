#pragma once
// A Phantom (Premium, Desktop, Omni, Touch) driven through OpenHaptics' HD
// library, loaded at run time. The HD scheduler runs the servo loop: each of
// its ticks reads the arm, calls the engine's tick, and commands the force.
// HD units (mm, mm/s, N) are converted to SI here and nowhere else.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "haptic/device.hpp"
#include "haptic/own_scheduler.hpp"
#include "hd_api.hpp"
#include "hd_library.hpp"

namespace haptic::plugins::phantom {

class PhantomDevice final : public Device, public OwnScheduler {
 public:
  struct Settings {
    DeviceInfo profile;                        // from the scene's device section (SI)
    std::string library = "libHD.so";         // $HAPTIC_HD_LIBRARY wins over this
    std::string device_name = "Default PHANToM";  // "" = HD_DEFAULT_DEVICE
    std::filesystem::path scene_dir;           // relative library paths resolve here
    bool max_force_clamping = true;            // also let the HD clamp to its nominal maximum
  };

  // What the HD reported at open(), SI (NaN / 0 = not reported).
  struct Nominal {
    double max_force_N = std::numeric_limits<double>::quiet_NaN();
    double continuous_force_N = std::numeric_limits<double>::quiet_NaN();
    double max_stiffness_N_per_m = std::numeric_limits<double>::quiet_NaN();
    double max_damping_N_s_per_m = std::numeric_limits<double>::quiet_NaN();
    int input_dof = 0;
    int output_dof = 0;
    std::string model;
    std::string serial;
    std::string hd_release;  // the OpenHaptics release, "3.30" (HD_VERSION)
  };

  explicit PhantomDevice(Settings settings);
  ~PhantomDevice() override;

  const DeviceInfo& info() const override { return info_; }
  void open() override;
  void enable_forces() override;
  void disable_forces() noexcept override;
  void close() noexcept override;
  bool read(DeviceState& out) noexcept override;
  bool write(const Eigen::Vector3d& force_N) noexcept override;
  std::string last_error() const override;

  OwnScheduler* own_scheduler() noexcept override { return this; }
  void start_scheduler(ServoCallback tick, void* user) override;
  void stop_scheduler() noexcept override;

  const Nominal& nominal() const { return nominal_; }
  // Things open() worked around (a refused rate, an unreadable limit).
  const std::vector<std::string>& warnings() const { return warnings_; }
  const std::string& library_path() const;
  int calibration_updates() const { return calibration_updates_; }
  hd::HDSchedulerHandle scheduler_handle() const { return servo_handle_; }
  std::uint64_t ticks() const { return ticks_.load(std::memory_order_relaxed); }

 private:
  enum class Fault : int { none, hd_error, non_finite_force };

  static hd::HDCallbackCode servo_callback(void* self) noexcept;
  static hd::HDCallbackCode zero_force_callback(void* self) noexcept;
  static hd::HDCallbackCode initial_state_callback(void* self) noexcept;
  static hd::HDCallbackCode calibration_status_callback(void* self) noexcept;

  void check_release();
  void read_identity_and_limits();
  void set_rate();
  void calibrate();
  // Pops the HD error stack; throws DeviceError saying what failed while `doing`.
  void check(const char* doing);
  void drain_errors() noexcept;
  void warn(const std::string& text);
  void record_fault(const hd::HDErrorInfo& error) noexcept;
  void read_state_in_frame() noexcept;
  void zero_force_now() noexcept;
  std::string display_name() const;

  Settings settings_;
  DeviceInfo info_;
  Nominal nominal_;
  std::vector<std::string> warnings_;
  std::unique_ptr<HdLibrary> lib_;
  hd::HHD handle_ = hd::HD_INVALID_HANDLE;
  hd::HDSchedulerHandle servo_handle_ = 0;  // full 64 bits, never truncated
  bool open_ = false;
  bool hd_scheduler_running_ = false;
  bool servo_scheduled_ = false;
  bool close_pending_ = false;  // close() was called from inside an HD callback
  int calibration_updates_ = 0;
  hd::HDenum calibration_status_ = 0;  // written by calibration_status_callback

  // Servo-thread state: written by the HD scheduler thread.
  ServoCallback tick_ = nullptr;
  void* user_ = nullptr;
  DeviceState state_;
  Eigen::Vector3d command_N_ = Eigen::Vector3d::Zero();
  std::atomic<std::uint64_t> ticks_{0};
  std::atomic<bool> stop_requested_{false};
  std::atomic<Fault> fault_{Fault::none};
  std::atomic<unsigned> fault_code_{0};
  std::atomic<int> fault_internal_{0};
};

}  // namespace haptic::plugins::phantom
