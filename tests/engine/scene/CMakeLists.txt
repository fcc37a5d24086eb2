# Mirrors engine/src/scene: scene files to a Scene (document, profiles,
# overrides, objects), and a Scene to a rig.
haptic_add_test(NAME test_engine_scene SOURCES test_scene_loader.cpp PLUGINS ALL)
