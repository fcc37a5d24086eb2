#pragma once
// Energy bounding (Kim & Ryu 2004): the VE may give back only energy that is
// in a reservoir filled by what the device's own damping b_m dissipates and
// by what the operator puts into the VE:
//   E(n) = E(n-1) + b_m*|dx|^2/T - u(n-1) . dx,   dx = x(n) - x(n-1),
// and the commanded force is bounded so that one sample cannot release more
// than the reservoir holds: over a sample the held force u does at most
// max_dx (|u|*|dx| - b_m*|dx|^2/T) = |u|^2*T/(4*b_m) of net work on the
// device, so
//   |u(n)| <= sqrt(4*E(n)*b_m/T),
// which keeps E >= 0 for every motion. The force direction is that of the
// plain material spring-damper summed over contacts; only its magnitude is
// bounded. E is capped at max_reservoir (free motion would otherwise store
// unbounded credit) and floored at 0 (only a force other than ours, e.g.
// during a stabilizer swap, could push it below).
#include <array>
#include <string>
#include <vector>

#include "haptic/stabilizer.hpp"

namespace haptic::plugins::energy_bounding {

struct EnergyBoundingParameters {
  double device_damping_N_s_per_m = 0.5;  // b_m
  double max_reservoir_J = 1.0;
};

class EnergyBoundingStabilizer final : public Stabilizer {
 public:
  explicit EnergyBoundingStabilizer(const EnergyBoundingParameters& parameters);
  Eigen::Vector3d compute(const TickInput& in) noexcept override;
  void reset() override;
  const std::vector<std::string>& signal_names() const override;
  void read_signals(std::span<double> out) const noexcept override;

  double reservoir_J() const { return reservoir_; }

 private:
  enum Signal { kReservoir, kBound, kForce, kDesired, kBounded, kPenetration, kContacts, kSignalCount };
  EnergyBoundingParameters p_;
  double reservoir_ = 0.0;
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  bool has_position_ = false;
  std::vector<std::string> names_;
  std::array<double, kSignalCount> values_{};
};

}  // namespace haptic::plugins::energy_bounding
