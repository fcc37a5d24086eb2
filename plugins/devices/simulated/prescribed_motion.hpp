#pragma once
// A kinematic driver: the handle follows x(t) = center + amplitude *
// sin(2*pi*f*t + phase) per axis, whatever the forces (a test rig, or an
// operator of infinite impedance). The energy it supplies is what keeps the
// motion going against the actuator, damping and friction.
#include "operator_model.hpp"

namespace haptic::plugins::simulated {

class PrescribedMotion final : public OperatorModel {
 public:
  PrescribedMotion(const Eigen::Vector3d& center_m, const Eigen::Vector3d& amplitude_m,
                   double frequency_Hz, double phase_rad);

  bool prescribes_motion() const noexcept override { return true; }
  void motion(double t_s, Eigen::Vector3d& x_m, Eigen::Vector3d& v_m_per_s) const noexcept override;
  Eigen::Vector3d held_force(double, double, const Eigen::Vector3d&,
                             const Eigen::Vector3d&) noexcept override {
    return Eigen::Vector3d::Zero();
  }
  void reset(std::uint64_t) noexcept override {}

  // Integral of v^2 over [t0, t1] per axis, m^2/s (closed form).
  Eigen::Vector3d v_squared_integral(double t0_s, double t1_s) const noexcept;

 private:
  Eigen::Vector3d center_, amplitude_;
  double omega_ = 0.0, phase_ = 0.0;
};

}  // namespace haptic::plugins::simulated
