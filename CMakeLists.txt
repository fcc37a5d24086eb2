cmake_minimum_required(VERSION 3.22)
project(HapticEngine VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HAPTIC_BUILD_TESTS "Build the tests" ON)
option(HAPTIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(HAPTIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer builds (docs/fuzzing.md): clang only; everything is instrumented
# for coverage and built with ASan + UBSan; only the fuzz targets are added.
option(HAPTIC_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(HAPTIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HAPTIC_FUZZ needs clang (libFuzzer): configure a separate build tree with "
                        "CXX=clang++ (Debian packages clang libclang-rt-14-dev libfuzzer-14-dev)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

# Layout of the build tree mirrors the install tree, so the CLI and embedding
# apps find plugins relative to the core library in both.
set(HAPTIC_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/haptic/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(HAPTIC_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${HAPTIC_PLUGIN_SUBDIR}")
# Installed plugins and core library find each other through RPATH.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

include(cmake/HapticPlugin.cmake)
include(cmake/PrecompiledHeaders.cmake)
# JSON_DIAGNOSTICS changes nlohmann-json's ABI: the engine and every user of
# it (and so the precompiled header) must agree.
set(HAPTIC_JSON_DEFINITIONS JSON_DIAGNOSTICS=1)
haptic_precompiled_header(NAME haptic_library_pch HEADER ${PROJECT_SOURCE_DIR}/cmake/pch/library_pch.hpp
  LIBRARIES Eigen3::Eigen nlohmann_json::nlohmann_json DEFINITIONS ${HAPTIC_JSON_DEFINITIONS})

add_subdirectory(engine)
add_subdirectory(plugins)

# The Python module (python/, docs/python.md). Built with the Debian
# interpreter by default: the `python3` first on a PATH may be a pyenv or
# conda one without numpy and pybind11. Not under the sanitizers or fuzzing:
# an instrumented extension cannot load into an uninstrumented interpreter.
option(HAPTIC_BUILD_PYTHON "Build the Python module (needs pybind11 and the Python headers)" ON)
set(HAPTIC_PYTHON_ENABLED OFF)
if(HAPTIC_BUILD_PYTHON AND NOT HAPTIC_SANITIZE AND NOT HAPTIC_FUZZ)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(HAPTIC_PYTHON_ENABLED ON)
    add_subdirectory(python)
  else()
    message(STATUS "haptic: Python module not built (needs Debian packages pybind11-dev python3-dev)")
  endif()
endif()

if(HAPTIC_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
elseif(HAPTIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY devices/ DESTINATION ${CMAKE_INSTALL_DATADIR}/haptic/devices)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/haptic/scenes)
