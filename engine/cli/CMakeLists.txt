# The `haptic` command: one file per subcommand, thin over the libraries.
file(GLOB HAPTIC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(haptic ${HAPTIC_CLI_SOURCES})
# An executable (-fPIE): its own precompiled header.
haptic_use_precompiled_header(TARGET haptic HEADER ${PROJECT_SOURCE_DIR}/cmake/pch/library_pch.hpp)
target_link_libraries(haptic PRIVATE haptic::engine haptic::bench haptic::view haptic_allocation_counter CLI11::CLI11)
set_target_properties(haptic PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS haptic RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
