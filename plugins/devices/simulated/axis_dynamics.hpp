#pragma once
// One device axis: m*x'' + b*x' + f_c*sgn(x') = F with F held constant over
// a step, solved in closed form (no integrator error). Coulomb friction is a
// true stick/slip law: the step is split where the velocity crosses zero, and
// the axis stays stuck while |F| <= f_c.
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
};

}  // namespace haptic::plugins::simulated
