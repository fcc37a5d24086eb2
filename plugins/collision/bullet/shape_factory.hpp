#pragma once
// Scene objects to shapes.
#include <memory>
#include <string>

#include "haptic/scene_object.hpp"
#include "shape.hpp"

namespace haptic::plugins::bullet {

struct ShapeOptions {
  double probe_radius_m = 0.0;
  bool bullet_mesh_tree = false;  // Bullet's quantized BVH instead of the own AABB tree
};

// Throws SceneError naming `where` when the object cannot be rendered.
std::unique_ptr<Shape> make_shape(const SceneObject& object, const ShapeOptions& options,
                                  const std::string& where);

}  // namespace haptic::plugins::bullet
