#pragma once
// The god-object (proxy) collision backend: the proxy is a point that never
// enters the (probe-grown) objects; each tick it moves as close to the HIP as
// the surfaces allow (Zilles & Salisbury 1995, Ruspini et al. 1997), and every
// surface that holds it back becomes one contact: depth along that surface's
// normal, measured from the HIP. Moving by swept segments from the previous
// proxy position means a fast HIP cannot skip through a thin object.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "haptic/collision.hpp"
#include "shape.hpp"

namespace haptic::plugins::bullet {

class GodObjectBackend final : public CollisionBackend {
 public:
  // At most this many surfaces hold the proxy at once (a corner); a point in
  // 3-D is fixed by three.
  static constexpr int kMaxConstraints = 3;
  // Sweeps per tick, an upper bound; a tick on one surface needs one or two.
  static constexpr int kMaxIterations = 12;

  // shapes[i] renders scene object i with materials[i].
  GodObjectBackend(std::vector<std::unique_ptr<Shape>> shapes, std::vector<Material> materials);

  std::size_t capacity() const override { return kMaxConstraints; }
  std::size_t query(const Eigen::Vector3d& hip_world_m, std::span<Contact> out) noexcept override;
  Eigen::Vector3d proxy_position() const override { return proxy_; }
  void reset() override;
  void set_material(std::size_t object, const Material& material) noexcept override;

  const std::vector<std::string>& signal_names() const override;
  void read_signals(std::span<double> out) const noexcept override;

  std::size_t object_count() const noexcept { return shapes_.size(); }
  const Shape& shape(std::size_t i) const noexcept { return *shapes_[i]; }
  // Sweeps used by the last query (for benchmarks and tests).
  int last_iterations() const noexcept { return iterations_; }

 private:
  // A surface holding the proxy: the plane n . x = d tangent to object
  // `object` at its `feature`; the proxy stays at n . x >= d + kSkin.
  struct Constraint {
    Eigen::Vector3d n = Eigen::Vector3d::UnitY();
    double d = 0.0;
    int object = -1;
    int feature = -1;
  };

  // First hit of a -> b over all objects but `ignore`. When the segment
  // slides on (hint_object, hint_feature), that shape may use the feature's
  // neighbourhood.
  bool sweep(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int ignore, SegmentHit& hit, int& object,
             int hint_object = -1, int hint_feature = -1) const noexcept;
  Eigen::Vector3d solve_goal(const Eigen::Vector3d& hip, const Eigen::Vector3d& fallback) const noexcept;
  bool feasible(const Eigen::Vector3d& x) const noexcept;
  void add_constraint(const SegmentHit& hit, int object) noexcept;
  void refine_round(const Eigen::Vector3d& hip, Eigen::Vector3d& p) noexcept;
  void push_out(Eigen::Vector3d& p) noexcept;

  std::vector<std::unique_ptr<Shape>> shapes_;
  std::vector<Material> materials_;
  std::array<Constraint, kMaxConstraints> constraints_{};
  int count_ = 0;
  Eigen::Vector3d proxy_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d hip_ = Eigen::Vector3d::Zero();
  bool has_proxy_ = false;
  int iterations_ = 0;
  std::size_t last_contacts_ = 0;
};

}  // namespace haptic::plugins::bullet
