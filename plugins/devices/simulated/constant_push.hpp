#pragma once
// A constant force on the handle: the seed paper's ball resting on a floor
// under gravity (§III). {"type": "constant_push", "force": [fx, fy, fz]}.
#include "operator_model.hpp"

namespace haptic::plugins::simulated {

class ConstantPush final : public OperatorModel {
 public:
  explicit ConstantPush(const Eigen::Vector3d& force_N) : force_(force_N) {}
  Eigen::Vector3d held_force(double, double, const Eigen::Vector3d&,
                             const Eigen::Vector3d&) noexcept override {
    return force_;
  }
  void reset(std::uint64_t) noexcept override {}

 private:
  Eigen::Vector3d force_;
};

}  // namespace haptic::plugins::simulated
