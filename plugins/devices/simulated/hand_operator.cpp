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
  sample_ref_start_ = x_ref_;
  sample_t0_ = 0.0;
  x_hand_ = handle_start_;
  hand_start_ = handle_start_;
  v_hand_.setZero();
  v_previous_.setZero();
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
  // The reference over this sample: its ends, and the mean velocity between.
  Eigen::Vector3d x_end, v_end;
  script_.evaluate(t_s, sample_ref_start_, v_end);
  script_.evaluate(t_s + dt_s, x_end, v_end);
  sample_t0_ = t_s;
  v_ref_ = dt_s > 0.0 ? Eigen::Vector3d((x_end - sample_ref_start_) / dt_s) : Eigen::Vector3d::Zero();

  // Disturbances, held over the sample (their bandwidth is far below the rate).
  disturbance_.setZero();
  if (p_.tremor_amplitude_N > 0.0) {
    const double a = kTwoPi * p_.tremor_frequency_Hz * (t_s + 0.5 * dt_s);
    for (int i = 0; i < 3; ++i) disturbance_[i] = p_.tremor_amplitude_N * std::sin(a + tremor_phase_[i]);
  }
  if (p_.noise_N > 0.0 && dt_s > 0.0) {
    // y += (1 - e)(w - y) with white w of variance s^2 (1 + e)/(1 - e) has rms s.
    // The filter's constants depend on dt_s alone: computed again only when it changes.
    if (dt_s != noise_dt_s_) {
      noise_dt_s_ = dt_s;
      noise_decay_ = std::exp(-kTwoPi * p_.noise_bandwidth_Hz * dt_s);
      noise_input_rms_ = p_.noise_N * std::sqrt((1.0 + noise_decay_) / (1.0 - noise_decay_));
    }
    const double e = noise_decay_;
    const double input_rms = noise_input_rms_;
    for (int i = 0; i < 3; ++i)
      noise_state_[i] += (1.0 - e) * (input_rms * rng_.normal() - noise_state_[i]);
    disturbance_ += noise_state_;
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
