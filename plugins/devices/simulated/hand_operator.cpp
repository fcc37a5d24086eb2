#include "hand_operator.hpp"

#include <cmath>
#include <numbers>

namespace haptic::plugins::simulated {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr std::uint64_t kHandStream = 0x68616e64ULL;  // "hand": its own random stream
}  // namespace

HandOperator::HandOperator(const HandParams& params, HandScript script,
                           const Eigen::Vector3d& handle_start_m, std::uint64_t seed)
    : p_(params),
      script_(std::move(script)),
      hand_axis_(params.mass_kg, params.damping_N_s_per_m + params.grip_damping_N_s_per_m, 0.0),
      handle_start_(handle_start_m),
      names_{"hand_reference_x_m", "hand_reference_y_m", "hand_reference_z_m",
             "hand_x_m",           "hand_y_m",           "hand_z_m",
             "hand_segment"} {
  reset(seed);
}

OperatorCoupling HandOperator::coupling() const noexcept {
  if (p_.rigid) return {p_.mass_kg, p_.damping_N_s_per_m};
  return {0.0, p_.grip_damping_N_s_per_m};
}

void HandOperator::reset(std::uint64_t seed) noexcept {
  rng_.seed(seed ^ kHandStream);
  for (int i = 0; i < 3; ++i) tremor_phase_[i] = kTwoPi * rng_.uniform();
  noise_state_.setZero();
  disturbance_.setZero();
  script_.reset(p_.start_m);
  script_.evaluate(0.0, x_ref_, v_ref_);
  x_hand_ = handle_start_;
  v_hand_.setZero();
}

void HandOperator::begin_sample(double t_s, double dt_s, const Eigen::Vector3d& x,
                                const Eigen::Vector3d& v) noexcept {
  // What the hand feels it pushes with decides when a press-to-force stops.
  script_.evaluate(t_s, x_ref_, v_ref_);
  const Eigen::Vector3d felt =
      p_.rigid ? Eigen::Vector3d(p_.stiffness_N_per_m * (x_ref_ - x) + p_.damping_N_s_per_m * (v_ref_ - v))
               : Eigen::Vector3d(p_.grip_stiffness_N_per_m * (x_hand_ - x) +
                                 p_.grip_damping_N_s_per_m * (v_hand_ - v));
  script_.sense(t_s, felt);

  // Disturbances, held over the sample (their bandwidth is far below the rate).
  disturbance_.setZero();
  if (p_.tremor_amplitude_N > 0.0) {
    const double a = kTwoPi * p_.tremor_frequency_Hz * (t_s + 0.5 * dt_s);
    for (int i = 0; i < 3; ++i) disturbance_[i] = p_.tremor_amplitude_N * std::sin(a + tremor_phase_[i]);
  }
  if (p_.noise_N > 0.0 && dt_s > 0.0) {
    // y += (1 - e)(w - y) with white w of variance s^2 (1 + e)/(1 - e) has rms s.
    const double e = std::exp(-kTwoPi * p_.noise_bandwidth_Hz * dt_s);
    const double input_rms = p_.noise_N * std::sqrt((1.0 + e) / (1.0 - e));
    for (int i = 0; i < 3; ++i)
      noise_state_[i] += (1.0 - e) * (input_rms * rng_.normal() - noise_state_[i]);
    disturbance_ += noise_state_;
  }
}

Eigen::Vector3d HandOperator::held_force(double t_s, double h_s, const Eigen::Vector3d& x,
                                         const Eigen::Vector3d& v) noexcept {
  // Springs act on positions predicted at mid-piece (x + v h/2): second
  // order in h, where holding the start value would be first order.
  script_.evaluate(t_s + 0.5 * h_s, x_ref_, v_ref_);
  const Eigen::Vector3d x_mid = x + (0.5 * h_s) * v;
  if (p_.rigid) {
    x_hand_ = x;
    return p_.stiffness_N_per_m * (x_ref_ - x_mid) + p_.damping_N_s_per_m * v_ref_ + disturbance_;
  }
  const Eigen::Vector3d hand_mid = x_hand_ + (0.5 * h_s) * v_hand_;
  return p_.grip_stiffness_N_per_m * (hand_mid - x_mid) + p_.grip_damping_N_s_per_m * v_hand_;
}

void HandOperator::step(double, double h_s, const Eigen::Vector3d& x, const Eigen::Vector3d& v) noexcept {
  if (p_.rigid) return;
  // The hand body under its arm spring-damper, the grip and the
  // disturbances; viscous terms on v_hand are solved exactly, the rest held.
  if (hand_axis_.step_s() != h_s) hand_axis_.set_step(h_s);
  const Eigen::Vector3d hand_mid = x_hand_ + (0.5 * h_s) * v_hand_;
  const Eigen::Vector3d x_mid = x + (0.5 * h_s) * v;
  const Eigen::Vector3d f = p_.stiffness_N_per_m * (x_ref_ - hand_mid) + p_.damping_N_s_per_m * v_ref_ -
                            p_.grip_stiffness_N_per_m * (hand_mid - x_mid) + p_.grip_damping_N_s_per_m * v +
                            disturbance_;
  for (int i = 0; i < 3; ++i) {
    AxisState s{x_hand_[i], v_hand_[i]};
    hand_axis_.advance(s, f[i], h_s);
    x_hand_[i] = s.x_m;
    v_hand_[i] = s.v_m_per_s;
  }
}

const std::vector<std::string>& HandOperator::signal_names() const { return names_; }

void HandOperator::read_signals(std::span<double> out) const noexcept {
  if (out.size() < names_.size()) return;
  for (int i = 0; i < 3; ++i) {
    out[i] = x_ref_[i];
    out[3 + i] = x_hand_[i];
  }
  out[6] = static_cast<double>(script_.segment());
}

}  // namespace haptic::plugins::simulated
