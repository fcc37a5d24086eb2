#include "haptic/bench/metrics/contact_trace.hpp"

namespace haptic::bench {

void ContactTrace::reserve(std::size_t n) {
  for (auto* v : {&time_s, &penetration_m, &force_N, &touching, &saturated, &normal_x, &normal_y, &normal_z,
                  &force_x_N, &force_y_N, &force_z_N, &x_m, &y_m, &z_m, &actuator_energy_J, &dissipated_energy_J, &kinetic_energy_J})
    v->reserve(n);
  object.reserve(n);
  operator_segment.reserve(n);
}

void ContactTrace::clear() {
  for (auto* v : {&time_s, &penetration_m, &force_N, &touching, &saturated, &normal_x, &normal_y, &normal_z,
                  &force_x_N, &force_y_N, &force_z_N, &x_m, &y_m, &z_m, &actuator_energy_J, &dissipated_energy_J, &kinetic_energy_J})
    v->clear();
  object.clear();
  operator_segment.clear();
}

void ContactTrace::push_back(double t, double e, double f, bool touch, bool sat, int obj) {
  time_s.push_back(t);
  penetration_m.push_back(e);
  force_N.push_back(f);
  touching.push_back(touch ? 1.0 : 0.0);
  saturated.push_back(sat ? 1.0 : 0.0);
  object.push_back(obj);
}

void ContactTrace::push_axes(const double normal[3], const double force_N[3], const double position_m[3]) {
  normal_x.push_back(normal[0]);
  normal_y.push_back(normal[1]);
  normal_z.push_back(normal[2]);
  force_x_N.push_back(force_N[0]);
  force_y_N.push_back(force_N[1]);
  force_z_N.push_back(force_N[2]);
  x_m.push_back(position_m[0]);
  y_m.push_back(position_m[1]);
  z_m.push_back(position_m[2]);
}

}  // namespace haptic::bench
