#pragma once
// The encoder and the velocity estimate the device reports. Position is the
// true position quantized to the encoder step q (q*round(x/q), per axis, in
// world coordinates; q = 0 gives the true position). Velocity is the
// backward difference of two successive measured positions over the sample
// time, optionally low-passed by a first-order filter (cutoff f_c; 0 = off).
#include <Eigen/Core>

namespace haptic::plugins::simulated {

class PositionSensor {
 public:
  PositionSensor() = default;
  PositionSensor(double step_m, double velocity_cutoff_Hz)
      : step_(step_m), cutoff_(velocity_cutoff_Hz) {}

  Eigen::Vector3d quantize(const Eigen::Vector3d& x_m) const noexcept;

  // Starts from `x_m` with the velocity estimate `v_m_per_s`.
  void reset(const Eigen::Vector3d& x_m, const Eigen::Vector3d& v_m_per_s) noexcept;
  // A new sample after dt_s of motion.
  void sample(const Eigen::Vector3d& x_m, double dt_s) noexcept;

  const Eigen::Vector3d& position() const noexcept { return position_; }
  const Eigen::Vector3d& velocity() const noexcept { return velocity_; }
  double step() const noexcept { return step_; }

 private:
  double step_ = 0.0, cutoff_ = 0.0;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace haptic::plugins::simulated
