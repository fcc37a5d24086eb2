#pragma once
// The per-tick signals every benchmark metric reads, reduced to one contact
// seen along its normal. Built by the runner from the engine each tick (or by
// hand in tests). SI units.
#include <cstddef>
#include <vector>

namespace haptic::bench {

struct ContactTrace {
  double period_s = 1e-3;      // nominal servo period
  double encoder_step_m = 0.0; // q of the device (0 = unquantized)
  double max_force_N = 0.0;    // device peak force (0 = unknown)
  double damping_N_s_per_m = 0.0;  // device physical damping b_m (0 = unknown)

  std::vector<double> time_s;
  // Penetration along the tracked contact normal from the object's original
  // boundary, m (> 0 inside). While the engine reports a contact it is the
  // deepest contact's depth; after the contact ends it continues against the
  // last contact's tangent plane (< 0 outside); NaN before the first contact.
  std::vector<double> penetration_m;
  // Applied force along that normal, N (> 0 pushes out).
  std::vector<double> force_N;
  // 1 while touching: the collision reports a contact or a force is applied.
  std::vector<double> touching;
  // 1 when the applied force differs from the stabilizer's command (safety
  // clamp) or sits at the device's peak force.
  std::vector<double> saturated;
  // Index of the scene object of the tracked contact (-1 before the first).
  std::vector<int> object;
  // Components of the tracked contact normal (world frame), for per-axis figures.
  std::vector<double> normal_x, normal_y, normal_z;
  // Applied force vector, N.
  std::vector<double> force_x_N, force_y_N, force_z_N;
  // Measured position, m.
  std::vector<double> x_m, y_m, z_m;
  // Work done by the rendered force on the handle since t = 0, J (> 0 = the
  // environment gave energy to the device).
  std::vector<double> actuator_energy_J;
  // Energy the device's damping, friction and end stops dissipated since t = 0, J
  // (the simulated device's bookkeeping; empty for a real device).
  std::vector<double> dissipated_energy_J;
  // Kinetic energy of the device (and a rigidly held hand), J (bookkeeping; may be empty).
  std::vector<double> kinetic_energy_J;
  // The operator script segment the tick belongs to (-1 when not scripted).
  std::vector<int> operator_segment;

  std::size_t size() const { return time_s.size(); }
  void reserve(std::size_t n);
  // Empties every signal and keeps its capacity (a trace reused for the next run).
  void clear();
  // Appends one tick; vectors that are used optionally stay in step.
  void push_back(double t, double e, double f, bool touch, bool sat, int obj);
  // The per-axis signals of the same tick (normal, force, position), in one call.
  void push_axes(const double normal[3], const double force_N[3], const double position_m[3]);
};

}  // namespace haptic::bench
