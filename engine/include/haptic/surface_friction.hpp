#pragma once
// Coulomb friction on the surfaces, rendered by the engine for every
// stabilizer alike (stabilizers render the normal direction only).
//
// Each touched object holds a stick point a in its tangent plane. The
// friction force is a spring to it, and the point slips when the spring
// would exceed the Coulomb limit, so sliding gives exactly mu times the
// normal force the stabilizer rendered on that contact:
//
//   d_t = (I - n n^T) (a - x),   f_n = max(0, F . n)
//   if k_t |d_t| > mu f_n:  a <- x + d_t mu f_n / (k_t |d_t|)   (slip)
//   F_t = k_t d_t
//
// k_t = min(K, 2 b_m / T): while stuck, a is a spring in the tangent plane,
// sampled and quantized like the wall, so it gets the device's critical
// stiffness (seed eq. 1) at most; K, the material's stiffness, when b_m is
// unknown. A contact that ends drops its stick point.
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <boost/config.hpp>

#include "haptic/collision.hpp"
#include "haptic/device.hpp"

namespace haptic {

class BOOST_SYMBOL_VISIBLE SurfaceFriction {
 public:
  // Room for `capacity` simultaneous contacts, fixed here.
  explicit SurfaceFriction(const DeviceInfo& device, std::size_t capacity = 16);

  // The friction force to add to the stabilizer's `stabilizer_force_N`, N,
  // and the stick points moved on. Never allocates; zero when no contact
  // has friction.
  Eigen::Vector3d update(const Eigen::Vector3d& hip_m, std::span<const Contact> contacts,
                         const Eigen::Vector3d& stabilizer_force_N) noexcept;
  void reset() noexcept { count_ = 0; }

  // Tangential stiffness for a material of stiffness K, N/m.
  double stiffness(double material_stiffness_N_per_m) const noexcept;

 private:
  struct Stick {
    int object = -1;
    Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  };
  double critical_stiffness_N_per_m_ = 0.0;  // 2 b_m / T, 0 = unknown
  std::vector<Stick> sticks_, next_;          // sized once; count_ in use
  std::size_t count_ = 0;
};

}  // namespace haptic
