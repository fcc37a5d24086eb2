// System tests of the stabilizer plugins (issue 4): each one loaded by name
// into the whole engine (simulated Phantom Premium 1.5 profile, bullet
// collision, servo loop, recorder) with a lightly held hand, and judged by
// the benchmark's stability classifier (docs/metrics.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "haptic/scene_builder.hpp"
#include "haptic/bench/verdicts/stability.hpp"
#include "haptic/engine.hpp"
#include "haptic/recorder.hpp"
#include "haptic/scene.hpp"
#include "haptic/simulator.hpp"
#include "test_paths.hpp"

using namespace haptic;
using namespace haptic::bench;

namespace {

struct Trace {
  std::vector<double> t, y, e, contact, f, segment, energy;
  std::vector<double> true_e;  // penetration of the true (unquantized) handle position, m
  std::vector<double> offset, kd_signal;
  std::vector<double> vibration;  // felt vibration: the band-passed applied force, N
  std::vector<int> script_segment;
  double q = 0.0;
  double first_contact = INFINITY;
  std::size_t first_index = 0;
};

Trace run_fixture(const std::string& fixture, std::vector<std::string> overrides) {
  const auto file = test::source_dir() / "tests/fixtures/scenes/stabilizers" / fixture;
  const Scene scene = load_scene(file, overrides);
  auto engine = build_engine(scene, test::registry());
  const std::size_t ticks = static_cast<std::size_t>(scene.duration_s * engine->device().info().rate_hz) + 16;
  Simulator sim(*engine);
  const Recorder& rec = sim.record(ticks);
  RunOptions options;
  options.duration_s = scene.duration_s;
  const RunReport report = sim.run(options);
  INFO("stop reason: " << report.stop_reason);
  REQUIRE(report.stop_reason.empty());
  Trace tr;
  tr.q = engine->device().info().encoder_resolution_m;
  tr.t = rec.series("time_s");
  tr.y = rec.series("y_m");
  tr.e = rec.series("penetration_m");
  tr.contact = rec.series("contact");
  tr.f = rec.series("fy_cmd_N");
  tr.segment = rec.series("device.hand_segment");
  // The classifier sees the hold after the press (segment 2 after 1) as the press.
  for (double s : tr.segment) tr.script_segment.push_back(static_cast<int>(s) == 2 ? 1 : static_cast<int>(s));
  {
    ContactTrace applied;
    applied.period_s = 1.0 / engine->device().info().rate_hz;
    applied.time_s = tr.t;
    applied.force_x_N = rec.series("fx_N");
    applied.force_y_N = rec.series("fy_N");
    applied.force_z_N = rec.series("fz_N");
    applied.force_N = applied.force_y_N;
    tr.vibration = band_force(applied);
  }
  tr.energy = rec.series("device.energy_actuator_J");
  tr.true_e = rec.series("device.true_y_m");
  for (double& v : tr.true_e) v = -v;  // every fixture's floor is the plane y = 0
  const auto& columns = rec.columns();
  const auto has = [&](const std::string& c) { return std::find(columns.begin(), columns.end(), c) != columns.end(); };
  if (has("stabilizer.offset_N")) tr.offset = rec.series("stabilizer.offset_N");
  if (has("stabilizer.displayed_stiffness_N_per_m")) tr.kd_signal = rec.series("stabilizer.displayed_stiffness_N_per_m");
  tr.first_contact = first_contact_time(tr.t, tr.contact);
  tr.first_index = static_cast<std::size_t>(std::find_if(tr.contact.begin(), tr.contact.end(),
                                                         [](double c) { return c >= 0.5; }) -
                                            tr.contact.begin());
  return tr;
}

// Touching = the collision reports a contact or the stabilizer pushes
// (extended SFA keeps pushing between the original and the shifted
// boundary, where no contact is reported), as bench::ContactTrace defines it.
StabilityResult hold_stability(const Trace& tr) {
  StabilityOptions o;
  o.encoder_step_m = tr.q;
  std::vector<double> touching(tr.t.size());
  for (std::size_t i = 0; i < touching.size(); ++i)
    touching[i] = tr.contact[i] >= 0.5 || std::abs(tr.f[i]) > 0.0 ? 1.0 : 0.0;
  return classify_stability({tr.t, tr.y, touching, tr.vibration, tr.script_segment}, tr.first_contact, tr.t.back(), o);
}

// Rate-hardness (seed eq. 6, Lawrence et al.): least-squares slope of the
// commanded normal force over the penetration on the first pressing path
// after first contact: from the first contact sample until the penetration
// first falls one encoder count below its running maximum, at most 30 ms.
double rate_hardness(const Trace& tr, double window_s = 0.03) {
  double se = 0, sf = 0, see = 0, sef = 0, deepest = -INFINITY;
  int n = 0;
  for (std::size_t i = tr.first_index; i < tr.t.size() && tr.t[i] <= tr.first_contact + window_s; ++i) {
    if (tr.e[i] < deepest - 0.5 * tr.q) break;
    deepest = std::max(deepest, tr.e[i]);
    se += tr.e[i], sf += tr.f[i], see += tr.e[i] * tr.e[i], sef += tr.e[i] * tr.f[i];
    ++n;
  }
  return (n * sef - se * sf) / (n * see - se * se);
}

struct Cycle {
  double kd;        // displayed stiffness f/e at the deepest sample, N/m
  double offset;    // SFA offset at that sample, N
  double energy;    // actuator energy over the cycle, J (> 0: the VE gave energy)
};

// Per in-contact hand cycle (script segment `segment`, period `period_s`):
// the secant stiffness at the deepest point from the original boundary.
std::vector<Cycle> cycles(const Trace& tr, int segment, double period_s) {
  std::vector<Cycle> out;
  std::size_t start = 0;
  while (start < tr.t.size() && tr.segment[start] != segment) ++start;
  if (start == tr.t.size()) return out;
  const double t0 = tr.t[start];
  for (int k = 0;; ++k) {
    std::size_t best = tr.t.size(), last = start;
    for (std::size_t i = start; i < tr.t.size() && tr.t[i] < t0 + (k + 1) * period_s; ++i) {
      last = i;
      if (tr.t[i] < t0 + k * period_s) continue;
      if (best == tr.t.size() || tr.e[i] > tr.e[best]) best = i;
    }
    if (best == tr.t.size() || tr.t[last] < t0 + (k + 1) * period_s - 2e-3 || tr.segment[best] != segment) break;
    std::size_t first = best;
    while (first > 0 && tr.t[first] >= t0 + k * period_s) --first;
    out.push_back({tr.f[best] / tr.e[best], tr.offset.empty() ? 0.0 : tr.offset[best],
                   tr.energy[last] - tr.energy[first]});
  }
  return out;
}

std::string wall(const char* stiffness) { return std::string("objects.0.material.stiffness=") + stiffness; }

}  // namespace

