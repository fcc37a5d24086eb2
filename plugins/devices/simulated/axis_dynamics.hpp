#pragma once
// One device axis: m*x'' + b*x' + f_c*sgn(x') = F with F held constant over
// a step, solved in closed form (no integrator error). Coulomb friction is a
// true stick/slip law: the step is split where the velocity crosses zero, and
// the axis stays stuck while |F| <= f_c.
#include <algorithm>
#include <cmath>

namespace haptic::plugins::simulated {

struct AxisState {
  double x_m = 0.0;
  double v_m_per_s = 0.0;
};

// What one step did, for energy bookkeeping.
struct AxisStep {
  double v_squared_integral = 0.0;  // integral of v^2 dt, m^2/s (damping work = b * this)
  double friction_J = 0.0;          // f_c * |path length|
};

class AxisDynamics {
 public:
  AxisDynamics() = default;
  // mass_kg > 0; damping_N_s_per_m >= 0 (all viscous terms, device and
  // coupled operator); friction_N >= 0.
  AxisDynamics(double mass_kg, double damping_N_s_per_m, double friction_N);

  // Precomputes the exponentials of a step of `h_s` (the usual substep), so
  // a step without a velocity reversal costs no transcendental call.
  void set_step(double h_s) noexcept;
  double step_s() const noexcept { return h_; }

  // Advances `s` by `h_s` under the constant force `force_N`.
  AxisStep advance(AxisState& s, double force_N, double h_s) const noexcept;

  // The same for an axis without friction over exactly step_s(), without
  // energy bookkeeping: four multiply-adds (the hand body's inner loop).
  void advance_frictionless_step(AxisState& s, double force_N) const noexcept {
    const double v = s.v_m_per_s;
    s.x_m += dx_v_ * v + dx_f_ * force_N;
    s.v_m_per_s = decay_h_ * v + v_f_ * force_N;
  }

  double mass() const noexcept { return m_; }
  double damping() const noexcept { return b_; }
  double friction() const noexcept { return fc_; }

 private:
  // Motion without a velocity reversal under the constant net force `f`
  // (friction already included) over `t`; `decay` = exp(-t b/m) and
  // `one_minus` = 1 - decay (computed with expm1 for accuracy).
  void piece(AxisState& s, double f, double t, double decay, double one_minus,
             AxisStep& out) const noexcept;
  void piece(AxisState& s, double f, double t, AxisStep& out) const noexcept;

  double m_ = 1.0, b_ = 0.0, fc_ = 0.0;
  double tau_ = 0.0;  // m/b, s (0 when b = 0)
  double h_ = 0.0, decay_h_ = 1.0, one_minus_h_ = 0.0;
  // x1 = x + dx_v v + dx_f F, v1 = decay v + v_f F over step_s().
  double dx_v_ = 0.0, dx_f_ = 0.0, v_f_ = 0.0;
};

// Inline: the per-piece solve is the innermost loop of the simulation.
inline AxisDynamics::AxisDynamics(double mass_kg, double damping_N_s_per_m, double friction_N)
    : m_(mass_kg), b_(damping_N_s_per_m), fc_(friction_N) {
  tau_ = b_ > 0.0 ? m_ / b_ : 0.0;
}

inline void AxisDynamics::set_step(double h_s) noexcept {
  h_ = h_s;
  if (b_ > 0.0) {
    one_minus_h_ = -std::expm1(-h_s / tau_);
    decay_h_ = 1.0 - one_minus_h_;
    dx_v_ = tau_ * one_minus_h_;
    dx_f_ = (h_s - tau_ * one_minus_h_) / b_;
    v_f_ = one_minus_h_ / b_;
  } else {
    one_minus_h_ = 0.0;
    decay_h_ = 1.0;
    dx_v_ = h_s;
    dx_f_ = 0.5 * h_s * h_s / m_;
    v_f_ = h_s / m_;
  }
}

inline void AxisDynamics::piece(AxisState& s, double f, double t, AxisStep& out) const noexcept {
  if (b_ > 0.0) {
    const double one_minus = -std::expm1(-t / tau_);
    piece(s, f, t, 1.0 - one_minus, one_minus, out);
  } else {
    piece(s, f, t, 1.0, 0.0, out);
  }
}

inline void AxisDynamics::piece(AxisState& s, double f, double t, double decay, double one_minus,
                         AxisStep& out) const noexcept {
  double dx = 0.0, v1 = 0.0, v2 = 0.0;
  if (b_ > 0.0) {
    // v(t) = v_inf + c*exp(-t/tau): the exact mass-damper response.
    const double v_inf = f / b_;
    const double c = s.v_m_per_s - v_inf;
    dx = v_inf * t + c * tau_ * one_minus;
    v1 = v_inf + c * decay;
    v2 = v_inf * v_inf * t + 2.0 * v_inf * c * tau_ * one_minus +
         c * c * 0.5 * tau_ * one_minus * (1.0 + decay);
  } else {
    const double a = f / m_;
    const double v0 = s.v_m_per_s;
    dx = v0 * t + 0.5 * a * t * t;
    v1 = v0 + a * t;
    v2 = v0 * v0 * t + v0 * a * t * t + a * a * t * t * t / 3.0;
  }
  s.x_m += dx;
  s.v_m_per_s = v1;
  out.v_squared_integral += v2;
  out.friction_J += fc_ * std::abs(dx);
}

inline AxisStep AxisDynamics::advance(AxisState& s, double force_N, double h_s) const noexcept {
  AxisStep out;
  if (h_s <= 0.0) return out;
  if (fc_ == 0.0) {  // no friction: no reversal to find
    if (h_s == h_)
      piece(s, force_N, h_s, decay_h_, one_minus_h_, out);
    else
      piece(s, force_N, h_s, out);
    return out;
  }
  if (s.v_m_per_s == 0.0 && std::abs(force_N) <= fc_) return out;  // stuck: static friction holds

  const double sgn = s.v_m_per_s != 0.0 ? (s.v_m_per_s > 0.0 ? 1.0 : -1.0)
                                        : (force_N > 0.0 ? 1.0 : -1.0);
  const double f = force_N - sgn * fc_;  // net force while sliding in direction sgn

  AxisState trial = s;
  AxisStep trial_out;
  if (h_s == h_)
    piece(trial, f, h_s, decay_h_, one_minus_h_, trial_out);
  else
    piece(trial, f, h_s, trial_out);
  if (trial.v_m_per_s * sgn > 0.0) {  // no reversal within the step
    s = trial;
    return trial_out;
  }

  // The velocity reaches zero at t0 < h: advance there, then stick or slip
  // the other way for the rest of the step.
  double t0 = h_s;
  if (b_ > 0.0) {
    const double v_inf = f / b_;
    const double c = s.v_m_per_s - v_inf;
    if (v_inf * sgn < 0.0) t0 = tau_ * std::log(c / -v_inf);
  } else {
    const double a = f / m_;
    if (a * sgn < 0.0) t0 = -s.v_m_per_s / a;
  }
  t0 = std::clamp(t0, 0.0, h_s);
  piece(s, f, t0, out);
  s.v_m_per_s = 0.0;
  const double rest = h_s - t0;
  if (rest > 0.0 && std::abs(force_N) > fc_) {
    const double sgn2 = force_N > 0.0 ? 1.0 : -1.0;
    piece(s, force_N - sgn2 * fc_, rest, out);
  }
  return out;
}

}  // namespace haptic::plugins::simulated
