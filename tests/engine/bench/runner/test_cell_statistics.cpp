// The cells folded one run at a time against their batch formulas: counts,
// the stable fraction and its Wilson interval, the failing runs in run
// order, and exact medians and quartiles of every run's value.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "haptic/bench/runner/cell_statistics.hpp"
#include "haptic/bench/statistics.hpp"

using namespace haptic::bench;
using nlohmann::json;

namespace {

// Run i of two interleaved cells ("a" at 1 N/mm, "b" at 3 N/mm): every 7th
// unstable, every 11th an error, every 5th without a displayed stiffness.
json record(int i) {
  const bool a = i % 2 == 0;
  json r = {{"scene", "s"}, {"stabilizer", a ? "a" : "b"}, {"desired_stiffness", a ? 1000.0 : 3000.0},
            {"desired_stiffness_from_scene", false}, {"operator_sample", i / 2}, {"seed", 7}};
  if (i % 11 == 10) {
    r["error"] = "cannot build";
    return r;
  }
  const bool stable = i % 7 != 3;
  r["stable"] = stable;
  r["instability"] = stable ? "none" : (i % 3 ? "bouncing" : "growing");
  // Values with ties and no order in i: the median must sort them.
  r["displayed_stiffness"] = i % 5 == 4 ? json() : json(900.0 + std::fmod(i * 37.0, 23.0) * 10.0);
  r["rate_hardness"] = 1e4 / (1 + i % 9);
  r["felt_vibration"] = 0.01 * (i % 4);
  r["energy_generated"] = -1e-3 * std::sin(i);
  return r;
}

}  // namespace

TEST_CASE("cell statistics: folded run by run, each cell equals its batch formulas", "[bench][stream]") {
  constexpr int n = 301;
  CellStatistics folded;
  for (int i = 0; i < n; ++i) folded.add(record(i));
  const json cells = folded.to_json();
  REQUIRE(cells.size() == 2);
  for (int c = 0; c < 2; ++c) {
    const json& cell = cells[c];
    INFO(cell.dump());
    std::size_t runs = 0, stable = 0, errors = 0;
    std::vector<double> kd, hr, vib, energy;
    json failing = json::array();
    for (int i = c; i < n; i += 2) {
      const json r = record(i);
      if (r.contains("error")) {
        ++errors;
        continue;
      }
      ++runs;
      stable += r["stable"].get<bool>();
      if (!r["stable"].get<bool>())
        failing.push_back({{"operator_sample", i / 2}, {"seed", 7}, {"instability", r["instability"]}});
      kd.push_back(r["displayed_stiffness"].is_null() ? NAN : r["displayed_stiffness"].get<double>());
      hr.push_back(r["rate_hardness"].get<double>());
      vib.push_back(r["felt_vibration"].get<double>());
      energy.push_back(r["energy_generated"].get<double>());
    }
    CHECK(cell["stabilizer"] == (c == 0 ? "a" : "b"));
    CHECK(cell["operators"] == runs);
    CHECK(cell["errors"] == errors);
    CHECK(cell["stable_fraction"].get<double>() == static_cast<double>(stable) / static_cast<double>(runs));
    const auto ci = wilson_interval(stable, runs);
    CHECK(cell["stable_fraction_ci95"] == json{ci.first, ci.second});
    CHECK(cell["failing"] == failing);
    // Exact: the same values sorted and interpolated, not a running estimate.
    CHECK(cell["displayed_stiffness"] == median_iqr(kd));
    CHECK(cell["rate_hardness"] == median_iqr(hr));
    CHECK(cell["felt_vibration"] == median_iqr(vib));
    CHECK(cell["energy_generated"] == median_iqr(energy));
    std::vector<double> sorted = hr;
    std::sort(sorted.begin(), sorted.end());
    CHECK(cell["rate_hardness"]["median"].get<double>() == interpolated_quantile(sorted, 0.5));
  }
  // The two cells' runs and errors add up to every run.
  CHECK(cells[0]["operators"].get<int>() + cells[0]["errors"].get<int>() + cells[1]["operators"].get<int>() +
            cells[1]["errors"].get<int>() ==
        n);
}

TEST_CASE("cell statistics: a cell of errors only has no fraction and null medians", "[bench][stream]") {
  CellStatistics folded;
  folded.add(record(10));
  const json cell = folded.to_json().at(0);
  CHECK(cell["operators"] == 0);
  CHECK(cell["errors"] == 1);
  CHECK(cell["stable_fraction"].is_null());
  CHECK(cell["stable_fraction_ci95"] == json{0.0, 1.0});
  CHECK(cell["displayed_stiffness"]["median"].is_null());
}