TEST_CASE("at 5 N/mm the plain spring buzzes under a light grasp", "[system][stabilizers]") {
  const auto r = hold_stability(run_fixture("hand_wall.json", {"stabilizer.plugin=none", wall("5 N/mm")}));
  INFO(r.reason);
  CHECK_FALSE(r.stable());
  // ... and is stable at 1 N/mm = k_p, the seed's Fig. 5a.
  const auto soft = hold_stability(run_fixture("hand_wall.json", {"stabilizer.plugin=none", wall("0.8 N/mm")}));
  INFO(soft.reason);
  CHECK(soft.stable());
}

TEST_CASE("at 5 N/mm sfa, extended_sfa and virtual_coupling are stable; tdpa holds the handle but buzzes",
          "[system][stabilizers]") {
  for (const char* plugin : {"sfa", "extended_sfa", "virtual_coupling"}) {
    const auto r =
        hold_stability(run_fixture("hand_wall.json", {std::string("stabilizer.plugin=") + plugin, wall("5 N/mm")}));
    INFO(plugin << ": " << r.reason);
    CHECK(r.stable());
  }
  // The passivity controller's damping times a one-count velocity: the
  // handle stays within a few counts while the force buzzes (measured
  // 1.6 N rms in the 20-500 Hz band).
  const auto tdpa = hold_stability(run_fixture("hand_wall.json", {"stabilizer.plugin=tdpa", wall("5 N/mm")}));
  INFO("tdpa: " << tdpa.reason);
  CHECK(tdpa.kind == Instability::force_chatter);
  CHECK(tdpa.peak_to_peak_counts <= 4.0);
  CHECK(tdpa.felt_vibration_N > 0.5);
}

