#include "coupled_tool.hpp"

namespace haptic::plugins::virtual_coupling {

void CoupledTool::begin(double device_e_m, double device_rate_m_per_s, double period_s) noexcept {
  e_ = device_e_m - device_rate_m_per_s * period_s;  // where the device (and tool) was
  v_ = device_rate_m_per_s;
  touching_ = false;
}

double CoupledTool::step(const CouplingParameters& c, double K, double B, double e_d, double v_d,
                         double T) noexcept {
  const double m = c.tool_mass_kg, kc = c.stiffness_N_per_m, bc = c.damping_N_s_per_m;
  // Backward Euler, v_t = (e_t - e_prev)/T:
  //   e_t*[m/T^2 + k_c + b_c/T (+ K + B/T)] =
  //     m/T^2*e_prev + m/T*v_prev + k_c*e_d + b_c*v_d + b_c/T*e_prev (+ B/T*e_prev)
  const double inertia = m / (T * T);
  const double rhs_free = inertia * e_ + (m / T) * v_ + kc * e_d + bc * v_d + (bc / T) * e_;
  const double lhs_free = inertia + kc + bc / T;
  double e_next = lhs_free > 0.0 ? rhs_free / lhs_free : e_d;
  touching_ = false;
  if (e_next > 0.0) {
    // The free tool would enter the object: the wall holds it.
    double b_wall = B;
    e_next = (rhs_free + (b_wall / T) * e_) / (lhs_free + K + b_wall / T);
    if (K * e_next + b_wall * (e_next - e_) / T < 0.0) {
      // The wall's damper would pull the tool in: a unilateral wall only pushes.
      b_wall = 0.0;
      e_next = rhs_free / (lhs_free + K);
    }
    touching_ = true;
  }
  const double v_next = (e_next - e_) / T;
  e_ = e_next;
  v_ = v_next;
  return kc * (e_d - e_) + bc * (v_d - v_);
}

}  // namespace haptic::plugins::virtual_coupling
