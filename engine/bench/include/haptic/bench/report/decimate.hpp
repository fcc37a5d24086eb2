#pragma once
// Decimating a series to the pixels a figure draws it in: a 10 s run at
// 1 kHz has 10 000 samples for a panel 400 pixels wide, and an SVG keeps
// every one. What is drawn stays the same: per pixel column the extremes,
// and along a path a point whenever it reaches another pixel.
#include <cstddef>
#include <span>
#include <vector>

namespace haptic::bench {

// The pixel grid a panel draws into: x over [x0, x1] in `columns`, y over
// [y0, y1] in `rows`.
struct PixelGrid {
  double x0 = 0, x1 = 1;
  int columns = 400;
  double y0 = 0, y1 = 1;
  int rows = 200;
};

// Indices of y(x) (x non-decreasing, NaN y skipped) to keep for a line: in
// each pixel column the lowest and the highest sample, in order, without
// the ones that fall on the pixel of the point before; a flat run over many
// columns keeps only its ends.
std::vector<std::size_t> decimate_series(std::span<const double> x, std::span<const double> y, const PixelGrid& grid);

// Indices of a path (x(i), y(i)) to keep: a point whenever the path steps
// to another pixel along a line not drawn yet, and its last point (NaN
// points break the path and are kept as breaks).
std::vector<std::size_t> decimate_path(std::span<const double> x, std::span<const double> y, const PixelGrid& grid);

// The finite range of `v` (lo = hi = 0 when none is finite).
std::pair<double, double> finite_range(std::span<const double> v);

}  // namespace haptic::bench
