# The stand-in libHD.so: the project's own code, no OpenHaptics needed.
set(_standin_sources standin_hd/standin_device.cpp standin_hd/standin_api.cpp
                     standin_hd/standin_hooks.cpp)
add_library(haptic_standin_hd SHARED ${_standin_sources})
target_include_directories(haptic_standin_hd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/standin_hd)
target_link_libraries(haptic_standin_hd PRIVATE pthread)
set_target_properties(haptic_standin_hd PROPERTIES OUTPUT_NAME HD
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/standin")

# The same without hdUpdateCalibration: the plugin must name the missing symbol.
add_library(haptic_standin_hd_broken SHARED ${_standin_sources})
target_compile_definitions(haptic_standin_hd_broken PRIVATE STANDIN_OMIT_UPDATE_CALIBRATION)
target_link_libraries(haptic_standin_hd_broken PRIVATE pthread)
set_target_properties(haptic_standin_hd_broken PROPERTIES OUTPUT_NAME HD
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/standin_broken")

# A libHD.so that needs a libPhantomIOLib42.so the loader cannot find (the
# library it links against is built elsewhere and not on any search path).
add_library(haptic_standin_phantomio SHARED standin_hd/standin_phantomio.cpp)
set_target_properties(haptic_standin_phantomio PROPERTIES OUTPUT_NAME PhantomIOLib42
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/standin_phantomio")
add_library(haptic_standin_hd_needs_io SHARED ${_standin_sources})
target_compile_definitions(haptic_standin_hd_needs_io PRIVATE STANDIN_NEEDS_PHANTOMIO)
target_link_libraries(haptic_standin_hd_needs_io PRIVATE pthread haptic_standin_phantomio)
set_target_properties(haptic_standin_hd_needs_io PROPERTIES OUTPUT_NAME HD SKIP_BUILD_RPATH ON
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/standin_needs_io")

haptic_add_test(NAME test_device_phantom
  SOURCES test_phantom_open.cpp test_phantom_servo.cpp test_phantom_faults.cpp
          test_phantom_library.cpp
  LIBRARIES haptic_device_phantom_static
  DEPENDS haptic_standin_hd haptic_standin_hd_broken haptic_standin_hd_needs_io)
target_include_directories(test_device_phantom PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/standin_hd)
target_compile_definitions(test_device_phantom PRIVATE
  HAPTIC_STANDIN_HD="$<TARGET_FILE:haptic_standin_hd>"
  HAPTIC_STANDIN_HD_BROKEN="$<TARGET_FILE:haptic_standin_hd_broken>"
  HAPTIC_STANDIN_HD_NEEDS_IO="$<TARGET_FILE:haptic_standin_hd_needs_io>")
