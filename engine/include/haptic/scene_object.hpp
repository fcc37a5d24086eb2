#pragma once
// A rigid object of a scene: shape, pose and material, parameters in SI.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <boost/config.hpp>

#include "haptic/material.hpp"

namespace haptic {

enum class ShapeType { plane, box, sphere, cylinder, capsule, convex_hull, mesh };

// The shape's name in a scene file: "plane", "box", ..., "convex_hull", "mesh".
BOOST_SYMBOL_VISIBLE const char* shape_name(ShapeType shape);

struct SceneObject {
  std::string name;
  ShapeType shape = ShapeType::plane;
  // Pose of the object frame in the world.
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Material material;

  // Shape parameters, object frame. Only those of `shape` are meaningful.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();          // plane: outward normal
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();    // box
  double radius_m = 0.0;                                       // sphere, cylinder, capsule
  // cylinder, capsule: length along the object's y axis; infinity = unbounded cylinder
  double length_m = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector3d> points_m;                       // convex hull vertices
  std::filesystem::path mesh_file;                             // mesh: OBJ or STL, absolute
  double mesh_scale = 1.0;                                     // mesh: file units -> m
};

}  // namespace haptic
