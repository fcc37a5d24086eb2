#include "none_stabilizer.hpp"

#include <algorithm>

#include "common/normal_contact.hpp"

namespace haptic::plugins::none {

using stabilizers::penetration_rate;
using stabilizers::spring_damper_force;

NoneStabilizer::NoneStabilizer() : names_{"penetration_m", "force_N", "contacts"} {}

Eigen::Vector3d NoneStabilizer::compute(const TickInput& in) noexcept {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double deepest = 0.0, deepest_force = 0.0;
  for (const Contact& c : in.contacts) {
    const double f = spring_damper_force(c.depth_m, penetration_rate(c, *in.device),
                                         c.material.stiffness_N_per_m, c.material.damping_N_s_per_m);
    force += f * c.normal_world;
    if (c.depth_m > deepest) {
      deepest = c.depth_m;
      deepest_force = f;
    }
  }
  values_ = {deepest, deepest_force, static_cast<double>(in.contacts.size())};
  return force;
}

void NoneStabilizer::reset() { values_ = {}; }

const std::vector<std::string>& NoneStabilizer::signal_names() const { return names_; }

void NoneStabilizer::read_signals(std::span<double> out) const noexcept {
  std::copy_n(values_.begin(), std::min(out.size(), values_.size()), out.begin());
}

}  // namespace haptic::plugins::none
