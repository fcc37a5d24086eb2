#pragma once
// Coulomb friction on the surfaces, rendered by the engine for every
// stabilizer alike (stabilizers render the normal direction only).
//
// The stabilizer's force F is first split into normal forces f_i >= 0 on
// the contacts' normals (least squares, F ~ sum f_i n_i). Each touched
// object then holds one stick point a; with P the projection onto the
// object's tangent space (orthogonal to all of its contact normals: a plane
// on a face, a line along a crease, nothing in a corner) and f_n the sum of
// its normal forces:
//
//   d_t = P (a - x)
//   if k_t |d_t| > mu f_n:  a <- x + d_t mu f_n / (k_t |d_t|)   (slip)
//   F_t = k_t d_t
//
// so sliding gives exactly mu f_n against the motion. k_t = min(K, 0.8 *
// 2 b_m / T): while stuck, a is a spring sampled and quantized like the
// wall, so it stays below the device's critical stiffness (seed eq. 1) with
// the margin of SFA's default k_v; K, the material's stiffness, when b_m is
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
  // Contacts beyond this many in one tick get no friction.
  static constexpr std::size_t kMaxContacts = 16;

  explicit SurfaceFriction(const DeviceInfo& device);

  // The friction force to add to the stabilizer's `stabilizer_force_N`, N,
  // and the stick points moved on. Never allocates; zero when no contact
  // has friction.
  Eigen::Vector3d update(const Eigen::Vector3d& hip_m, std::span<const Contact> contacts,
                         const Eigen::Vector3d& stabilizer_force_N) noexcept;
  void reset() noexcept { count_ = 0; }

  // Tangential stiffness for a material of stiffness K, N/m.
  double stiffness(double material_stiffness_N_per_m) const noexcept;

  // The split of `force_N` into non-negative magnitudes along the contacts'
  // normals (out[i] for contacts[i]), N.
  static void normal_forces(std::span<const Contact> contacts, const Eigen::Vector3d& force_N,
                            std::span<double> out) noexcept;

 private:
  struct Stick {
    int object = -1;
    Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  };
  double stick_stiffness_limit_N_per_m_ = 0.0;  // 0.8 * 2 b_m / T, 0 = unknown
  Stick sticks_[kMaxContacts], next_[kMaxContacts];
  std::size_t count_ = 0;
};

}  // namespace haptic
