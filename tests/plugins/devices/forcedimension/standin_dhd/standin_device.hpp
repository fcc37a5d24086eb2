#pragma once
// The simulated devices behind the stand-in libdhd.so: what each one reports
// and what it was told, plus the faults the hooks armed. One global instance;
// every DHD call takes `mutex` (the engine's servo thread and a test's thread
// may call at once).
#include <array>
#include <climits>
#include <mutex>
#include <string>

#include "haptic/device.hpp"
#include "haptic/simulation.hpp"
#include "standin_dhd.h"
#include "standin_release.hpp"

namespace standin {

inline constexpr int kMaxDevices = 8;
inline constexpr unsigned long kNever = ULONG_MAX;

struct SimDevice {
  int serial = 0;
  int type = DHD_DEVICE_OMEGA3;
  std::string name = "omega.3";
  bool has_wrist = false;
  double max_force_N = 12.0;  // dhdGetMaxForce; negative = no limit
  std::array<double, 3> position_m{}, velocity_m_s{};
  unsigned int buttons = 0;

  bool open = false;
  bool forces_enabled = false;
  int watchdog = -1;
  std::array<double, 3> commanded_N{}, output_N{};
  unsigned long set_force_calls = 0, exceeded_calls = 0;

  // Faults.
  unsigned long lost_after = kNever;  // position/force calls left before the device is lost
  bool lost = false;
  bool saturated = false;
  int force_off_cause = DHD_FORCEOFF_NONE;
  int fail_next_set_force = DHD_NO_ERROR;
};

struct Standin {
  static Standin& instance();
  Standin() { reset(); }
  void reset();
  // The device `id` names (-1: the default device), or null with the error set.
  SimDevice* resolve(char id);
  // Counts one position/force call against an armed loss; false (error set) once lost.
  bool alive(SimDevice& d);

  std::recursive_mutex mutex;
  int count = 1;
  std::array<SimDevice, kMaxDevices> devices;
  int default_id = -1;
  haptic::Device* backend = nullptr;  // device 0's handle when set (engine frame)
  double backend_period_s = 1e-3;
  Release release;              // the SDK release played
  bool expert_mode = false;     // process-wide, as the SDK's
  int fail_expert_mode = DHD_NO_ERROR;
  unsigned long watchdog_refusals = 0;
};

void set_error(int code);

}  // namespace standin
