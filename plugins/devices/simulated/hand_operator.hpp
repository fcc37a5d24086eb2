#pragma once
// A human hand as a mass-spring-damper tracking a scripted reference x_r(t):
//   m_h x_h'' = k_h (x_r - x_h) + b_h (v_r - v_h) - F_grip + F_tremor + F_noise
// held on the handle either rigidly (the hand's mass moves with the handle,
// F on handle = k_h (x_r - x) + b_h (v_r - v) + disturbances) or through a
// grip (F_grip = k_g (x_h - x) + b_g (v_h - v) on the handle). Parameters
// and their sources: docs/operators.md.
#include <cstdint>
#include <limits>

#include "axis_dynamics.hpp"
#include "gaussian_noise.hpp"
#include "hand_script.hpp"
#include "operator_model.hpp"

namespace haptic::plugins::simulated {

struct HandParams {
  bool rigid = false;
  double mass_kg = 0.3;
  double damping_N_s_per_m = 2.0;
  double stiffness_N_per_m = 300.0;
  double grip_stiffness_N_per_m = 300.0;
  double grip_damping_N_s_per_m = 0.3;
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();  // reference start point
  double tremor_amplitude_N = 0.0;
  double tremor_frequency_Hz = 10.0;
  double noise_N = 0.0;              // rms of the band-limited force noise, per axis
  double noise_bandwidth_Hz = 20.0;  // first-order cutoff of that noise
};

class HandOperator final : public OperatorModel {
 public:
  HandOperator(const HandParams& params, HandScript script, const Eigen::Vector3d& handle_start_m,
               std::uint64_t seed);

  OperatorCoupling coupling() const noexcept override;
  void begin_sample(double t_s, double dt_s, const Eigen::Vector3d& x_m,
                    const Eigen::Vector3d& v_m_per_s) noexcept override;
  Eigen::Vector3d held_force(double t_s, double h_s, const Eigen::Vector3d& x_m,
                             const Eigen::Vector3d& v_m_per_s) noexcept override;
  void step(double t_s, double h_s, const Eigen::Vector3d& x_m,
            const Eigen::Vector3d& v_m_per_s) noexcept override;
  void reset(std::uint64_t seed) noexcept override;

  int segment() const noexcept override { return static_cast<int>(script_.segment()); }
  const std::vector<std::string>& signal_names() const override;
  void read_signals(std::span<double> out) const noexcept override;

  const HandParams& params() const noexcept { return p_; }
  const HandScript& script() const noexcept { return script_; }
  const Eigen::Vector3d& reference() const noexcept { return x_ref_; }
  // The hand body (the handle itself when rigid).
  const Eigen::Vector3d& hand_position() const noexcept { return x_hand_; }

 private:
  HandParams p_;
  HandScript script_;
  AxisDynamics hand_axis_;  // the hand body in grip mode: m_h with b_h + b_g
  Eigen::Vector3d handle_start_;
  GaussianNoise rng_;
  Eigen::Vector3d tremor_phase_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d noise_state_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d disturbance_ = Eigen::Vector3d::Zero();  // tremor + noise, held over a sample
  Eigen::Vector3d x_ref_ = Eigen::Vector3d::Zero(), v_ref_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d x_hand_ = Eigen::Vector3d::Zero(), v_hand_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sample_ref_start_ = Eigen::Vector3d::Zero();  // reference at the sample's start
  double sample_t0_ = 0.0;
  Eigen::Vector3d hand_start_ = Eigen::Vector3d::Zero();  // hand position at the piece's start
  Eigen::Vector3d v_previous_ = Eigen::Vector3d::Zero();  // handle velocity at the last piece's start
  // The noise filter's constants for the sample time noise_dt_s_ (NaN: none yet).
  double noise_dt_s_ = std::numeric_limits<double>::quiet_NaN();
  double noise_decay_ = 0.0, noise_input_rms_ = 0.0;
  std::vector<std::string> names_;
};

// Inline: the simulated device calls these once per substep (its innermost
// loop), through a HandOperator pointer, so that they inline there.
inline void HandOperator::step(double t_s, double h_s, const Eigen::Vector3d& x, const Eigen::Vector3d& v) noexcept {
  // The reference at mid-piece, linear between the sample's ends (its
  // curvature over one sample is far below a nanometre).
  x_ref_ = sample_ref_start_ + (t_s + 0.5 * h_s - sample_t0_) * v_ref_;
  if (p_.rigid) return;
  // The hand body over the piece, under its arm spring-damper, the grip and
  // the disturbances. Viscous terms on v_hand are solved exactly; springs
  // use mid-piece positions and the handle's velocity is extrapolated to
  // mid-piece from the previous piece, so the coupling is second order in h.
  if (hand_axis_.step_s() != h_s) hand_axis_.set_step(h_s);
  const double k = p_.stiffness_N_per_m, b = p_.damping_N_s_per_m;
  const double kg = p_.grip_stiffness_N_per_m, bg = p_.grip_damping_N_s_per_m;
  const double half = 0.5 * h_s;
  hand_start_ = x_hand_;
  for (int i = 0; i < 3; ++i) {
    const double v_mid = 1.5 * v[i] - 0.5 * v_previous_[i];
    const double x_mid = x[i] + half * v[i];
    const double hand_mid = x_hand_[i] + half * v_hand_[i];
    const double f = k * (x_ref_[i] - hand_mid) + b * v_ref_[i] - kg * (hand_mid - x_mid) + bg * v_mid +
                     disturbance_[i];
    AxisState s{x_hand_[i], v_hand_[i]};
    hand_axis_.advance_frictionless_step(s, f);
    x_hand_[i] = s.x_m;
    v_hand_[i] = s.v_m_per_s;
  }
  v_previous_ = v;
}

inline Eigen::Vector3d HandOperator::held_force(double, double h_s, const Eigen::Vector3d& x,
                                                const Eigen::Vector3d& v) noexcept {
  // Springs act on mid-piece positions (x + v h/2): second order in h,
  // where holding the start value would be first order.
  const Eigen::Vector3d x_mid = x + (0.5 * h_s) * v;
  if (p_.rigid) {
    x_hand_ = x;
    return p_.stiffness_N_per_m * (x_ref_ - x_mid) + p_.damping_N_s_per_m * v_ref_ + disturbance_;
  }
  // The hand has already moved over this piece (step): its mean position and
  // mean velocity over the piece.
  const Eigen::Vector3d hand_mid = 0.5 * (hand_start_ + x_hand_);
  const Eigen::Vector3d hand_velocity = (x_hand_ - hand_start_) / h_s;
  return p_.grip_stiffness_N_per_m * (hand_mid - x_mid) + p_.grip_damping_N_s_per_m * hand_velocity;
}

}  // namespace haptic::plugins::simulated
