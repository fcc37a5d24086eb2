#pragma once
// The computation delay of the force path: the force written at sample n is
// applied during sample n + delay. Fixed capacity, so it never allocates.
#include <array>
#include <cstdint>

#include <Eigen/Core>

namespace haptic::plugins::simulated {

class ForceDelayLine {
 public:
  static constexpr int kMaxDelay = 100;  // the profile key's range

  explicit ForceDelayLine(int delay_samples = 0) : delay_(delay_samples) {}

  void push(const Eigen::Vector3d& force_N) noexcept {
    buffer_[written_ % buffer_.size()] = force_N;
    ++written_;
  }
  // The force due now: written `delay` writes ago, zero before that.
  Eigen::Vector3d output() const noexcept {
    const std::uint64_t d = static_cast<std::uint64_t>(delay_);
    if (written_ <= d) return Eigen::Vector3d::Zero();
    return buffer_[(written_ - 1 - d) % buffer_.size()];
  }
  void reset() noexcept { written_ = 0; }
  int delay() const noexcept { return delay_; }

 private:
  std::array<Eigen::Vector3d, kMaxDelay + 1> buffer_{};
  std::uint64_t written_ = 0;
  int delay_ = 0;
};

}  // namespace haptic::plugins::simulated
