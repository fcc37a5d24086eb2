// PathDetector: pressing/releasing paths of a quantized penetration.
#include <catch2/catch.hpp>

#include "common/path_detector.hpp"

using haptic::plugins::stabilizers::PathDetector;
using Event = PathDetector::Event;

namespace {
constexpr double q = 0.03e-3;
}

TEST_CASE("one count of hysteresis flips on the first count back", "[path_detector]") {
  PathDetector d(q);
  d.start(1 * q);
  CHECK(d.update(2 * q) == Event::none);
  CHECK(d.update(2 * q) == Event::none);  // repeated counts change nothing
  CHECK(d.update(3 * q) == Event::none);
  CHECK(d.extreme() == Approx(3 * q));
  CHECK(d.update(2 * q) == Event::release_start);
  CHECK(d.origin() == Approx(3 * q));
  CHECK_FALSE(d.pressing());
  CHECK(d.update(2 * q) == Event::none);
  CHECK(d.update(1 * q) == Event::none);
  CHECK(d.update(2 * q) == Event::press_start);
  CHECK(d.origin() == Approx(1 * q));
  CHECK(d.pressing());
}

TEST_CASE("two counts of hysteresis ignore one-count dither", "[path_detector]") {
  PathDetector d(2 * q);
  d.start(10 * q);
  int events = 0;
  for (int n = 0; n < 50; ++n) events += d.update((n % 2 ? 10 : 9) * q) != Event::none ? 1 : 0;
  CHECK(events == 0);
  CHECK(d.update(8 * q) == Event::release_start);
  CHECK(d.update(9 * q) == Event::none);
  CHECK(d.update(10 * q) == Event::press_start);
}

TEST_CASE("the seed's two-sample test would miss slow reversals; the detector does not", "[path_detector]") {
  // 6 mm/s: one count every 5 samples. A reversal is a count back after
  // four repeated samples, where |e(n-1)| - |e(n-2)| = 0, not < 0.
  PathDetector d(q);
  d.start(0.0);
  int presses = 0, releases = 0;
  const int counts[] = {1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 1, 1, 1};
  for (int c : counts) {
    const Event e = d.update(c * q);
    presses += e == Event::press_start ? 1 : 0;
    releases += e == Event::release_start ? 1 : 0;
  }
  CHECK(releases == 1);
  CHECK(presses == 1);
}
