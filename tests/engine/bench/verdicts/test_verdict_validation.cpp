// The labelled validation set: every case is judged right by the classifier,
// and the device's energy bookkeeping agrees with the truth wherever it applies.
#include <catch2/catch.hpp>

#include "haptic/bench/verdicts/verdict_validation.hpp"
#include "test_paths.hpp"

using namespace haptic::bench;

TEST_CASE("verdict validation: every labelled case is judged right, and the energy criterion agrees",
          "[bench][validation]") {
  ValidationOptions o;
  o.scenes_dir = haptic::test::source_dir() / "scenes";
  o.jobs = 2;
  const auto cases = validate_classifier(haptic::test::registry(), o);
  INFO(confusion_table(cases));
  std::size_t colgate = 0, unstable = 0, energy = 0;
  for (const auto& c : cases) {
    INFO(c.group << ": " << c.name << ": " << to_string(c.verdict) << " (" << c.reason << ")");
    CHECK(c.correct());
    colgate += c.group.rfind("colgate", 0) == 0;
    unstable += !c.truth_stable;
    if (c.energy_unstable) {
      ++energy;
      CHECK(*c.energy_unstable == !c.truth_stable);
    }
  }
  // The set is what docs/metrics.md says: 6 (b, T, q, delay) x 2 factors x 4 impacts x 2 lengths.
  CHECK(colgate == 96);
  CHECK(unstable >= 48);
  CHECK(energy >= 97);
}

TEST_CASE("verdict validation: the energy criterion reads the device's bookkeeping", "[bench][validation]") {
  // A contact that gives the handle back more kinetic energy than it took is
  // active; less is dissipative.
  ContactTrace tr;
  tr.period_s = 1e-3;
  for (int i = 0; i < 3000; ++i) {
    const double t = i * 1e-3;
    const bool touching = (i / 50) % 2 == 1;  // 50 ms in flight, 50 ms in contact
    tr.push_back(t, touching ? 1e-4 : -1e-4, touching ? 0.1 : 0.0, touching, false, 0);
    tr.dissipated_energy_J.push_back(1e-4 * t);
    tr.kinetic_energy_J.push_back(0.0);
  }
  const auto ke = [&](double in, double out) {
    for (std::size_t i = 1; i + 1 < tr.size(); ++i) {
      if (tr.touching[i] > 0.5 && tr.touching[i - 1] < 0.5) tr.kinetic_energy_J[i - 1] = in;
      if (tr.touching[i] < 0.5 && tr.touching[i - 1] > 0.5) tr.kinetic_energy_J[i] = out;
    }
    return energy_criterion(tr, 0.0, 2.999, 1000.0, 0.075, 0.5, 0.1e-3);
  };
  const auto active = ke(1e-4, 1.1e-4), passive = ke(1e-4, 0.8e-4);
  CHECK(active.unstable);
  CHECK(active.contact_energy_gain == Approx(1.1));
  CHECK(active.bounces >= 10);
  CHECK_FALSE(passive.unstable);
  CHECK(passive.contact_energy_gain == Approx(0.8));
}
