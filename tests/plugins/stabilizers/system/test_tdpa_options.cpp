// tdpa's low-chatter options (docs/stabilizers.md, "tdpa") over operators of
// the paper's flat surface at 5 N/mm, through the whole engine and the
// benchmark's classifier: the felt vibration each form leaves, and whether
// the stable count holds.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "bench_run.hpp"

using namespace haptic;

namespace {

const nlohmann::json kSettings = {
    {"tdpa_window", {{"plugin", "tdpa"}, {"velocity", "window"}}},
    {"tdpa_reference", {{"plugin", "tdpa"}, {"controller", "reference"}}},
};

struct Population {
  double median_vibration_N = 0;
  int stable = 0;
};

Population over_operators(const std::string& label, double stiffness, int operators) {
  std::vector<double> vibration;
  Population p;
  for (int k = 0; k < operators; ++k) {
    const auto out = test::bench_run("paper/flat_surface.json", label, stiffness, k, kSettings);
    vibration.push_back(out.metrics.felt_vibration);
    p.stable += out.metrics.stable ? 1 : 0;
  }
  std::nth_element(vibration.begin(), vibration.begin() + operators / 2, vibration.end());
  p.median_vibration_N = vibration[static_cast<std::size_t>(operators / 2)];
  return p;
}

}  // namespace

TEST_CASE("tdpa's window velocity cuts the felt vibration at 5 N/mm over operators",
          "[system][tdpa][long]") {
  const int n = 8;
  const Population plain = over_operators("tdpa", 5000.0, n);
  const Population window = over_operators("tdpa_window", 5000.0, n);
  const Population reference = over_operators("tdpa_reference", 5000.0, n);
  INFO("median felt vibration: plain " << plain.median_vibration_N << " N, window " << window.median_vibration_N
                                       << " N, reference " << reference.median_vibration_N << " N; stable "
                                       << plain.stable << ", " << window.stable << ", " << reference.stable << " of "
                                       << n);
  // Measured 1.5 N -> 0.08 N: the one-count velocity steps were the buzz.
  CHECK(window.median_vibration_N < plain.median_vibration_N / 10.0);
  CHECK(window.stable >= plain.stable);
  // What the window form leaves is below one count of the 5 N/mm wall's own
  // force steps (0.15 N): docs/stabilizers.md shows it is the spring's.
  CHECK(window.median_vibration_N < 0.15);
  // Reference-energy following is reported, not asserted to help: measured,
  // the deficit outgrows the damping clamp and the buzz stays.
}
