#pragma once
// The simulated device behind the stand-in libHD.so: one arm whose tip is a
// point mass with viscous damping, an error stack, a calibration state, and a
// scheduler thread that calls the scheduled callbacks once per tick in
// priority order. One global instance; every HD call takes `mutex` (the
// scheduler thread holds it for the whole tick, so hdUnschedule returning
// means the callback is not running).
#include <array>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "haptic/device.hpp"
#include "haptic/simulation.hpp"
#include "standin_hd.h"

namespace standin {

struct Callback {
  HDSchedulerHandle handle;
  HDSchedulerCallback function;
  void* data;
  HDushort priority;
  bool synchronous;
  bool* done;  // synchronous: set when the callback returned HD_CALLBACK_DONE
};

inline constexpr std::size_t kMaxCallbacks = 32;  // then HD_SCHEDULER_FULL

class StandinDevice {
 public:
  static StandinDevice& instance();

  void reset();  // stops the scheduler; call without holding `mutex`
  bool add_callback(const Callback& c);  // false when full
  void push_error(HDerror code, int internal = 0);
  HDErrorInfo pop_error();
  void start_scheduler();
  void stop_scheduler();  // call without holding `mutex`
  void end_frame_commit();
  void step(double dt_s);  // tip dynamics over one tick
  void sample_backend();   // state from the backend (at a frame's begin)

  std::recursive_mutex mutex;
  std::condition_variable_any sync_done;

  // Configuration (hooks).
  std::string device_name;
  // The OpenHaptics release played: what hdGetString(HD_VERSION) answers;
  // unset, it fails with HD_INVALID_ENUM.
  std::string release;
  bool release_set = true;
  double max_force_N = 0, continuous_force_N = 0;
  double max_stiffness_N_per_mm = 0, max_damping_N_s_per_mm = 0;
  std::vector<unsigned long> rates_hz;
  HDint calibration_styles = 0;
  HDenum calibration_status = 0;
  int updates_needed = 0;
  double mass_kg = 0, damping_N_s_per_m = 0;
  std::array<double, 3> external_N{};
  bool frozen = false;
  // When set, the tip is this device's (the simulated device plugin's):
  // frames read its measured state, each tick writes it the output force
  // and advances it one period. Not owned.
  haptic::Device* backend = nullptr;
  bool hold_until_servo = false;  // no motion while no asynchronous callback is scheduled
  bool free_running = false;
  int buttons = 0;

  // Device state (SI inside; the API converts to mm).
  bool open = false;
  HHD handle = 0;
  bool force_output = false;
  bool clamping = false;
  int frame_depth = 0;
  std::array<double, 3> position_m{}, velocity_m_per_s{};
  std::array<double, 3> commanded_N{}, output_N{};
  std::deque<HDErrorInfo> errors;
  HDerror pending_error = HD_SUCCESS;
  unsigned long long pending_after_frames = 0;
  HDerror pending_rate_error = HD_SUCCESS;
  int calibration_updates = 0;
  unsigned long long frames = 0;

  // Scheduler.
  unsigned long rate_hz = 1000;
  std::vector<Callback> callbacks;
  HDSchedulerHandle next_handle = 0;
  HDushort last_priority = 0;
  std::atomic<bool> running{false};
  std::atomic<unsigned long long> ticks{0};
  std::thread thread;
  std::thread::id scheduler_thread_id;

 private:
  StandinDevice();
  void run_scheduler();
  void tick();
};

}  // namespace standin
