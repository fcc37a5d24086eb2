#pragma once
// A stabilizer turns contacts into the force to command, keeping the
// interaction stable on a sampled, quantized device. Stateful: one instance
// per running engine; reset() returns it to its just-built state.
#include <span>

#include <Eigen/Core>
#include <boost/config.hpp>

#include "haptic/collision.hpp"
#include "haptic/device.hpp"
#include "haptic/signals.hpp"

namespace haptic {

struct TickInput {
  double period_s = 0.0;                 // measured period since the previous tick
  double time_s = 0.0;                   // engine time of this tick
  const DeviceState* device = nullptr;   // measured device state (never null in a tick)
  std::span<const Contact> contacts;     // this tick's contacts
  Eigen::Vector3d previous_force_N = Eigen::Vector3d::Zero();  // force applied since the last tick
};

// compute() never allocates or locks and should not throw (it is not
// noexcept so that the engine can stop a plugin that throws anyway, with
// zero force and a message, instead of terminating).
class BOOST_SYMBOL_VISIBLE Stabilizer : public SignalSource {
 public:
  ~Stabilizer() override;
  // The force to command this tick, N, world frame.
  virtual Eigen::Vector3d compute(const TickInput& in) = 0;
  virtual void reset() = 0;
};

}  // namespace haptic
