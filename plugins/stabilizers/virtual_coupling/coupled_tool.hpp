#pragma once
// The simulated tool of a virtual coupling on one contact, 1-D along the
// contact normal (penetration coordinates: > 0 inside the object). The tool
// (mass m, 0 = massless) is held by the VE's spring-damper (K, B) while it
// penetrates, and pulled toward the device by the coupling (k_c, b_c):
//
//   m * dv_t/dt = k_c*(e_d - e_t) + b_c*(v_d - v_t) - [K*e_t + B*v_t]_{e_t > 0}
//
// integrated with backward (implicit) Euler, which is dissipative for this
// linear network, so the tool adds no energy of its own; the unilateral
// wall is resolved by trying the free tool first and the contact otherwise.
// The force on the device (> 0 pushes out) is the coupling force.
namespace haptic::plugins::virtual_coupling {

struct CouplingParameters {
  double stiffness_N_per_m = 0.0;  // k_c
  double damping_N_s_per_m = 0.0;  // b_c
  double tool_mass_kg = 0.0;       // 0 = massless (quasi-static) tool
};

class CoupledTool {
 public:
  // First sample of a contact: the tool was with the device, which moved
  // at `device_rate` (m/s) onto penetration `device_e` (m).
  void begin(double device_e_m, double device_rate_m_per_s, double period_s) noexcept;
  // One implicit step; returns the coupling force on the device, N.
  double step(const CouplingParameters& c, double wall_k_N_per_m, double wall_b_N_s_per_m,
              double device_e_m, double device_rate_m_per_s, double period_s) noexcept;

  double penetration_m() const noexcept { return e_; }
  double rate_m_per_s() const noexcept { return v_; }
  bool touching() const noexcept { return touching_; }

 private:
  double e_ = 0.0;  // tool penetration, m
  double v_ = 0.0;  // tool penetration rate, m/s
  bool touching_ = false;
};

}  // namespace haptic::plugins::virtual_coupling
