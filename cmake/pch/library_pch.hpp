// The third-party and standard headers most library and plugin sources
// include, precompiled once per build tree (cmake/PrecompiledHeaders.cmake).
// Only headers whose meaning is the same in every target: no haptic header,
// whose export macros differ between the engine and its clients.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
