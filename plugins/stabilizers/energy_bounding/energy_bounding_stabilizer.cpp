#include "energy_bounding_stabilizer.hpp"

#include <algorithm>
#include <cmath>

#include "common/normal_contact.hpp"

namespace haptic::plugins::energy_bounding {

EnergyBoundingStabilizer::EnergyBoundingStabilizer(const EnergyBoundingParameters& parameters)
    : p_(parameters),
      names_{"reservoir_J", "force_bound_N", "force_N", "desired_force_N", "bounded", "penetration_m",
             "contacts"} {}

Eigen::Vector3d EnergyBoundingStabilizer::compute(const TickInput& in) noexcept {
  const double T = in.period_s > 0.0 ? in.period_s : 1e-3;
  const double b = p_.device_damping_N_s_per_m;
  const Eigen::Vector3d x = in.device->position_m;
  if (has_position_) {
    const Eigen::Vector3d dx = x - last_position_;
    reservoir_ += b * dx.squaredNorm() / T - in.previous_force_N.dot(dx);
    reservoir_ = std::clamp(reservoir_, 0.0, p_.max_reservoir_J);
  }
  last_position_ = x;
  has_position_ = true;

  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  double deepest = 0.0;
  for (const Contact& c : in.contacts) {
    u += stabilizers::spring_damper_force(c.depth_m, stabilizers::penetration_rate(c, *in.device),
                                          c.material.stiffness_N_per_m, c.material.damping_N_s_per_m) *
         c.normal_world;
    deepest = std::max(deepest, c.depth_m);
  }
  const double desired = u.norm();
  const double bound = std::sqrt(4.0 * reservoir_ * b / T);
  const bool bounded = desired > bound;
  if (bounded) u *= desired > 0.0 ? bound / desired : 0.0;
  values_ = {reservoir_, bound, u.norm(), desired, bounded ? 1.0 : 0.0, deepest,
             static_cast<double>(in.contacts.size())};
  return u;
}

void EnergyBoundingStabilizer::reset() {
  reservoir_ = 0.0;
  has_position_ = false;
  values_ = {};
}

const std::vector<std::string>& EnergyBoundingStabilizer::signal_names() const { return names_; }

void EnergyBoundingStabilizer::read_signals(std::span<double> out) const noexcept {
  std::copy_n(values_.begin(), std::min(out.size(), values_.size()), out.begin());
}

}  // namespace haptic::plugins::energy_bounding
