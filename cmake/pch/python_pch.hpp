// The headers of the Python module's binding files, precompiled once for its
// one target (cmake/PrecompiledHeaders.cmake): pybind11 alone took about 10 s
// of CPU per binding file at -O3, most of the smallest files' compile time.
#pragma once

// Python.h (through pybind11) first: it sets feature macros the standard
// headers read.
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
