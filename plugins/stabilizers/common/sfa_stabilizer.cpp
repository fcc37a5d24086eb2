#include "common/sfa_stabilizer.hpp"

#include <algorithm>
#include <cmath>

#include "common/normal_contact.hpp"

namespace haptic::plugins::stabilizers {

SfaStabilizer::SfaStabilizer(const SfaParameters& parameters)
    : p_(parameters),
      names_{"penetration_m", "force_N", "offset_N", "displayed_stiffness_N_per_m",
             "desired_stiffness_N_per_m", "boundary_shift_m", "shifted_boundary_m", "phase",
             "pressing_paths", "offset_updates", "alpha_N", "contacts"} {}

const SfaContact* SfaStabilizer::contact(int object) const noexcept {
  const SfaContact* found = nullptr;
  slots_.for_each_active([&](const auto& slot) {
    if (slot.object == object && !slot.state.lingering) found = &slot.state.sfa;
  });
  return found;
}

void SfaStabilizer::remember(const State& s, double e_m, double f_N) noexcept {
  // The signals describe the contact pushing hardest this tick.
  if (f_N <= best_force_) return;
  best_force_ = f_N;
  const double kd = s.sfa.displayed_stiffness_N_per_m();
  values_[kPenetration] = e_m;
  values_[kForce] = f_N;
  values_[kOffset] = s.sfa.offset_N();
  values_[kDisplayed] = std::isnan(kd) ? 0.0 : kd;
  values_[kDesired] = s.k_de;
  values_[kShift] = s.sfa.boundary_shift_m(p_);
  values_[kShiftedBoundary] = s.sfa.shifted_boundary_m();
  values_[kPhase] = static_cast<double>(s.sfa.phase());
  values_[kPaths] = s.sfa.pressing_paths();
  values_[kUpdates] = s.sfa.offset_updates();
  values_[kAlpha] = s.sfa.last_alpha_N();
}

Eigen::Vector3d SfaStabilizer::compute(const TickInput& in) noexcept {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  values_.fill(0.0);
  best_force_ = -1.0;
  slots_.begin_tick();
  for (const Contact& c : in.contacts) {
    const double e = c.depth_m;
    const double rate = penetration_rate(c, *in.device);
    bool fresh = false;
    auto* slot = slots_.claim(c.object, fresh);
    if (slot == nullptr) {
      // A second contact with an object already handled this tick, or no
      // slot left: the stable part of the law only (k_v spring).
      force += spring_damper_force(e, rate, std::min(p_.kv_N_per_m, c.material.stiffness_N_per_m),
                                   c.material.damping_N_s_per_m) *
               c.normal_world;
      continue;
    }
    State& s = slot->state;
    const bool bounce = !fresh && s.lingering;
    if ((fresh || bounce) && e < 0.0) {
      // A reported contact not yet inside: nothing to start.
      if (fresh) ContactSlots<State>::release(*slot);
      continue;
    }
    s.normal = c.normal_world;
    s.point = c.point_world_m;
    s.k_de = c.material.stiffness_N_per_m;
    s.lingering = false;
    double f = fresh ? s.sfa.begin(p_, e, s.k_de)
                     : bounce ? s.sfa.begin(p_, e, s.k_de, false) : s.sfa.step(p_, e, s.k_de);
    // The material's own damper, inside the original boundary only.
    if (e > 0.0) f = std::max(0.0, f + c.material.damping_N_s_per_m * rate);
    force += f * s.normal;
    remember(s, e, f);
  }
  slots_.for_each_unseen([&](auto& slot) {
    State& s = slot.state;
    if (s.lingering) {
      if (in.time_s - s.left_at_s > p_.free_space_time_s) ContactSlots<State>::release(slot);
      return;
    }
    // The backend no longer reports this object: the HIP is outside the
    // original boundary. Extended SFA keeps the force on the releasing line
    // until it reaches zero at the shifted boundary (eq. 7), measuring e
    // against the plane of the last contact.
    const bool releasing_outside = p_.extended && s.sfa.phase() != SfaPhase::first_press &&
                                   s.sfa.offset_N() > 0.0;
    if (releasing_outside) {
      const double e = s.normal.dot(s.point - in.device->position_m);
      // e > 0 without a contact: the HIP slid off the object's side.
      if (e <= 0.0) {
        const double f = s.sfa.step(p_, e, s.k_de);
        if (!s.sfa.finished()) {
          force += f * s.normal;
          remember(s, e, f);
          return;
        }
      }
    }
    if (p_.extended && p_.free_space_time_s > 0.0) {
      s.lingering = true;
      s.left_at_s = in.time_s;
      return;
    }
    ContactSlots<State>::release(slot);
  });
  std::size_t touching = 0;
  slots_.for_each_active([&](const auto& slot) { touching += slot.state.lingering ? 0 : 1; });
  values_[kContacts] = static_cast<double>(touching);
  return force;
}

void SfaStabilizer::reset() {
  slots_.clear();
  values_.fill(0.0);
}

const std::vector<std::string>& SfaStabilizer::signal_names() const { return names_; }

void SfaStabilizer::read_signals(std::span<double> out) const noexcept {
  std::copy_n(values_.begin(), std::min(out.size(), values_.size()), out.begin());
}

}  // namespace haptic::plugins::stabilizers
