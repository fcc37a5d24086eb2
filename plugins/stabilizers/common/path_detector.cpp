#include "common/path_detector.hpp"

#include <algorithm>

namespace haptic::plugins::stabilizers {
namespace {
// Quantized readings differ from k*q by rounding; accept a move that is one
// part in 10^6 short of the threshold, and never flip on a zero change.
constexpr double kRelativeTolerance = 1e-6;
constexpr double kMinimumMove_m = 1e-12;
}  // namespace

void PathDetector::set_hysteresis(double hysteresis_m) noexcept {
  hysteresis_ = std::max(0.0, hysteresis_m);
}

void PathDetector::start(double e_m) noexcept {
  pressing_ = true;
  extreme_ = e_m;
  origin_ = e_m;
}

PathDetector::Event PathDetector::update(double e_m) noexcept {
  const double threshold = std::max(kMinimumMove_m, hysteresis_ * (1.0 - kRelativeTolerance));
  if (pressing_) {
    if (e_m > extreme_) {
      extreme_ = e_m;
    } else if (extreme_ - e_m >= threshold) {
      pressing_ = false;
      origin_ = extreme_;
      extreme_ = e_m;
      return Event::release_start;
    }
  } else {
    if (e_m < extreme_) {
      extreme_ = e_m;
    } else if (e_m - extreme_ >= threshold) {
      pressing_ = true;
      origin_ = extreme_;
      extreme_ = e_m;
      return Event::press_start;
    }
  }
  return Event::none;
}

}  // namespace haptic::plugins::stabilizers
