#include "shape_factory.hpp"

#include <cmath>

#include "haptic/errors.hpp"
#include "plane_shape.hpp"
#include "pose.hpp"

namespace haptic::plugins::bullet {

std::unique_ptr<Shape> make_shape(const SceneObject& o, const ShapeOptions& options,
                                  const std::string& where) {
  const Pose pose(o.orientation, o.position_m);
  const double r = options.probe_radius_m;
  switch (o.shape) {
    case ShapeType::plane:
      if (!(o.normal.norm() > 0.0)) throw SceneError(where + ".normal: must not be zero");
      return std::make_unique<PlaneShape>(pose.dir_to_world(o.normal), o.position_m, r);
    default:
      break;
  }
  throw SceneError(where + ": shape not supported yet by the bullet plugin");
}

}  // namespace haptic::plugins::bullet
