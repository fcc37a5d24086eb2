#pragma once
// SFA (and extended SFA) over all contacts: one SfaContact per contact,
// keyed by the contact's object index, each along its own normal; the
// forces add up. Shared by the sfa and extended_sfa plugins, which differ
// only in SfaParameters::extended and their keys.
//
// 3-D: the seed's cylinder (§VII, Fig. 11) renders decoupled x and z axes,
// each with its own SFA. Here the 1-D law runs along the contact normal,
// which is the physically meaningful axis of a contact; on a plane whose
// normal is a coordinate axis both readings coincide; on the cylinder the
// normal turns with the contact point, and the displayed stiffness is
// measured along it rather than per axis.
//
// A contact's state (offset, paths, k_d) lives while the collision backend
// reports that object, and (extended SFA) while the HIP is between the
// original and the shifted boundary; then its offset is dropped, so the next
// contact starts with no offset (a kept offset would push with dO at the
// first touch: a force step, and energy the hand did not put in). Extended
// SFA remembers for free_space_time that the object was touched, so that a
// bounce resumes as SFA rather than as a new contact from free space; with
// resume_bounce, one that left on its releasing line comes back on that
// line from the shifted boundary, where its force is zero (no step).
#include <array>
#include <string>
#include <vector>

#include "common/contact_slots.hpp"
#include "common/energy_tank.hpp"
#include "common/sfa_contact.hpp"
#include "common/sfa_parameters.hpp"
#include "haptic/stabilizer.hpp"

namespace haptic::plugins::stabilizers {

class SfaStabilizer final : public Stabilizer {
 public:
  explicit SfaStabilizer(const SfaParameters& parameters);

  Eigen::Vector3d compute(const TickInput& in) noexcept override;
  void reset() override;
  const std::vector<std::string>& signal_names() const override;
  void read_signals(std::span<double> out) const noexcept override;

  const SfaParameters& parameters() const { return p_; }
  // The state of the contact with `object`, or nullptr.
  const SfaContact* contact(int object) const noexcept;
  const EnergyTank& tank() const noexcept { return tank_; }

 private:
  struct State {
    SfaContact sfa;
    Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    double k_de = 0.0;
    bool lingering = false;  // contact over; kept to recognise a bounce
    // Lingering after leaving on the releasing line with an offset: a bounce
    // may resume on that line (SfaParameters::resume_bounce).
    bool resumable = false;
    double left_at_s = 0.0;  // engine time the contact ended
    double absorbed_J = 0.0;    // energy the handle put into this contact so far
    double e_prev_m = 0.0;      // penetration at the previous tick
    double last_force_N = 0.0;  // normal force commanded at the previous tick
  };
  enum Signal {
    kPenetration, kForce, kOffset, kDisplayed, kDesired, kShift, kShiftedBoundary, kPhase,
    kPaths, kUpdates, kAlpha, kContacts, kTank, kContactEnergy, kGuardCut, kSignalCount
  };
  void remember(const State& s, double e_m, double f_N) noexcept;
  void absorb(State& s, double e_m, double applied_fraction) noexcept;
  void end_contact(State& s) noexcept;
  // A bounce back across the shifted boundary of a resumable contact: it
  // continues on the line it left on. Returns the force, N.
  double resume(State& s, double e_m, double applied_fraction, double share_J) noexcept;

  SfaParameters p_;
  ContactSlots<State> slots_;
  std::vector<std::string> names_;
  std::array<double, kSignalCount> values_{};
  double best_force_ = -1.0;
  EnergyTank tank_;  // the energy guard's budget, shared by all contacts
  Eigen::Vector3d last_command_ = Eigen::Vector3d::Zero();
  std::size_t touching_ = 0;  // contacts held at the end of the last tick
};

}  // namespace haptic::plugins::stabilizers
