#pragma once
// SFA on one contact, 1-D along its normal: the seed's equations (3)-(5)
// and, when SfaParameters::extended, the extension of §VI with eq. (7).
//
//   f(n) = k_v*e(n) + dO     for e(n) >= 0, else 0                    (3)
//   dO  <- dO + alpha  if k_d <= k_de,  dO - alpha  otherwise          (4)
//   alpha = (e(n) - e(n-1)) * (k_p - k_v)                              (5)
//
// Interpretation choices (docs/stabilizers.md gives the reasons):
// - A pressing path starts where PathDetector flips to pressing (direction of
//   the last non-zero change of e, with hysteresis), not with the seed's
//   two-sample test, which quantization defeats.
// - k_d = f/e at the deepest sample of each pressing path, e measured from the
//   original boundary (seed §III, f1/(x0 - x2)); sampled when the path ends,
//   used at the start of the next one. Unknown until the first path ends, so
//   the first pressing path from free space gets no offset update.
// - energy_budget: at a path start with k_d <= k_de the offset ramps, while
//   the path presses, toward f_peak (1 - k_v/k_de) of the last path (plain
//   SFA: never closer to the boundary than boundary_margin at that force),
//   capped by the energy guard.
// - first_sample: eq. (4) applied once, at the sample where the path start is
//   detected, with alpha from that sample's change of e. every_sample: the
//   path start adds (e(n) - e_min)*(k_p - k_v) (from the path's shallowest
//   point), then every sample of the path adds (e(n) - e(n-1))*(k_p - k_v)
//   with the sign chosen at the start.
// - The offset is kept in [0, max_offset]; when k_de <= k_v the wall is the
//   plain spring k_de and the offset stays 0 (SFA has nothing to add).
// - Extended: during the first pressing path f = k_de*e. It ends once e has
//   come back first_path_end (two counts) from its deepest sample, or is
//   back by any amount with no deeper sample for first_path_hold (20 ms, a
//   held press), so a one-count rebound at impact does not end it. The
//   offset is then set to f - k_v*e at that sample, so the releasing line
//   passes through the current point and the force does not jump at the
//   switch; k_d of that path is k_de (sampled at the deepest point).
//   Outside the original boundary (e < 0) the force follows
//   max(0, k_v*e + dO), reaching zero at the shifted boundary
//   e~ = (k_v*e_i - f_i)/k_v of eq. (7), where the contact ends.
// - Extended: only a contact from free space gets the k_de first path. A
//   contact that comes back within free_space_time of the last one ending
//   (a bounce) starts on the k_v line with no offset, as plain SFA does, or
//   (resume_bounce) continues on the releasing line it left on, from the
//   shifted boundary (resume()): the literal form repeats its active first
//   cycle on every re-contact after a longer flight, which pumps a
//   constant-push bounce; the energy guard below bounds that.
// - Plain SFA: f = 0 for e < 0 (eq. 3), so the force drops by dO on leaving
//   (the jerk the seed's §VI removes).
// - Energy guard (SfaParameters::energy_guard): the offset never exceeds
//   what the contact can pay for on its way out (affordable_offset_N, from
//   the margin: what the contact absorbed plus its share of the
//   stabilizer's energy tank). Where it would, the offset comes down. On a clean
//   first touch the tank pays for the seed's release; on a bounce it does
//   not, and the release bends down to the k_de line of the first path
//   (docs/stabilizers.md, "Energy guard").
#include <limits>

#include "common/path_detector.hpp"
#include "common/sfa_parameters.hpp"

