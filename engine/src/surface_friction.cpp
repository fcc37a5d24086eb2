#include "haptic/surface_friction.hpp"

#include <algorithm>
#include <cmath>

namespace haptic {

SurfaceFriction::SurfaceFriction(const DeviceInfo& device, std::size_t capacity)
    : sticks_(std::max<std::size_t>(1, capacity)), next_(sticks_.size()) {
  const double b = device.damping_N_s_per_m;
  if (std::isfinite(b) && b > 0.0 && device.rate_hz > 0.0) critical_stiffness_N_per_m_ = 2.0 * b * device.rate_hz;
}

double SurfaceFriction::stiffness(double material_stiffness_N_per_m) const noexcept {
  if (critical_stiffness_N_per_m_ <= 0.0) return material_stiffness_N_per_m;
  return std::min(material_stiffness_N_per_m, critical_stiffness_N_per_m_);
}

Eigen::Vector3d SurfaceFriction::update(const Eigen::Vector3d& hip_m, std::span<const Contact> contacts,
                                        const Eigen::Vector3d& stabilizer_force_N) noexcept {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  std::size_t kept = 0;
  for (const Contact& c : contacts) {
    const double mu = c.material.friction;
    if (!(mu > 0.0) || kept == next_.size()) continue;
    // The stick point of this object from the last tick, or a new one where
    // the HIP touches now.
    Eigen::Vector3d a = hip_m;
    for (std::size_t i = 0; i < count_; ++i)
      if (sticks_[i].object == c.object) a = sticks_[i].point_m;
    const Eigen::Vector3d& n = c.normal_world;
    const Eigen::Vector3d d = a - hip_m;
    Eigen::Vector3d d_t = d - n.dot(d) * n;
    const double k_t = stiffness(c.material.stiffness_N_per_m);
    const double limit_N = mu * std::max(0.0, stabilizer_force_N.dot(n));
    const double spring_N = k_t * d_t.norm();
    if (spring_N > limit_N) d_t *= limit_N / spring_N;  // slip to the rim of the cone
    next_[kept++] = Stick{c.object, hip_m + d_t};
    total += k_t * d_t;
  }
  std::swap(sticks_, next_);
  count_ = kept;
  return total;
}

}  // namespace haptic
