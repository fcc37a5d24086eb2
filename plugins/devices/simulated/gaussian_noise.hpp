#pragma once
// Reproducible normal deviates: mt19937_64 (fully specified by the standard)
// and a Box-Muller transform written here, so a seed gives the same numbers
// with any standard library (std::normal_distribution is not specified).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace haptic::plugins::simulated {

class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed = 1) : engine_(seed) {}
  void seed(std::uint64_t s) noexcept {
    engine_.seed(s);
    has_spare_ = false;
  }
  // Uniform in (0, 1).
  double uniform() noexcept {
    return (static_cast<double>(engine_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }
  // Standard normal.
  double normal() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double phi = 2.0 * std::numbers::pi * uniform();
    spare_ = r * std::sin(phi);
    has_spare_ = true;
    return r * std::cos(phi);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace haptic::plugins::simulated
