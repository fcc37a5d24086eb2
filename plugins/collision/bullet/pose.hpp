#pragma once
// The rigid pose of an object frame in the world, with the two maps the
// shapes need (points into the object frame, directions back out).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace haptic::plugins::bullet {

struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // object -> world
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();     // object origin, world

  Pose() = default;
  Pose(const Eigen::Quaterniond& q, const Eigen::Vector3d& p)
      : rotation(q.normalized().toRotationMatrix()), position_m(p) {}

  Eigen::Vector3d to_local(const Eigen::Vector3d& world) const noexcept {
    return rotation.transpose() * (world - position_m);
  }
  Eigen::Vector3d to_world(const Eigen::Vector3d& local) const noexcept {
    return rotation * local + position_m;
  }
  Eigen::Vector3d dir_to_world(const Eigen::Vector3d& local) const noexcept { return rotation * local; }
};

}  // namespace haptic::plugins::bullet
