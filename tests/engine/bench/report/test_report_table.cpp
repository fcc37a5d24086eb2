// The bench table folded one run at a time against its formulas: each
// column the median of the runs' values in the table's unit, the stable
// share with its Wilson interval, the first 12 failing operator samples.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>
#include <vector>

#include "haptic/bench/report/report_table.hpp"
#include "haptic/bench/report/table.hpp"
#include "haptic/bench/statistics.hpp"

using namespace haptic::bench;
using nlohmann::json;

namespace {

json record(int i) {
  json r = {{"scene", "s"}, {"stabilizer", "sfa"}, {"desired_stiffness", 5000.0},
            {"desired_stiffness_from_scene", false}, {"operator_sample", i}, {"seed", 3},
            {"stable", i % 3 != 1}, {"instability", i % 3 != 1 ? "none" : "bouncing"}, {"flags", json::array()},
            {"displayed_stiffness", 4000.0 + std::fmod(i * 113.0, 997.0)},
            {"first_touch_rate_hardness", 5000.0 - i},
            {"peak_force", 1.0 + 0.25 * (i % 4)},
            {"energy_generated", i % 6 == 0 ? json() : json(1e-4 * i)},
            {"oscillation_peak_to_peak", 1e-5 * (i % 10)},
            {"felt_vibration", 0.002 * i},
            {"settling_time", i % 2 ? json() : json(0.1 * i)},
            {"boundary_shift", -1e-4 * i},
            {"exit_force_jump", 0.5},
            {"cycles_to_converge", i % 5}};
  return r;
}

// The cells of the table's data row (columns are 2 or more spaces apart).
std::vector<std::string> data_row(const std::string& table) {
  std::istringstream in(table);
  std::string line;
  for (int k = 0; k < 4 && std::getline(in, line); ++k) {}  // scene, header, rule, row
  std::vector<std::string> out;
  const std::regex gap("\\s{2,}");
  for (std::sregex_token_iterator it(line.begin(), line.end(), gap, -1), end; it != end; ++it) out.push_back(*it);
  return out;
}

double median_of(int n, const char* key, double scale) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    const json r = record(i);
    v.push_back(r[key].is_number() ? r[key].get<double>() * scale : NAN);
  }
  return median(v);
}

}  // namespace

TEST_CASE("report table: folded run by run, every column is its formula over every run", "[bench][stream]") {
  constexpr int n = 40;
  ReportTable table;
  for (int i = 0; i < n; ++i) table.add(record(i));
  const std::string text = table.render();
  const auto row = data_row(text);
  REQUIRE(row.size() == 13);
  CHECK(row[0] == "5.00");
  CHECK(row[1] == "sfa");
  int ok = 0;
  for (int i = 0; i < n; ++i) ok += i % 3 != 1;
  const auto ci = wilson_interval(static_cast<std::size_t>(ok), n);
  char stable[64];
  std::snprintf(stable, sizeof stable, "%d/%d %.0f%% [%.0f-%.0f]", ok, n, 100.0 * ok / n, 100 * ci.first,
                100 * ci.second);
  CHECK(row[2] == stable);
  CHECK(row[3] == fixed(median_of(n, "displayed_stiffness", 1e-3), 2));
  CHECK(row[4] == fixed(median_of(n, "first_touch_rate_hardness", 1e-3), 2));
  CHECK(row[5] == fixed(median_of(n, "peak_force", 1), 2));
  CHECK(row[6] == fixed(median_of(n, "energy_generated", 1e3), 2));
  CHECK(row[7] == fixed(median_of(n, "oscillation_peak_to_peak", 1e3), 3));
  CHECK(row[8] == fixed(median_of(n, "felt_vibration", 1), 3));
  // Settle: half the runs never settled (inf), the upper middle of 40 is one of them.
  CHECK(row[9] == "never");
  CHECK(row[10] == fixed(median_of(n, "boundary_shift", 1e3), 2));
  CHECK(row[11] == "0.50");
  CHECK(row[12] == fixed(median_of(n, "cycles_to_converge", 1), 0));
  // 13 of the 40 are unstable: the first 12 listed, then "...".
  CHECK(text.find("sfa at 5.00 N/mm: operator samples 1, 4, 7, 10, 13, 16, 19, 22, 25, 28, 31, 34, ...\n") !=
        std::string::npos);
}

TEST_CASE("report table: one run says yes or NO, and an error is listed under its table", "[bench][stream]") {
  ReportTable one;
  one.add(record(1));
  CHECK(data_row(one.render())[2] == "NO bouncing");
  ReportTable failed;
  json error = {{"scene", "s"}, {"stabilizer", "tdpa"}, {"desired_stiffness", 1000.0},
                {"desired_stiffness_from_scene", false}, {"operator_sample", 0}, {"seed", 3}, {"error", "no plugin"}};
  failed.add(error);
  const std::string text = failed.render();
  CHECK(data_row(text)[2] == "error");
  CHECK(text.find("  error: tdpa: no plugin\n") != std::string::npos);
}