TEST_CASE("rate-hardness: extended_sfa's is k_de, sfa's is k_v", "[system][stabilizers]") {
  const auto ext = run_fixture("hand_wall.json", {"stabilizer.plugin=extended_sfa", wall("5 N/mm")});
  CHECK(rate_hardness(ext) == Approx(5000.0).epsilon(0.05));
  const auto sfa = run_fixture("hand_wall.json", {"stabilizer.plugin=sfa", wall("5 N/mm")});
  CHECK(rate_hardness(sfa) == Approx(800.0).epsilon(0.05));  // k_v = 0.8 k_p of the profile
}

namespace {

// One in-contact force cycle of the hand (a force_cycles segment): from the
// commanded force rising above `mid` + `band` to its falling below `mid` -
// `band`, with the penetration, force and offset at the deepest sample.
struct ForceCycle {
  double e_m, f_N, offset_N;
  double true_e_m;    // the true penetration at that sample
  double energy_J;    // actuator work over the cycle (> 0: the VE gave energy)
  bool contact_kept;  // the collision reported contact on every sample
};

std::vector<ForceCycle> force_cycles(const Trace& tr, int segment, double mid_N, double band_N) {
  std::vector<ForceCycle> out;
  bool above = false, kept = true;
  std::size_t deepest = 0, begin = 0;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    if (tr.segment[i] != segment) continue;
    kept = kept && tr.contact[i] >= 0.5;
    if (!above && tr.f[i] > mid_N + band_N) {
      above = true;
      deepest = i;
    }
    if (above && tr.e[i] > tr.e[deepest]) deepest = i;
    if (above && tr.f[i] < mid_N - band_N) {
      above = false;
      out.push_back({tr.e[deepest], tr.f[deepest], tr.offset.empty() ? 0.0 : tr.offset[deepest],
                     tr.true_e[deepest], tr.energy[i] - tr.energy[begin], kept});
      kept = true;
      begin = i;
    }
    if (begin == 0) begin = i;
  }
  return out;
}

// The displayed stiffness f/e at the deepest point equals k_de to within one
// encoder count of penetration: e is quantized, so at 10 N/mm and 1.2 N
// (e = 0.12 mm = 4 counts) k_d itself can only be read to about 25 %.
bool on_desired_line(const ForceCycle& c, double k_de, double q) {
  return std::abs(c.e_m - c.f_N / k_de) <= q * (1.0 + 1e-6);
}

// First cycle (1-based) from which every later cycle is on the k_de line,
// or 0 if the last one is not.
std::size_t converged_from(const std::vector<ForceCycle>& cs, double k_de, double q) {
  std::size_t from = 0;
  for (std::size_t k = cs.size(); k-- > 0;) {
    if (!on_desired_line(cs[k], k_de, q)) break;
    from = k + 1;
  }
  return from;
}

}  // namespace

