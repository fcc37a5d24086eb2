#include "thermal_limiter.hpp"

#include <cmath>

namespace haptic::plugins::simulated {

ThermalLimiter::ThermalLimiter(double peak_N, double continuous_N, double time_constant_s,
                               double recovery)
    : peak_(peak_N),
      continuous_(continuous_N),
      tau_(time_constant_s),
      recovery_(recovery),
      enabled_(continuous_N < peak_N && time_constant_s > 0.0) {}

void ThermalLimiter::update(double applied_N, double dt_s) noexcept {
  if (!enabled_ || dt_s <= 0.0) return;
  // Exact for a force held over dt_s; the factor is computed again only when dt_s changes.
  if (dt_s != dt_s_) {
    dt_s_ = dt_s;
    a_ = -std::expm1(-dt_s / tau_);
  }
  const double a = a_;
  theta_ += (applied_N * applied_N - theta_) * a;
  const double cont2 = continuous_ * continuous_;
  if (!limited_ && theta_ > cont2) limited_ = true;
  if (limited_ && theta_ < recovery_ * recovery_ * cont2) limited_ = false;
}

}  // namespace haptic::plugins::simulated
