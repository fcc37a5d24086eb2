#pragma once
// Continuous-force limit of the actuators, as a first-order thermal model.
// The winding heat is proportional to the force squared and leaks with one
// time constant, so the state is a low-pass of |F|^2 (N^2):
//   tau * theta' = |F|^2 - theta
// While theta exceeds F_cont^2 the amplifier folds the force back to F_cont
// (a thermal foldback); it returns to the peak limit once theta has fallen
// below (recovery * F_cont)^2. A constant force F_cont can be held forever;
// a force F > F_cont for about tau * ln(F^2 / (F^2 - F_cont^2)) from cold.
namespace haptic::plugins::simulated {

class ThermalLimiter {
 public:
  ThermalLimiter() = default;
  // continuous_N >= peak_N disables the foldback.
  ThermalLimiter(double peak_N, double continuous_N, double time_constant_s, double recovery = 0.9);

  // The force the actuators can give now, N.
  double limit() const noexcept { return limited_ ? continuous_ : peak_; }
  // Heats with the force applied over the last dt_s.
  void update(double applied_N, double dt_s) noexcept;

  double mean_square_N2() const noexcept { return theta_; }
  bool limited() const noexcept { return limited_; }
  void reset() noexcept {
    theta_ = 0.0;
    limited_ = false;
  }

 private:
  double peak_ = 0.0, continuous_ = 0.0, tau_ = 1.0, recovery_ = 0.9;
  double theta_ = 0.0;  // N^2
  double dt_s_ = -1.0, a_ = 0.0;  // the last step and its factor 1 - exp(-dt/tau)
  bool limited_ = false;
  bool enabled_ = false;
};

}  // namespace haptic::plugins::simulated
