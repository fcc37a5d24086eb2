#include "axis_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace haptic::plugins::simulated {

AxisDynamics::AxisDynamics(double mass_kg, double damping_N_s_per_m, double friction_N)
    : m_(mass_kg), b_(damping_N_s_per_m), fc_(friction_N) {
  tau_ = b_ > 0.0 ? m_ / b_ : 0.0;
}

void AxisDynamics::set_step(double h_s) noexcept {
  h_ = h_s;
  if (b_ > 0.0) {
    one_minus_h_ = -std::expm1(-h_s / tau_);
    decay_h_ = 1.0 - one_minus_h_;
  } else {
    one_minus_h_ = 0.0;
    decay_h_ = 1.0;
  }
}

void AxisDynamics::piece(AxisState& s, double f, double t, AxisStep& out) const noexcept {
  if (b_ > 0.0) {
    const double one_minus = -std::expm1(-t / tau_);
    piece(s, f, t, 1.0 - one_minus, one_minus, out);
  } else {
    piece(s, f, t, 1.0, 0.0, out);
  }
}

void AxisDynamics::piece(AxisState& s, double f, double t, double decay, double one_minus,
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

AxisStep AxisDynamics::advance(AxisState& s, double force_N, double h_s) const noexcept {
  AxisStep out;
  if (h_s <= 0.0) return out;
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
