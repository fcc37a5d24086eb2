#pragma once
// The capability of a device whose vendor library runs the servo thread
// (OpenHaptics' HD scheduler): Device::own_scheduler() returns it. The
// driver (simulator.hpp) then hands it the tick instead of running its own
// loop; such a device runs alone in its rig.
#include <boost/config.hpp>

namespace haptic {

// Called by the device's scheduler once per period; returns false to stop it.
using ServoCallback = bool (*)(void* user) noexcept;

class BOOST_SYMBOL_VISIBLE OwnScheduler {
 public:
  virtual ~OwnScheduler();
  // Calls `tick(user)` from the vendor's servo thread until it returns
  // false or stop_scheduler() is called. May throw DeviceError.
  virtual void start_scheduler(ServoCallback tick, void* user) = 0;
  virtual void stop_scheduler() noexcept = 0;
};

}  // namespace haptic
