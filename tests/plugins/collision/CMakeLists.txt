haptic_add_subdirectories()
