# Each subfolder with a CMakeLists.txt is one concept's tests.
haptic_add_subdirectories()
