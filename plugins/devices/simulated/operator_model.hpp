#pragma once
// What acts on the simulated device's handle from outside: the scene's
// "operator" section (docs/operators.md). The device integrates in substeps
// of h; per substep the operator's force is split into a part held constant
// over the substep (held_force) and a viscous part -coupling().damping * v
// that the device folds into its exact mass-damper solution. An operator
// rigidly attached to the handle also adds its mass (coupling().mass).
// Kinematic operators (prescribed motion) instead impose the handle motion.
// Every call made during a run is noexcept and allocation-free.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace haptic::plugins::simulated {

struct OperatorCoupling {
  double mass_kg = 0.0;              // moves with the handle (rigid grasp)
  double damping_N_s_per_m = 0.0;    // force -damping * v on the handle, per axis
};

class OperatorModel {
 public:
  virtual ~OperatorModel();

  virtual OperatorCoupling coupling() const noexcept { return {}; }

  // Kinematic operators return true and give the handle's true motion.
  virtual bool prescribes_motion() const noexcept { return false; }
  virtual void motion(double /*t_s*/, Eigen::Vector3d& x_m, Eigen::Vector3d& v_m_per_s) const noexcept {
    x_m.setZero();
    v_m_per_s.setZero();
  }

  // Once per device sample, before its substeps, with the handle's true state.
  virtual void begin_sample(double /*t_s*/, double /*dt_s*/, const Eigen::Vector3d& /*x_m*/,
                            const Eigen::Vector3d& /*v_m_per_s*/) noexcept {}
  // Per piece [t, t + h], in this order: step() advances the operator's own
  // state over the piece given the handle's state at t; held_force() then
  // gives the velocity-independent force on the handle held over the piece
  // (N), and may use the operator's state at both ends of the piece.
  virtual void step(double /*t_s*/, double /*h_s*/, const Eigen::Vector3d& /*x_m*/,
                    const Eigen::Vector3d& /*v_m_per_s*/) noexcept {}
  virtual Eigen::Vector3d held_force(double t_s, double h_s, const Eigen::Vector3d& x_m,
                                     const Eigen::Vector3d& v_m_per_s) noexcept = 0;

  // Back to the initial state; `seed` drives any randomness.
  virtual void reset(std::uint64_t seed) noexcept = 0;

  // The index of the script segment the operator is in (-1: no script).
  virtual int segment() const noexcept { return -1; }

  // Extra signals (names with units) and their values.
  virtual const std::vector<std::string>& signal_names() const;
  virtual void read_signals(std::span<double> /*out*/) const noexcept {}
};

}  // namespace haptic::plugins::simulated
