#include "position_sensor.hpp"

#include <cmath>
#include <numbers>

namespace haptic::plugins::simulated {

Eigen::Vector3d PositionSensor::quantize(const Eigen::Vector3d& x_m) const noexcept {
  if (step_ <= 0.0) return x_m;
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) out[i] = step_ * std::round(x_m[i] / step_);
  return out;
}

void PositionSensor::reset(const Eigen::Vector3d& x_m, const Eigen::Vector3d& v_m_per_s) noexcept {
  position_ = quantize(x_m);
  velocity_ = v_m_per_s;
}

void PositionSensor::sample(const Eigen::Vector3d& x_m, double dt_s) noexcept {
  const Eigen::Vector3d p = quantize(x_m);
  if (dt_s > 0.0) {
    const Eigen::Vector3d raw = (p - position_) / dt_s;
    if (cutoff_ > 0.0) {
      const double a = -std::expm1(-2.0 * std::numbers::pi * cutoff_ * dt_s);
      velocity_ += a * (raw - velocity_);
    } else {
      velocity_ = raw;
    }
  }
  position_ = p;
}

}  // namespace haptic::plugins::simulated
