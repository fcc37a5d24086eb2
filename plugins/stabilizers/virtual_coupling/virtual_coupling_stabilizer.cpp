#include "virtual_coupling_stabilizer.hpp"

#include <algorithm>

#include "common/normal_contact.hpp"

namespace haptic::plugins::virtual_coupling {

VirtualCouplingStabilizer::VirtualCouplingStabilizer(const CouplingParameters& parameters)
    : p_(parameters),
      names_{"penetration_m", "tool_penetration_m", "force_N", "coupling_stiffness_N_per_m", "contacts"} {}

Eigen::Vector3d VirtualCouplingStabilizer::compute(const TickInput& in) noexcept {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  const double T = in.period_s > 0.0 ? in.period_s : 1e-3;
  values_ = {0.0, 0.0, 0.0, p_.stiffness_N_per_m, 0.0};
  double best = -1.0;
  slots_.begin_tick();
  for (const Contact& c : in.contacts) {
    const double rate = stabilizers::penetration_rate(c, *in.device);
    bool fresh = false;
    auto* slot = slots_.claim(c.object, fresh);
    if (slot == nullptr) {
      // No tool for this contact (same object twice, or capacity): the
      // coupling spring-damper against the surface itself (rigid-wall limit).
      force += stabilizers::spring_damper_force(c.depth_m, rate, p_.stiffness_N_per_m, p_.damping_N_s_per_m) *
               c.normal_world;
      continue;
    }
    if (fresh) slot->state.begin(c.depth_m, rate, T);
    const double f = slot->state.step(p_, c.material.stiffness_N_per_m, c.material.damping_N_s_per_m,
                                      c.depth_m, rate, T);
    force += f * c.normal_world;
    if (f > best) {
      best = f;
      values_[0] = c.depth_m;
      values_[1] = slot->state.penetration_m();
      values_[2] = f;
    }
  }
  slots_.for_each_unseen([this](auto& slot) { slots_.release(slot); });
  values_[4] = static_cast<double>(slots_.active());
  return force;
}

void VirtualCouplingStabilizer::reset() {
  slots_.clear();
  values_ = {};
}

const std::vector<std::string>& VirtualCouplingStabilizer::signal_names() const { return names_; }

void VirtualCouplingStabilizer::read_signals(std::span<double> out) const noexcept {
  std::copy_n(values_.begin(), std::min(out.size(), values_.size()), out.begin());
}

}  // namespace haptic::plugins::virtual_coupling