TEST_CASE("sfa at 10 N/mm is stable and its displayed stiffness converges to 10 N/mm over in-contact cycles",
          "[system][stabilizers]") {
  // The hand pushes harder (1.2 N) and relaxes (1.16 N) without leaving the
  // wall (tests/fixtures/scenes/stabilizers/hand_force_cycles.json). Each
  // pressing path moves the offset toward k_de: by one sample's alpha (the
  // literal rule) or over the whole path (every_sample), so every_sample
  // converges in fewer cycles. Measured: every_sample from cycle 23,
  // first_sample from cycle 40 (docs/stabilizers.md, "Convergence").
  const double k_de = 10000.0;
  std::size_t converged[2] = {0, 0};
  int index = 0;
  for (const char* mode : {"every_sample", "first_sample"}) {
    const auto tr = run_fixture("hand_force_cycles.json",
                                {"stabilizer.plugin=sfa", std::string("stabilizer.offset_update=") + mode});
    const auto r = hold_stability(tr);
    INFO(mode << ": " << r.reason);
    CHECK(r.stable());
    // Half a force count of the k_v line around the middle of 1.16-1.2 N.
    const auto cs = force_cycles(tr, 3, 1.18, 0.5 * 800.0 * tr.q);
    REQUIRE(cs.size() >= 60);
    // It starts on SFA's soft line, far below k_de ...
    CHECK(cs.front().f_N / cs.front().e_m < 0.2 * k_de);
    // ... never leaves the wall while the offset grows ...
    std::size_t off_wall = 0;
    for (std::size_t i = 0; i < tr.t.size(); ++i) off_wall += tr.segment[i] == 3 && tr.contact[i] < 0.5;
    CHECK(off_wall == 0);
    // ... and ends on the k_de line and stays there.
    converged[index] = converged_from(cs, k_de, tr.q);
    INFO("converged from cycle " << converged[index] << " of " << cs.size() << "; last k_d "
                                 << cs.back().f_N / cs.back().e_m << " N/m");
    CHECK(converged[index] >= 2);
    CHECK(converged[index] <= (index == 0 ? 30u : 60u));
    CHECK(converged[index] + 10 <= cs.size());  // and stays for 10 cycles or more
    // What the hand feels over the last 10 cycles, from the true (not
    // quantized) handle position: the secant stiffness is k_de within 5 %.
    double f_sum = 0.0, e_sum = 0.0;
    for (std::size_t k = cs.size() - 10; k < cs.size(); ++k) f_sum += cs[k].f_N, e_sum += cs[k].true_e_m;
    CHECK(f_sum / e_sum == Approx(k_de).epsilon(0.05));
    ++index;
  }
  CHECK(converged[0] < converged[1]);  // the whole-path reading converges sooner
}

TEST_CASE("measure", "[.measure]") {
  for (const char* plugin : {"none", "damping", "sfa", "extended_sfa", "virtual_coupling", "tdpa", "energy_bounding"}) {
    for (const char* k : {"1 N/mm", "5 N/mm", "10 N/mm"}) {
      std::vector<std::string> o = {std::string("stabilizer.plugin=") + plugin, wall(k)};
      if (const char* extra = std::getenv("SET")) o.push_back(extra);
      const auto tr = run_fixture("hand_wall.json", o);
      const auto r = hold_stability(tr);
      std::cout << plugin << " @ " << k << ": " << to_string(r.kind) << " p2p " << r.peak_to_peak_counts
                << " counts, growth " << r.growth << ", H_R " << rate_hardness(tr) / 1000 << " N/mm ("
                << r.reason << ")\n";
    }
  }
  for (const char* mode : {"first_sample", "every_sample"}) {
    for (const char* plugin : {"sfa", "extended_sfa"}) {
      const auto tr = run_fixture("hand_cycles.json", {std::string("stabilizer.plugin=") + plugin,
                                                       std::string("stabilizer.offset_update=") + mode});
      const auto r = hold_stability(tr);
      std::cout << plugin << " " << mode << " @ 10 N/mm cycles: " << to_string(r.kind) << " (" << r.reason
                << ")\n";
      for (const auto& c : cycles(tr, 3, 1.0))
        std::cout << "  k_d " << c.kd / 1000 << " N/mm, offset " << c.offset << " N, energy " << c.energy * 1e3
                  << " mJ\n";
    }
  }
}

