#include "damping_stabilizer.hpp"

#include <algorithm>

#include "common/normal_contact.hpp"

namespace haptic::plugins::damping {

using stabilizers::penetration_rate;
using stabilizers::spring_damper_force;

DampingStabilizer::DampingStabilizer(double damping_N_s_per_m)
    : damping_(damping_N_s_per_m), names_{"penetration_m", "force_N", "damping_force_N", "contacts"} {}

Eigen::Vector3d DampingStabilizer::compute(const TickInput& in) noexcept {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  values_ = {0.0, 0.0, 0.0, static_cast<double>(in.contacts.size())};
  for (const Contact& c : in.contacts) {
    const double rate = penetration_rate(c, *in.device);
    const double b = c.material.damping_N_s_per_m + damping_;
    const double f = spring_damper_force(c.depth_m, rate, c.material.stiffness_N_per_m, b);
    force += f * c.normal_world;
    if (c.depth_m > values_[0]) {
      values_[0] = c.depth_m;
      values_[1] = f;
      values_[2] = c.depth_m > 0.0 ? damping_ * rate : 0.0;
    }
  }
  return force;
}

void DampingStabilizer::reset() { values_ = {}; }

const std::vector<std::string>& DampingStabilizer::signal_names() const { return names_; }

void DampingStabilizer::read_signals(std::span<double> out) const noexcept {
  std::copy_n(values_.begin(), std::min(out.size(), values_.size()), out.begin());
}

}  // namespace haptic::plugins::damping
