# The core: core/ (the tick: engine, rig, safety, friction, channel,
# recorder), drive/ (the simulator: the one loop over a rig), plugins/ (the
# registry), schema/ (key tables, units, messages) and scene/ (scene files
# to a Scene, and a Scene to a rig).
add_library(haptic_engine SHARED
  src/core/errors.cpp
  src/core/interfaces.cpp
  src/core/safety.cpp
  src/core/recorder.cpp
  src/core/engine.cpp
  src/core/rig.cpp
  src/core/surface_friction.cpp
  src/core/servo_channel.cpp
  src/drive/realtime_clock.cpp
  src/drive/simulator.cpp
  src/plugins/registry.cpp
  src/plugins/device_profile.cpp
  src/schema/hints.cpp
  src/schema/units.cpp
  src/schema/config.cpp
  src/scene/document.cpp
  src/scene/profiles.cpp
  src/scene/overrides.cpp
  src/scene/objects.cpp
  src/scene/scene_loader.cpp
  src/scene/scene_builder.cpp
  src/scene/override_keys.cpp
  src/scene/resolved_plugins.cpp
  src/scene/plausibility.cpp
)
add_library(haptic::engine ALIAS haptic_engine)
haptic_use_precompiled_header(TARGET haptic_engine FROM haptic_library_pch)
# Unity builds (.ci/run's sanitizer tree): these define file-local names that
# another file of the library defines too (kInf, check, kAny, trim).
set_source_files_properties(src/scene/objects.cpp src/schema/units.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(haptic_engine PROPERTIES OUTPUT_NAME haptic_engine EXPORT_NAME engine
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(haptic_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(haptic_engine PUBLIC ${HAPTIC_JSON_DEFINITIONS})
# Installed profiles, relative to the library: "../share/haptic" for lib/,
# "../../share/haptic" for a Debian multiarch lib/x86_64-linux-gnu.
file(RELATIVE_PATH HAPTIC_DATA_RELATIVE_TO_LIB "${CMAKE_INSTALL_FULL_LIBDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/haptic")
target_compile_definitions(haptic_engine PRIVATE
  HAPTIC_SOURCE_DEVICES_DIR="${PROJECT_SOURCE_DIR}/devices"
  HAPTIC_PLUGIN_SUBDIR="haptic/plugins"
  HAPTIC_DATA_RELATIVE_TO_LIB="${HAPTIC_DATA_RELATIVE_TO_LIB}")
target_link_libraries(haptic_engine
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers
  PRIVATE Boost::filesystem ${CMAKE_DL_LIBS} pthread)

add_subdirectory(support)
add_subdirectory(bench)
add_subdirectory(view)
add_subdirectory(cli)

install(TARGETS haptic_engine EXPORT HapticEngineTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/haptic DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT HapticEngineTargets NAMESPACE haptic:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/HapticEngine)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/HapticEngineConfig.cmake.in
  ${PROJECT_BINARY_DIR}/HapticEngineConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/HapticEngine)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/HapticEngineConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/HapticEngineConfig.cmake ${PROJECT_BINARY_DIR}/HapticEngineConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/HapticEngine)
