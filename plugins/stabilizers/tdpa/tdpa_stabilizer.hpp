#pragma once
// Time-domain passivity approach (Hannaford & Ryu 2002; Ryu, Kwon &
// Hannaford 2004): a one-port passivity observer on the device-VE port and a
// series passivity controller, a variable damper alpha, in impedance
// causality. The VE is the plain material spring-damper of every contact.
//
// Observer: the energy that entered the VE is what the force actually
// applied (TickInput::previous_force_N, after the safety layer and the
// controller) did over the displacement that followed it:
//   E(n) = E(n-1) - u(n-1) . (x(n) - x(n-1)),
// exact for a zero-order hold at the measured positions. (The textbook
// same-sample product f(n)*v(n) with a backward-difference v reads a held
// spring as dissipative and never acts.) The controller's own dissipation is
// part of u(n-1), so it is observed, not assumed; energy the clamps did not
// dissipate stays in E, and E is never reset while negative.
//
// Controller, with d = x(n) - x(n-1) and v = d/T the velocity expected for
// the next sample:
//   reactive:   when E(n) < 0,           alpha = -E(n) / (T*max(v^2, v_min^2))
//   predictive: when E(n) - u_VE.d < 0,  alpha = -(E(n) - u_VE.d) / (T*max(v^2, v_min^2))
// (predictive also pays for the energy the VE force is about to release,
// assuming the device keeps its velocity), alpha <= max_damping, and
// u = u_VE - alpha*v.
#include <array>
#include <string>
#include <vector>

#include "haptic/stabilizer.hpp"

namespace haptic::plugins::tdpa {

struct TdpaParameters {
  bool predictive = true;
  double velocity_floor_m_per_s = 0.03;  // v_min
  double max_damping_N_s_per_m = 75.0;   // alpha clamp
  bool reset_in_free_space = true;       // drop a positive E when no contact is left
};

class TdpaStabilizer final : public Stabilizer {
 public:
  explicit TdpaStabilizer(const TdpaParameters& parameters);
  Eigen::Vector3d compute(const TickInput& in) noexcept override;
  void reset() override;
  const std::vector<std::string>& signal_names() const override;
  void read_signals(std::span<double> out) const noexcept override;

  double observed_energy_J() const { return energy_; }
  const TdpaParameters& parameters() const { return p_; }

 private:
  enum Signal { kEnergy, kAlpha, kControlForce, kForce, kPenetration, kContacts, kSignalCount };
  TdpaParameters p_;
  double energy_ = 0.0;  // J, > 0 = the VE has absorbed energy
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  bool has_position_ = false;
  std::vector<std::string> names_;
  std::array<double, kSignalCount> values_{};
};

}  // namespace haptic::plugins::tdpa
