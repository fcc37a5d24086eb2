haptic_add_test(NAME test_collision_bullet
  SOURCES test_primitives.cpp test_edges.cpp test_mesh_files.cpp test_mesh_topology.cpp test_no_allocation.cpp test_scenes.cpp test_sphere_probe.cpp test_separating_planes.cpp test_aabb_tree.cpp
  LIBRARIES haptic_collision_bullet_static
  PLUGINS ALL)
