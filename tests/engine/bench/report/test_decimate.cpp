// Decimating a series to the pixels drawn keeps what is drawn: each pixel
// column's extremes, a flat run's ends, a path's every new step.
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "haptic/bench/report/decimate.hpp"

using haptic::bench::decimate_path;
using haptic::bench::decimate_series;
using haptic::bench::PixelGrid;

TEST_CASE("a series keeps each pixel column's lowest and highest sample", "[plots]") {
  // 8 s at 1024 Hz of a 3 Hz sine and a spike, into 256 columns of 32 samples (exact in binary, so
  // that a column's samples are i / 32 here as in the grid).
  std::vector<double> t, y;
  for (int i = 0; i < 8192; ++i) {
    t.push_back(i / 1024.0);
    y.push_back(std::sin(2 * std::numbers::pi * 3 * t.back()) + (i == 4099 ? 4.0 : 0.0));
  }
  const PixelGrid grid{0, 8, 256, -1, 5, 100};
  const auto kept = decimate_series(t, y, grid);
  CHECK(kept.size() <= 2 * 256 + 1);
  CHECK(kept.size() > 256);  // the sine moves in every column
  for (std::size_t k = 1; k < kept.size(); ++k) CHECK(kept[k] > kept[k - 1]);
  CHECK(kept.front() == 0);
  CHECK(kept.back() == 8191);
  // Every column's extremes survive: the spike, and the sine's peaks.
  double highest = -1e9;
  for (const auto i : kept) highest = std::max(highest, y[i]);
  CHECK(highest == Approx(4.0 + std::sin(2 * std::numbers::pi * 3 * (4099 / 1024.0))));
  for (int column = 0; column < 256; ++column) {
    double lo = 1e9, hi = -1e9, kept_lo = 1e9, kept_hi = -1e9;
    for (int i = column * 32; i < (column + 1) * 32; ++i) {
      lo = std::min(lo, y[i]);
      hi = std::max(hi, y[i]);
    }
    for (const auto i : kept)
      if (static_cast<int>(i) / 32 == column) {
        kept_lo = std::min(kept_lo, y[i]);
        kept_hi = std::max(kept_hi, y[i]);
      }
    // Within the pixel the row grid puts them in (6 / 100 of the range).
    CHECK(kept_lo <= lo + 0.06);
    CHECK(kept_hi >= hi - 0.06);
  }
}

TEST_CASE("a flat series keeps its ends, and NaN samples are left out", "[plots]") {
  std::vector<double> t, y;
  for (int i = 0; i < 1000; ++i) {
    t.push_back(i);
    y.push_back(i < 10 ? NAN : 2.0);
  }
  const auto kept = decimate_series(t, y, {0, 999, 100, 0, 4, 50});
  REQUIRE(kept.size() == 2);
  CHECK(kept.front() == 10);
  CHECK(kept.back() == 999);
}

TEST_CASE("a path keeps a point per new step, not per sample of a dither", "[plots]") {
  // A force-penetration loop that dithers between two pixels for 5000 samples, then moves on.
  std::vector<double> e, f;
  for (int i = 0; i < 5000; ++i) {
    e.push_back(i % 2 ? 0.03 : 0.0);
    f.push_back(1.0);
  }
  for (int i = 0; i <= 100; ++i) {
    e.push_back(0.03 + i * 0.01);
    f.push_back(1.0 + i * 0.01);
  }
  e.push_back(NAN);  // a break (free space), then a last point
  f.push_back(NAN);
  e.push_back(0.5);
  f.push_back(0.5);
  const auto kept = decimate_path(e, f, {0, 1.03, 100, 0, 2, 100});
  CHECK(kept.size() < 110);
  CHECK(kept.front() == 0);
  CHECK(kept.back() == e.size() - 1);
  // The break is kept as a break: the point before it and the NaN itself.
  bool has_break = false;
  for (const auto i : kept) has_break = has_break || std::isnan(e[i]);
  CHECK(has_break);
}
