#include "haptic/safety.hpp"

#include <algorithm>
#include <cmath>

namespace haptic {

SafetyFilter::SafetyFilter(const DeviceInfo& device, const SafetyOptions& options) : options_(options) {
  if (!std::isfinite(options_.max_force_N) && device.max_force_N > 0)
    options_.max_force_N = device.max_force_N;
  if (!std::isfinite(options_.continuous_force_N) && device.continuous_force_N > 0)
    options_.continuous_force_N = device.continuous_force_N;
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(std::max(0.0, options_.workspace_margin_m));
  workspace_min_m_ = device.workspace_min_m - margin;
  workspace_max_m_ = device.workspace_max_m + margin;
  reset();
}

Eigen::Vector3d SafetyFilter::filter(const Eigen::Vector3d& commanded_N, double period_s,
                                     const Eigen::Vector3d& position_m) noexcept {
  const bool inside = (position_m.array() >= workspace_min_m_.array()).all() &&
                      (position_m.array() <= workspace_max_m_.array()).all();
  // (A non-finite position is the engine's to refuse, with its own message.)
  if (inside || !position_m.allFinite()) return filter(commanded_N, period_s);
  ++outside_ticks_;
  last_N_.setZero();
  return last_N_;
}

void SafetyFilter::reset() noexcept {
  fault_ = nullptr;
  last_N_.setZero();
  mean_square_N2_ = 0.0;
  ramp_elapsed_s_ = 0.0;
  ramp_armed_ = options_.ramp_time_s <= 0.0;
  outside_ticks_ = 0;
}

void SafetyFilter::trip(const char* reason) noexcept {
  if (!fault_) fault_ = reason;
  last_N_.setZero();
}

Eigen::Vector3d SafetyFilter::filter(const Eigen::Vector3d& commanded_N, double period_s) noexcept {
  if (fault_) return Eigen::Vector3d::Zero();
  if (!commanded_N.allFinite()) {
    trip("the commanded force is not finite (NaN or Inf)");
    return Eigen::Vector3d::Zero();
  }
  const double dt = std::isfinite(period_s) && period_s > 0.0 ? period_s : 0.0;
  Eigen::Vector3d f = commanded_N;

  // Ramp in at start, and only once the command is small, so enabling forces
  // never lands the user on a large step.
  if (!ramp_armed_) {
    if (f.norm() > options_.ramp_arm_force_N) return last_N_ = Eigen::Vector3d::Zero();
    ramp_armed_ = true;
  }
  if (options_.ramp_time_s > 0.0 && ramp_elapsed_s_ < options_.ramp_time_s) {
    ramp_elapsed_s_ += dt;
    f *= std::min(1.0, ramp_elapsed_s_ / options_.ramp_time_s);
  }

  // Peak limit: scale the vector, keeping its direction.
  const double peak = options_.max_force_N;
  if (f.norm() > peak) f *= peak / f.norm();

  // Continuous limit: a first-order thermal model, the low-pass of |F|^2 with
  // time constant tau stands for winding temperature; while its root exceeds
  // the continuous rating the force is held to the rating.
  if (std::isfinite(options_.continuous_force_N) && options_.thermal_time_constant_s > 0.0) {
    const double limit = options_.continuous_force_N;
    if (std::sqrt(mean_square_N2_) > limit && f.norm() > limit) f *= limit / f.norm();
    const double a = std::min(1.0, dt / options_.thermal_time_constant_s);
    mean_square_N2_ += a * (f.squaredNorm() - mean_square_N2_);
  }

  // Force-rate limit.
  if (std::isfinite(options_.max_force_rate_N_per_s) && dt > 0.0) {
    const Eigen::Vector3d step = f - last_N_;
    const double max_step = options_.max_force_rate_N_per_s * dt;
    if (step.norm() > max_step) f = last_N_ + step * (max_step / step.norm());
  }
  last_N_ = f;
  return f;
}

}  // namespace haptic
