#include "prescribed_motion.hpp"

#include <cmath>
#include <numbers>

namespace haptic::plugins::simulated {

PrescribedMotion::PrescribedMotion(const Eigen::Vector3d& center_m, const Eigen::Vector3d& amplitude_m,
                                   double frequency_Hz, double phase_rad)
    : center_(center_m),
      amplitude_(amplitude_m),
      omega_(2.0 * std::numbers::pi * frequency_Hz),
      phase_(phase_rad) {}

void PrescribedMotion::motion(double t_s, Eigen::Vector3d& x_m, Eigen::Vector3d& v_m_per_s) const noexcept {
  const double a = omega_ * t_s + phase_;
  x_m = center_ + amplitude_ * std::sin(a);
  v_m_per_s = amplitude_ * (omega_ * std::cos(a));
}

Eigen::Vector3d PrescribedMotion::v_squared_integral(double t0_s, double t1_s) const noexcept {
  if (omega_ == 0.0) return Eigen::Vector3d::Zero();
  // (A w cos(a))^2 integrates to A^2 w^2 [t/2 + sin(2a)/(4w)].
  const double a0 = omega_ * t0_s + phase_, a1 = omega_ * t1_s + phase_;
  const double k = 0.5 * (t1_s - t0_s) + (std::sin(2.0 * a1) - std::sin(2.0 * a0)) / (4.0 * omega_);
  return amplitude_.cwiseAbs2() * (omega_ * omega_ * k);
}

}  // namespace haptic::plugins::simulated
