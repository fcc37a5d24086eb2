#pragma once
// The engine: one device, one collision backend, one active stabilizer and
// the safety layer, run one tick at a time:
//   read device -> query collision -> stabilize -> blend -> friction ->
//   safety -> write force.
// tick() never allocates, locks, logs or throws; on a fault it zeroes the
// force and keeps the reason in a buffer reserved at construction (the
// device's last_error() string is the one copy the fault path may make).
// Building an engine from a scene is the scene builder's (scene_builder.hpp);
// driving it in a loop is the simulator's (simulator.hpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <boost/config.hpp>

#include "haptic/collision.hpp"
#include "haptic/device.hpp"
#include "haptic/safety.hpp"
#include "haptic/stabilizer.hpp"
#include "haptic/surface_friction.hpp"

namespace haptic {

struct EngineOptions {
  std::size_t max_contacts = 16;
  double swap_blend_s = 0.05;  // stabilizer swaps cross-fade over this time
  std::size_t stuck_ticks = 100;  // device time stamp frozen this long = stuck device
  SafetyOptions safety;
};

// What one tick saw and did, SI, world frame.
struct TickRecord {
  double time_s = 0.0;
  DeviceState device;
  Eigen::Vector3d proxy_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d commanded_force_N = Eigen::Vector3d::Zero();  // stabilizer output + surface friction
  Eigen::Vector3d applied_force_N = Eigen::Vector3d::Zero();    // after the safety layer
  std::size_t contact_count = 0;
  double penetration_m = 0.0;  // deepest contact, 0 in free space
};

class BOOST_SYMBOL_VISIBLE Engine {
 public:
  Engine(std::unique_ptr<Device> device, std::unique_ptr<CollisionBackend> collision,
         std::unique_ptr<Stabilizer> stabilizer, EngineOptions options = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Lifecycle: start() opens the device and enables forces (may throw
  // DeviceError); stop() zeroes the force, disables and closes. Idempotent.
  void start();
  void stop() noexcept;
  // Started, not stopped, and no fault: ticks compute forces.
  bool running() const { return started_ && !stopped_ && !forces_off_; }

  // One servo tick of `period_s` (the measured period). Returns false once
  // the engine has stopped on a fault; the force is then zero.
  bool tick(double period_s) noexcept;

  // Emergency stop from the servo thread: zero force and forces off now;
  // the device is closed by stop().
  void emergency_stop(const char* reason) noexcept;

  // Replaces the active stabilizer at this tick boundary; the force is
  // cross-faded from the old to the new one over options().swap_blend_s.
  // Returns the instance that is no longer needed (delete it off the servo
  // thread), or null while a blend still needs it.
  std::unique_ptr<Stabilizer> swap_stabilizer(std::unique_ptr<Stabilizer> next) noexcept;
  // The previous stabilizer once its blend has finished (null otherwise).
  std::unique_ptr<Stabilizer> take_retired() noexcept;
  // How far the current swap's cross-fade has come: 0 -> 1; 1 when none.
  double blend_fraction() const noexcept {
    if (!blending_from_ || options_.swap_blend_s <= 0.0) return 1.0;
    return blend_elapsed_s_ >= options_.swap_blend_s ? 1.0 : blend_elapsed_s_ / options_.swap_blend_s;
  }

  // Back to the initial state (a simulated device with `seed`, proxy,
  // stabilizer, safety, time), for exact replays.
  void reset(std::uint64_t seed);

  Device& device() { return *device_; }
  CollisionBackend& collision() { return *collision_; }
  Stabilizer& stabilizer() { return *stabilizer_; }
  const Stabilizer& stabilizer() const { return *stabilizer_; }
  const SafetyFilter& safety() const { return safety_; }
  SafetyFilter& safety() { return safety_; }
  const EngineOptions& options() const { return options_; }
  const TickRecord& last() const { return last_; }
  std::span<const Contact> contacts() const { return {contacts_.data(), last_.contact_count}; }
  // Why the engine stopped on its own ("" while running or after stop()).
  const std::string& fault() const { return fault_; }

  // Columns of record_row(): engine columns, then "device.*", "stabilizer.*".
  std::vector<std::string> record_columns() const;
  // Fills one row of the last tick (size record_columns().size()).
  void record_row(std::span<double> row) const noexcept;

 private:
  void fail(const char* component, const char* message) noexcept;
  void zero_and_disable() noexcept;

  std::unique_ptr<Device> device_;
  std::unique_ptr<CollisionBackend> collision_;
  std::unique_ptr<Stabilizer> stabilizer_;
  std::unique_ptr<Stabilizer> blending_from_;  // previous stabilizer during a swap blend
  std::unique_ptr<Stabilizer> retired_;
  double blend_elapsed_s_ = 0.0;
  EngineOptions options_;
  SafetyFilter safety_;
  SurfaceFriction friction_;
  std::vector<Contact> contacts_;
  TickRecord last_;
  std::string fault_;
  bool started_ = false;
  bool stopped_ = false;
  bool forces_off_ = false;
  std::size_t stuck_ticks_ = 0;
  std::size_t device_signal_count_ = 0;
  std::size_t stabilizer_signal_count_ = 0;
};

}  // namespace haptic
