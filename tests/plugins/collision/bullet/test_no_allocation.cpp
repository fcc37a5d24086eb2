// After warm-up, query() performs no heap allocation, on every shape.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "alloc_counter.hpp"
#include "bullet_test_util.hpp"
#include "test_paths.hpp"

using namespace haptic;
using namespace haptic::test::bullet;

TEST_CASE("query allocates nothing after warm-up (all shapes, both mesh trees, point and sphere probe)", "[bullet]") {
  std::vector<SceneObject> objects(8);
  objects[0].shape = ShapeType::plane;
  objects[0].position_m = {0, -0.1, 0};
  objects[1].shape = ShapeType::box;
  objects[1].position_m = {0.06, 0, 0};
  objects[1].half_extents_m = {0.02, 0.02, 0.02};
  objects[2].shape = ShapeType::sphere;
  objects[2].position_m = {-0.06, 0, 0};
  objects[2].radius_m = 0.02;
  objects[3].shape = ShapeType::cylinder;
  objects[3].position_m = {0, 0, -0.08};
  objects[3].radius_m = 0.02;
  objects[4].shape = ShapeType::capsule;
  objects[4].position_m = {0, 0.06, 0};
  objects[4].radius_m = 0.01;
  objects[4].length_m = 0.03;
  objects[5].shape = ShapeType::convex_hull;
  objects[5].position_m = {0, -0.06, 0};
  for (int i = 0; i < 8; ++i)
    objects[5].points_m.emplace_back(i & 1 ? 0.02 : -0.02, i & 2 ? 0.01 : -0.01, i & 4 ? 0.02 : -0.02);
  objects[6].shape = ShapeType::mesh;
  objects[6].mesh_file = haptic::test::source_dir() / "scenes" / "meshes" / "torus.obj";
  objects[6].position_m = {0, 0, 0.08};
  objects[7].shape = ShapeType::cylinder;  // finite: with a probe radius, the rim torus
  objects[7].position_m = {0.0, 0.0, -0.08};
  objects[7].orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitX()));
  objects[7].radius_m = 0.015;
  objects[7].length_m = 0.03;
  for (const auto& [tree, probe] : {std::pair{"aabb", 0.0}, std::pair{"bullet", 0.0}, std::pair{"aabb", 0.002},
                                    std::pair{"bullet", 0.002}}) {
    INFO("mesh_tree " << tree << ", probe_radius " << probe);
    auto b = make(objects, {{"mesh_tree", tree}, {"probe_radius", probe}});
    // A path through and around every object.
    std::vector<Eigen::Vector3d> path;
    for (int i = 0; i < 4000; ++i) {
      const double s = i * 1e-3;
      path.emplace_back(0.08 * std::cos(2 * s), 0.08 * std::sin(3 * s), 0.08 * std::sin(s));
    }
    Contact c[3];
    std::size_t contacts = 0;
    for (const auto& h : path) b->query(h, c);  // warm-up
    b->reset();
    haptic::test::AllocationScope scope;
    for (const auto& h : path) contacts += b->query(h, c);
    b->set_material(1, Material{100.0, 0.0, 0.0});
    CHECK(scope.allocations() == 0);
    CHECK(contacts > 100);  // the path does touch things
  }
}
