#pragma once
// The plain material spring plus a fixed virtual damper B along each contact
// normal: f = K*e + (B_material + B)*de/dt, unilateral. The seed's §I
// baseline: a fixed damping shifts the range of stable stiffness rather
// than enlarging it (Colgate & Schenkel: passive while b_m > K*T/2 + |B|,
// so B does not help passivity; it helps only by slowing the hand).
#include <array>
#include <string>
#include <vector>

#include "haptic/stabilizer.hpp"

namespace haptic::plugins::damping {

class DampingStabilizer final : public Stabilizer {
 public:
  explicit DampingStabilizer(double damping_N_s_per_m);
  Eigen::Vector3d compute(const TickInput& in) noexcept override;
  void reset() override;
  const std::vector<std::string>& signal_names() const override;
  void read_signals(std::span<double> out) const noexcept override;

  double damping() const { return damping_; }

 private:
  double damping_;  // N*s/m, added to the material's
  std::vector<std::string> names_;
  std::array<double, 4> values_{};  // penetration_m, force_N, damping_force_N, contacts
};

}  // namespace haptic::plugins::damping
