// The `bullet` collision plugin: scene objects -> shapes -> a god-object
// backend. Exact analytic queries for the primitives, hull faces from
// Bullet's btConvexHullComputer, triangle meshes under an AABB tree (own, or
// Bullet's quantized BVH with `mesh_tree: bullet`).
#include "bullet_plugin.hpp"

#include "haptic/errors.hpp"
#include "haptic/plugin.hpp"
#include "god_object_backend.hpp"
#include "shape_factory.hpp"

namespace haptic::plugins::bullet {

namespace {

const ConfigKey kKeys[] = {
    {"probe_radius", ConfigType::quantity, "m", "0 m",
     "radius of the haptic interaction point: 0 = a point proxy (CHAI3D's finger-proxy uses a "
     "point too); > 0 = a small sphere",
     0.0, 0.05},
    {"mesh_tree", ConfigType::string, "", "aabb",
     "acceleration tree for triangle meshes: aabb (the plugin's own, fastest) or bullet "
     "(Bullet's quantized BVH, for comparison)",
     -1e300, 1e300, "aabb|bullet"},
};

std::unique_ptr<CollisionBackend> create(const PluginContext& context) {
  if (!context.config) throw SceneError("bullet: no configuration given");
  return make_backend(context.objects, *context.config, context.config->where());
}

}  // namespace

std::unique_ptr<GodObjectBackend> make_backend(std::span<const SceneObject> objects,
                                               const Config& config, const std::string& where) {
  ShapeOptions options;
  options.probe_radius_m = config.number("probe_radius");
  options.bullet_mesh_tree = config.string("mesh_tree") == "bullet";
  std::vector<std::unique_ptr<Shape>> shapes;
  std::vector<Material> materials;
  shapes.reserve(objects.size());
  materials.reserve(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    shapes.push_back(make_shape(objects[i], options, where + ": objects[" + std::to_string(i) + "]"));
    materials.push_back(objects[i].material);
  }
  return std::make_unique<GodObjectBackend>(std::move(shapes), std::move(materials));
}

const PluginDescriptor* descriptor() {
  static const PluginDescriptor d{kPluginAbiVersion,
                                  PluginKind::collision,
                                  "bullet",
                                  "0.1.0",
                                  "god-object proxy on planes, boxes, spheres, cylinders, capsules, "
                                  "convex hulls and OBJ/STL meshes (Bullet float64)",
                                  kKeys,
                                  sizeof(kKeys) / sizeof(kKeys[0]),
                                  nullptr,
                                  &create,
                                  nullptr};
  return &d;
}

}  // namespace haptic::plugins::bullet

HAPTIC_EXPORT_PLUGIN(haptic::plugins::bullet::descriptor)
