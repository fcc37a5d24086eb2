#include "common/sfa_stabilizer.hpp"

#include <algorithm>
#include <cmath>

#include "common/normal_contact.hpp"

namespace haptic::plugins::stabilizers {

SfaStabilizer::SfaStabilizer(const SfaParameters& parameters)
    : p_(parameters),
      names_{"penetration_m", "force_N", "offset_N", "displayed_stiffness_N_per_m",
             "desired_stiffness_N_per_m", "boundary_shift_m", "shifted_boundary_m", "phase",
             "pressing_paths", "offset_updates", "alpha_N", "contacts", "energy_tank_J", "contact_energy_J",
             "guard_cut_N"} {
  tank_.configure(p_.tank);
}

void SfaStabilizer::end_contact(State& s) noexcept {
  // The contact's net absorbed energy settles into the tank (nothing is
  // stored in the wall once its force is zero).
  if (p_.energy_guard) tank_.settle(s.absorbed_J);
  s.absorbed_J = 0.0;
  s.last_force_N = 0.0;
}

void SfaStabilizer::absorb(State& s, double e_m, double applied_fraction) noexcept {
  // Energy the handle put into this contact over the last sample: the force
  // the device really applied (the commanded force scaled by what the
  // safety layer and the device let through) times the penetration change.
  const double dw = applied_fraction * s.last_force_N * (e_m - s.e_prev_m);
  if (std::isfinite(dw)) s.absorbed_J += dw;
  s.e_prev_m = e_m;
}

double SfaStabilizer::resume(State& s, double e_m, double applied_fraction, double share_J) noexcept {
  // Nothing is stored in the wall at the shifted boundary (its force is
  // zero there), so the resumed contact's energy balance starts at zero, as
  // a contact from free space does; the guard then works on it as on any.
  s.lingering = false;
  s.resumable = false;
  s.last_force_N = 0.0;
  s.absorbed_J = 0.0;
  s.e_prev_m = e_m;
  absorb(s, e_m, applied_fraction);
  s.sfa.resume();
  return s.sfa.step(p_, e_m, s.k_de, s.absorbed_J + share_J);
}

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
  values_[kContactEnergy] = s.absorbed_J;
  values_[kGuardCut] = s.sfa.guard_cut_N();
}

Eigen::Vector3d SfaStabilizer::compute(const TickInput& in) noexcept {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  values_.fill(0.0);
  best_force_ = -1.0;
  slots_.begin_tick();
  // Share of this stabilizer's last command that the device applied along
  // it: the projection, so that what the engine added on top (surface
  // friction, a swap's blend) does not count as this law's force.
  const double commanded2 = last_command_.squaredNorm();
  const double applied_fraction =
      commanded2 > 0.0 ? std::clamp(in.previous_force_N.dot(last_command_) / commanded2, 0.0, 1.0) : 0.0;
  // Contacts held at once share the tank, so that together they cannot
  // spend it more than once (an even share: conservative, no bookkeeping).
  const double share_J = tank_.level_J() / static_cast<double>(std::max<std::size_t>(
                                               {std::size_t{1}, in.contacts.size(), touching_}));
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
      if (fresh) slots_.release(*slot);
      continue;
    }
    s.normal = c.normal_world;
    s.point = c.point_world_m;
    s.k_de = c.material.stiffness_N_per_m;
    double f = 0.0;
    if (bounce && s.resumable) {
      // Back inside within one tick of crossing the shifted boundary.
      f = resume(s, e, applied_fraction, share_J);
    } else if (fresh || bounce) {
      s.absorbed_J = 0.0;
      s.e_prev_m = e;
      f = s.sfa.begin(p_, e, s.k_de, fresh);
    } else {
      absorb(s, e, applied_fraction);
      f = s.sfa.step(p_, e, s.k_de, s.absorbed_J + share_J);
    }
    s.lingering = false;
    // The material's own damper, inside the original boundary only.
    if (e > 0.0) f = std::max(0.0, f + c.material.damping_N_s_per_m * rate);
    s.last_force_N = f;
    force += f * s.normal;
    remember(s, e, f);
  }
  slots_.for_each_unseen([&](auto& slot) {
    State& s = slot.state;
    if (s.lingering) {
      if (in.time_s - s.left_at_s > p_.free_space_time_s) {
        slots_.release(slot);
        return;
      }
      if (!s.resumable) return;
      // Outside the original boundary (no contact reported) but back across
      // the shifted one: the bounce comes back onto the releasing line.
      const double e = s.normal.dot(s.point - in.device->position_m);
      if (e > 0.0 || p_.kv_N_per_m * e + s.sfa.offset_N() <= 0.0) return;
      const double f = resume(s, e, applied_fraction, share_J);
      if (s.sfa.finished()) {
        // The guard took the offset off before any force: still in flight.
        end_contact(s);
        s.lingering = true;
        s.resumable = s.sfa.offset_N() > 0.0;
        return;
      }
      s.last_force_N = f;
      force += f * s.normal;
      remember(s, e, f);
      return;
    }
    // The backend no longer reports this object: the HIP is outside the
    // original boundary. Extended SFA keeps the force on the releasing line
    // until it reaches zero at the shifted boundary (eq. 7), measuring e
    // against the plane of the last contact.
    const bool releasing_outside = p_.extended && s.sfa.phase() != SfaPhase::first_press &&
                                   s.sfa.offset_N() > 0.0;
    const double e = s.normal.dot(s.point - in.device->position_m);
    absorb(s, e, applied_fraction);
    // e > 0 without a contact: the HIP slid off the object's side.
    if (releasing_outside && e <= 0.0) {
      const double f = s.sfa.step(p_, e, s.k_de, s.absorbed_J + share_J);
      if (!s.sfa.finished()) {
        s.last_force_N = f;
        force += f * s.normal;
        remember(s, e, f);
        return;
      }
    }
    // Left on the releasing line at the shifted boundary, offset kept.
    const bool on_release_line = releasing_outside && e <= 0.0 && s.sfa.finished() && s.sfa.offset_N() > 0.0;
    end_contact(s);
    if (p_.extended && p_.free_space_time_s > 0.0) {
      s.lingering = true;
      s.resumable = p_.resume_bounce && on_release_line;
      s.left_at_s = in.time_s;
      return;
    }
    slots_.release(slot);
  });
  std::size_t touching = 0;
  slots_.for_each_active([&](const auto& slot) { touching += slot.state.lingering ? 0 : 1; });
  touching_ = touching;
  values_[kContacts] = static_cast<double>(touching);
  if (p_.energy_guard) tank_.observe(in.device->position_m, in.period_s, touching > 0);
  values_[kTank] = tank_.level_J();
  last_command_ = force;
  return force;
}

void SfaStabilizer::reset() {
  slots_.clear();
  values_.fill(0.0);
  tank_.reset();
  last_command_ = Eigen::Vector3d::Zero();
  touching_ = 0;
}

const std::vector<std::string>& SfaStabilizer::signal_names() const { return names_; }

void SfaStabilizer::read_signals(std::span<double> out) const noexcept {
  std::copy_n(values_.begin(), std::min(out.size(), values_.size()), out.begin());
}

}  // namespace haptic::plugins::stabilizers
