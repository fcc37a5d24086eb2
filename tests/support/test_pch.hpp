// The headers nearly every test includes, precompiled once for every test
// executable (tests/CMakeLists.txt, cmake/PrecompiledHeaders.cmake). A test
// still includes what it uses; this only makes that cheap.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "haptic/errors.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/simulator.hpp"
#include "test_paths.hpp"
