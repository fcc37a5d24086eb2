#pragma once
// An impedance-type haptic device: the engine reads its position and writes
// a force. World frame as OpenHaptics: x right, y up, z toward the user.
// Everything in SI; a driver converts at its own boundary.
//
// The interface is what every device has: a lifecycle, read and write.
// What only some devices have is an optional capability, asked for by a
// typed accessor that returns null when the device lacks it:
//   simulation()      physics the engine advances (simulation.hpp)
//   recorded_input()  recorded motion that can come to an end (recorded_input.hpp)
//   own_scheduler()   a vendor library that runs the servo thread (own_scheduler.hpp)
#include <cstdint>
#include <limits>
#include <string>

#include <Eigen/Core>
#include <boost/config.hpp>

#include "haptic/signals.hpp"

namespace haptic {

class Simulation;
class RecordedInput;
class OwnScheduler;

struct DeviceInfo {
  std::string model;
  int dof = 3;                                  // actuated axes
  double rate_hz = 1000.0;                      // nominal servo rate
  double max_force_N = 0.0;                     // peak force, per axis norm
  double continuous_force_N = 0.0;              // sustainable force
  double encoder_resolution_m = 0.0;            // position quantum at the tip
  double damping_N_s_per_m = std::numeric_limits<double>::quiet_NaN();  // physical b_m, NaN = unknown
  double mass_kg = std::numeric_limits<double>::quiet_NaN();            // apparent tip mass
  double friction_N = std::numeric_limits<double>::quiet_NaN();         // Coulomb friction
  int delay_samples = 0;                        // computation delay the device adds
  // The box the handle can reach, device frame, m (its end stops);
  // +-inf = unbounded (unknown).
  Eigen::Vector3d workspace_min_m = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector3d workspace_max_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
};

struct DeviceState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // measured (quantized)
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  std::uint32_t buttons = 0;
  double time_s = 0.0;                                   // device time stamp
};

// Lifecycle (the engine calls these in order): open -> enable_forces ->
// {read, write}* -> disable_forces -> close. open() and enable_forces() may
// throw DeviceError; read() and write() never allocate and should not throw:
// they return false on a fault and last_error() says why (the one string
// the fault path copies, once, when the engine stops). They are not
// declared noexcept so that the engine can catch a plugin that throws
// anyway and stop it with zero force instead of terminating.
class BOOST_SYMBOL_VISIBLE Device : public SignalSource {
 public:
  ~Device() override;

  virtual const DeviceInfo& info() const = 0;

  virtual void open() = 0;
  virtual void enable_forces() = 0;
  virtual void disable_forces() noexcept = 0;
  virtual void close() noexcept = 0;

  virtual bool read(DeviceState& out) = 0;
  // The force to hold until the next write, in N (world frame).
  virtual bool write(const Eigen::Vector3d& force_N) = 0;
  virtual std::string last_error() const;

  // Optional capabilities (null: the device has none). The object returned
  // lives as long as the device.
  virtual Simulation* simulation() noexcept;
  virtual const RecordedInput* recorded_input() const noexcept;
  virtual OwnScheduler* own_scheduler() noexcept;
};

}  // namespace haptic
