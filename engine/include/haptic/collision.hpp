#pragma once
// A collision backend: built once from the scene's objects, then queried every
// servo tick with the haptic interaction point (HIP). It keeps the proxy (god
// object) that stays on the surfaces, and writes contacts into caller storage.
#include <cstddef>
#include <span>

#include <Eigen/Core>
#include <boost/config.hpp>

#include "haptic/material.hpp"
#include "haptic/signals.hpp"

namespace haptic {

struct Contact {
  int object = -1;                                        // index into the scene's objects
  Eigen::Vector3d point_world_m = Eigen::Vector3d::Zero();  // proxy point on the surface
  Eigen::Vector3d normal_world = Eigen::Vector3d::UnitY();  // unit, pointing out of the object
  double depth_m = 0.0;                                   // penetration along the normal, > 0 inside
  Material material;
};

// query() and set_material() never allocate and should not throw:
// capacities are fixed when the backend is built. (query() is not noexcept
// so that the engine can stop a plugin that throws anyway with zero force.)
class BOOST_SYMBOL_VISIBLE CollisionBackend : public SignalSource {
 public:
  ~CollisionBackend() override;

  // Most contacts one query can report.
  virtual std::size_t capacity() const = 0;
  // Moves the proxy toward `hip_world_m` under the surface constraints and
  // writes at most out.size() contacts; returns how many.
  virtual std::size_t query(const Eigen::Vector3d& hip_world_m, std::span<Contact> out) = 0;
  virtual Eigen::Vector3d proxy_position() const = 0;
  // Proxy back to free space (it snaps to the next HIP).
  virtual void reset() = 0;
  virtual void set_material(std::size_t object, const Material& material) noexcept = 0;
};

}  // namespace haptic