// Cycles until the displayed stiffness is within 10 % of k_de, for the two
// readings of SFA's offset rule (the figures of the report).
TEST_CASE("measure convergence", "[.measure]") {
  const int count = std::getenv("CYCLES") ? std::atoi(std::getenv("CYCLES")) : 100;
  for (const char* plugin : {"sfa", "extended_sfa"})
  for (const char* mode : {"every_sample", "first_sample"}) {
    const auto tr = run_fixture("hand_cycles.json",
                                {std::string("stabilizer.plugin=") + plugin, std::string("stabilizer.offset_update=") + mode,
                                 "operator.script.3.count=" + std::to_string(count),
                                 "operator.script.3.frequency=2 Hz",
                                 "duration=" + std::to_string(count / 2 + 3) + " s"});
    const auto cs = cycles(tr, 3, 0.5);
    int converged = -1;
    for (std::size_t k = 0; k < cs.size(); ++k)
      if (converged < 0 && std::abs(cs[k].kd - 10000.0) < 1000.0) converged = static_cast<int>(k + 1);
    double energy = 0;
    for (const auto& c : cs) energy += c.energy;
    std::cout << plugin << " " << mode << ": " << cs.size() << " cycles, k_d first " << cs.front().kd / 1000 << " last "
              << cs.back().kd / 1000 << " N/mm, offset growth per cycle (first 5) "
              << (cs.size() > 5 ? (cs[5].offset - cs[0].offset) / 5 : 0.0) << " N, final offset "
              << cs.back().offset << " N, cycles to 10 %: " << converged << ", mean actuator energy per cycle "
              << energy / cs.size() * 1e3 << " mJ, verdict " << to_string(hold_stability(tr).kind) << "\n";
    for (std::size_t k = 0; k < cs.size(); k += std::max<std::size_t>(1, cs.size() / 10))
      std::cout << "   cycle " << k + 1 << ": k_d " << cs[k].kd / 1000 << " N/mm, offset " << cs[k].offset << " N\n";
  }
}

TEST_CASE("debug trace", "[.debug]") {
  const char* plugin = std::getenv("PLUGIN") ? std::getenv("PLUGIN") : "none";
  const char* k = std::getenv("K") ? std::getenv("K") : "5 N/mm";
  const char* fixture = std::getenv("FIXTURE") ? std::getenv("FIXTURE") : "hand_wall.json";
  std::vector<std::string> overrides = {std::string("stabilizer.plugin=") + plugin, wall(k)};
  if (const char* extra = std::getenv("SET")) overrides.push_back(extra);
  const auto tr = run_fixture(fixture, overrides);
  const int step = std::getenv("STEP") ? std::atoi(std::getenv("STEP")) : 10;
  for (std::size_t i = 0; i < tr.t.size(); i += step)
    std::cout << tr.t[i] << " y " << tr.y[i] * 1e3 << " e " << tr.e[i] * 1e3 << " f " << tr.f[i] << " c "
              << tr.contact[i] << " seg " << tr.segment[i] << (tr.offset.empty() ? "" : " off ")
              << (tr.offset.empty() ? 0.0 : tr.offset[i]) << "\n";
}

// The figures of docs/stabilizers.md, "Convergence": k_d, offset and
// actuator energy per in-contact force cycle. SET / SET2 add overrides
// (e.g. SET="device.friction=0.04 N").
TEST_CASE("measure force cycles", "[.measure]") {
  for (const char* mode : {"every_sample", "first_sample"}) {
    std::vector<std::string> o = {"stabilizer.plugin=sfa", std::string("stabilizer.offset_update=") + mode};
    for (const char* name : {"SET", "SET2"})
      if (const char* extra = std::getenv(name)) o.push_back(extra);
    const auto tr = run_fixture("hand_force_cycles.json", o);
    const auto r = hold_stability(tr);
    const auto cs = force_cycles(tr, 3, 1.18, 0.5 * 800.0 * tr.q);
    std::cout << mode << ": " << to_string(r.kind) << " (" << r.reason << "), " << cs.size() << " cycles, from "
              << converged_from(cs, 10000.0, tr.q) << " on the k_de line\n";
    double energy = 0.0;
    for (std::size_t k = 0; k < cs.size(); ++k) {
      energy += cs[k].energy_J;
      std::cout << "  cycle " << k + 1 << ": k_d " << cs[k].f_N / cs[k].e_m / 1000 << " N/mm (true position "
                << cs[k].f_N / cs[k].true_e_m / 1000 << "), offset "
                << cs[k].offset_N << " N, energy " << cs[k].energy_J * 1e3 << " mJ"
                << (cs[k].contact_kept ? "" : ", contact lost") << "\n";
    }
    if (!cs.empty()) std::cout << "  mean actuator energy per cycle " << energy / cs.size() * 1e3 << " mJ\n";
  }
}