namespace haptic::plugins::stabilizers {

enum class SfaPhase : int { free = 0, first_press = 1, pressing = 2, releasing = 3 };

class SfaContact {
 public:
  // First sample of a contact from free space; returns the normal force, N.
  // `first_press` = false starts on SFA's k_v line even for extended SFA
  // (a bounce that comes back within free_space_time).
  double begin(const SfaParameters& p, double e_m, double k_de_N_per_m, bool first_press = true) noexcept;
  // Every later sample of the same contact; returns the normal force, N.
  // `margin_J`: what this contact may still give back, the energy it has
  // absorbed so far plus the tank's level (used by the energy guard only).
  double step(const SfaParameters& p, double e_m, double k_de_N_per_m,
              double margin_J = std::numeric_limits<double>::infinity()) noexcept;
  // The largest offset the energy guard lets this contact keep at e, N (may
  // be < 0): with it the contact can still leave within `margin_J`,
  // counting the zero-order hold of a release at the last change `de_m`
  // per sample: plain SFA along its k_v line with the drop at the boundary,
  // extended SFA bending down at most to the slope max(k_de, k_v).
  double affordable_offset_N(const SfaParameters& p, double k_de_N_per_m, double e_m, double de_m,
                             double margin_J) const noexcept;
  // A bounce comes back onto the releasing line it left on (the offset it
  // left with, zero force at its shifted boundary): from here on that line,
  // a plain k_v spring about the shifted boundary, is the stable part of the
  // law, which the guard does not cut; it cuts what the offset law adds above
  // it (SfaParameters::resume_bounce).
  void resume() noexcept { guard_floor_ = offset_; }
  // Offset the energy guard has taken off so far, N.
  double guard_cut_N() const noexcept { return guard_cut_; }

  // Extended SFA: outside the boundary with the force at zero, the contact
  // is over (the HIP passed the shifted boundary).
  bool finished() const noexcept { return finished_; }

  double force_N() const noexcept { return force_; }
  double offset_N() const noexcept { return offset_; }
  // NaN until the first pressing path has ended.
  double displayed_stiffness_N_per_m() const noexcept {
    return kd_known_ ? kd_ : std::numeric_limits<double>::quiet_NaN();
  }
  // Outward shift of the zero-force point of the releasing line, dO/k_v, m.
  double boundary_shift_m(const SfaParameters& p) const noexcept;
  // e~ of eq. (7) at the end of the last pressing path, (k_v*e_i - f_i)/k_v, m.
  double shifted_boundary_m() const noexcept { return shifted_boundary_; }
  SfaPhase phase() const noexcept { return phase_; }
  int pressing_paths() const noexcept { return paths_; }
  int offset_updates() const noexcept { return updates_; }
  // Signed offset change made at the last path start, N.
  double last_alpha_N() const noexcept { return last_alpha_; }
  // Penetration and force at the deepest sample of the current/last path.
  double peak_penetration_m() const noexcept { return peak_e_; }
  double peak_force_N() const noexcept { return peak_f_; }

 private:
  double render(const SfaParameters& p, double e_m, double k_de) noexcept;
  void add_offset(const SfaParameters& p, double delta_N) noexcept;
  void sample_displayed_stiffness() noexcept;
  void end_first_path(const SfaParameters& p, double e_m, double k_de) noexcept;
  void guard(const SfaParameters& p, double e_m, double de, double k_de, double margin_J) noexcept;

  PathDetector detector_;
  SfaPhase phase_ = SfaPhase::free;
  double e_prev_ = 0.0;
  double offset_ = 0.0;
  double kd_ = 0.0;
  bool kd_known_ = false;
  int sign_ = 0;  // +1/-1 decided at the path start, 0 = no update on this path
  double peak_e_ = 0.0;
  double peak_f_ = 0.0;
  double shifted_boundary_ = 0.0;
  double force_ = 0.0;
  double last_alpha_ = 0.0;
  double target_offset_ = 0.0;  // energy_budget: where this path's offset climbs to, N
  double guard_cut_ = 0.0;
  double guard_floor_ = 0.0;  // the guard never cuts the offset below this, N
  int since_peak_ = 0;  // samples since the deepest sample of the current path
  int paths_ = 0;
  int updates_ = 0;
  bool finished_ = false;
};

}  // namespace haptic::plugins::stabilizers
