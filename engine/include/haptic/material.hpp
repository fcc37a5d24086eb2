#pragma once
// Surface material of a scene object: what the stabilizer is asked to render.
namespace haptic {

struct Material {
  double stiffness_N_per_m = 0.0;  // desired stiffness k_de
  double damping_N_s_per_m = 0.0;  // desired surface damping
  double friction = 0.0;           // Coulomb coefficient for the proxy (dimensionless)
};

}  // namespace haptic
