#pragma once
// The seed's "no stabilizing controller": along each contact normal the
// material's own spring and damper, f = K*e + B*de/dt (unilateral, never
// pulls), summed over contacts. The baseline every other stabilizer is
// compared with; unstable on a Phantom-like device once K exceeds about
// 2*b_m/T plus what the hand dissipates.
#include <array>
#include <string>
#include <vector>

#include "haptic/stabilizer.hpp"

namespace haptic::plugins::none {

class NoneStabilizer final : public Stabilizer {
 public:
  NoneStabilizer();
  Eigen::Vector3d compute(const TickInput& in) noexcept override;
  void reset() override;
  const std::vector<std::string>& signal_names() const override;
  void read_signals(std::span<double> out) const noexcept override;

 private:
  std::vector<std::string> names_;
  std::array<double, 3> values_{};  // penetration_m, force_N, contacts
};

}  // namespace haptic::plugins::none
