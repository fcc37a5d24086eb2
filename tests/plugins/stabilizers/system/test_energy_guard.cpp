// The energy guard of extended_sfa and of sfa's energy_budget offset law
// (docs/stabilizers.md, "Energy guard") through the whole engine: the seed's
// constant-push flat wall (scenes/flat_wall.json, a ball resting on a floor)
// and the paper's flat surface over several operators, judged by the
// benchmark's classifier and checked against the simulated device's own
// energy bookkeeping.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/metrics/pressing_paths.hpp"
#include "haptic/bench/metrics/rate_hardness.hpp"
#include "bench_run.hpp"

using namespace haptic;
using namespace haptic::bench;

namespace {

// The tank's capacity, stated here rather than derived (its default on the
// Phantom profile, F_cont^2/(2 k_v), is 1.2 mJ).
constexpr double kCapacity_J = 1.2e-3;
const nlohmann::json kSettings = {
    {"extended_sfa", {{"kv", "0.8 N/mm"}, {"tank_capacity", "1.2 mJ"}}},
    // The seed's SS VI as measured before rebound = resume: bounces restart
    // on the original boundary (docs/stabilizers.md, "After a rebound").
    {"extended_sfa_literal",
     {{"plugin", "extended_sfa"}, {"kv", "0.8 N/mm"}, {"energy_guard", false}, {"rebound", "plain_sfa"}}},
    {"extended_sfa_rebound",
     {{"plugin", "extended_sfa"}, {"kv", "0.8 N/mm"}, {"rebound", "resume"}, {"tank_capacity", "1.2 mJ"}}},
    {"extended_sfa_plain_rebound",
     {{"plugin", "extended_sfa"}, {"kv", "0.8 N/mm"}, {"rebound", "plain_sfa"}, {"tank_capacity", "1.2 mJ"}}},
    {"extended_sfa_budget",
     {{"plugin", "extended_sfa"}, {"kv", "0.8 N/mm"}, {"offset_update", "energy_budget"}, {"tank_capacity", "1.2 mJ"}}},
    {"sfa_budget", {{"plugin", "sfa"}, {"kv", "0.8 N/mm"}, {"offset_update", "energy_budget"}, {"tank_capacity", "1.2 mJ"}}},
};

RunOutcome run(const std::string& scene, const std::string& label, double stiffness_N_per_m, int sample = 0,
               const std::vector<std::string>& overrides = {}) {
  return test::bench_run(scene, label, stiffness_N_per_m, sample, kSettings, overrides);
}

std::vector<ContactEpisode> episodes_of(const ContactTrace& tr) { return contact_episodes(tr); }

// The energy the force gave the handle by the end of each contact from free
// space (nothing is stored in a wall then), against the tank's capacity plus
// what the device's damping and friction dissipated during contacts so far
// (the only energy the guard may spend). Returns the smallest slack, J,
// and how many contacts ended (a run still in contact at its end checks
// nothing: the wall then holds energy the trace cannot see).
struct Slack {
  double smallest_J = INFINITY;
  int contacts_ended = 0;
};
Slack slack_of(const ContactTrace& tr) {
  REQUIRE(tr.actuator_energy_J.size() == tr.size());
  REQUIRE(tr.dissipated_energy_J.size() == tr.size());
  double in_contact = 0.0;
  Slack out;
  for (const ContactEpisode& ep : episodes_of(tr)) {
    const std::size_t a = ep.begin > 0 ? ep.begin - 1 : 0, z = std::min(ep.end, tr.size() - 1);
    in_contact += tr.dissipated_energy_J[z] - tr.dissipated_energy_J[a];
    if (ep.exits) {
      out.smallest_J = std::min(out.smallest_J, kCapacity_J + in_contact - tr.actuator_energy_J[z]);
      ++out.contacts_ended;
    }
  }
  return out;
}
double smallest_slack_J(const ContactTrace& tr) {
  const Slack s = slack_of(tr);
  REQUIRE(s.contacts_ended > 0);
  return s.smallest_J;
}

// Rate-hardness of the first touch from free space, N/m.
double first_touch_rate_hardness(const ContactTrace& tr) {
  const auto episodes = episodes_of(tr);
  const auto paths = pressing_paths(tr, episodes, default_path_hysteresis(tr));
  const auto onsets = contact_onsets(tr, episodes, paths);
  REQUIRE_FALSE(onsets.empty());
  return onsets.front().rate_hardness_N_per_m;
}

}  // namespace

TEST_CASE("guarded extended_sfa on the constant-push flat wall: stable, < 5 mJ, first touch at k_de",
          "[system][energy_guard]") {
  for (const double k : {2000.0, 3500.0, 5000.0, 10000.0}) {
    INFO("k_de = " << k << " N/m");
    const RunOutcome out = run("flat_wall.json", "extended_sfa", k, 0, {"duration=10 s"});
    INFO(out.metrics.stability_reason);
    CHECK(out.metrics.stable);
    CHECK(out.metrics.energy.total_J < 5e-3);
    CHECK(first_touch_rate_hardness(out.trace) == Approx(k).epsilon(0.1));
    CHECK(smallest_slack_J(out.trace) >= 0.0);
  }
}

TEST_CASE("literal extended_sfa pumps the constant-push bounce that the guard stops", "[system][energy_guard]") {
  // The seed's SS VI read literally: every re-contact after a flight longer
  // than free_space_time is a new k_de first path with its active release.
  for (const double k : {3500.0, 5000.0}) {
    INFO("k_de = " << k << " N/m");
    const RunOutcome literal = run("flat_wall.json", "extended_sfa_literal", k);
    const RunOutcome guarded = run("flat_wall.json", "extended_sfa", k);
    CHECK_FALSE(literal.metrics.stable);
    CHECK(literal.metrics.energy.total_J > 0.1);  // > 100 mJ in 2 s
    CHECK(guarded.metrics.stable);
    CHECK(guarded.metrics.energy.total_J < 0.05 * literal.metrics.energy.total_J);
  }
}

TEST_CASE("the guarded forms give the handle no more than the tank plus the device's in-contact dissipation",
          "[system][energy_guard][long]") {
  // Five operators of the paper's flat surface, each guarded form, three
  // stiffnesses: at the end of every contact the energy given to the handle
  // so far is at most the capacity plus what b_m and friction dissipated
  // during contacts (from the simulated device's bookkeeping).
  int ended = 0;
  for (const std::string label :
       {"extended_sfa", "extended_sfa_rebound", "extended_sfa_plain_rebound", "extended_sfa_budget", "sfa_budget"})
    for (const double k : {3000.0, 5000.0, 10000.0})
      for (int sample = 0; sample < 5; ++sample) {
        INFO(label << " at " << k << " N/m, operator sample " << sample);
        const Slack s = slack_of(run("paper/flat_surface.json", label, k, sample).trace);
        CHECK(s.smallest_J >= 0.0);
        ended += s.contacts_ended;
      }
  CHECK(ended >= 60);  // most of the 75 runs end their contacts: the check is not vacuous
  // The same bound fails for the literal form on the constant push.
  CHECK(smallest_slack_J(run("flat_wall.json", "extended_sfa_literal", 5000.0).trace) < -0.1);
}

TEST_CASE("measure energy slack", "[.measure]") {
  for (const std::string label :
       {"extended_sfa", "extended_sfa_rebound", "extended_sfa_budget", "sfa_budget", "extended_sfa_literal"})
    for (const double k : {2000.0, 3500.0, 5000.0, 10000.0}) {
      const RunOutcome wall = run("flat_wall.json", label, k, 0, {"duration=10 s"});
      double worst = INFINITY;
      for (int sample = 0; sample < 20; ++sample)
        worst = std::min(worst, slack_of(run("paper/flat_surface.json", label, k, sample).trace).smallest_J);
      WARN(label << " " << k << " N/m: constant push slack " << smallest_slack_J(wall.trace) * 1e3
                 << " mJ, E_gen " << wall.metrics.energy.total_J * 1e3 << " mJ, H_R first "
                 << first_touch_rate_hardness(wall.trace) << "; flat surface worst slack over 20 operators "
                 << worst * 1e3 << " mJ");
    }
}

namespace {

// Where the hand holds after the in-contact cycles (the paper scene's hold,
// script segment 4): median penetration and force over it.
struct Hold {
  double e_m = NAN, f_N = NAN;
};
Hold final_hold(const ContactTrace& tr) {
  std::vector<double> e, f;
  for (std::size_t i = 0; i < tr.size(); ++i)
    if (i < tr.operator_segment.size() && tr.operator_segment[i] == 4 && std::isfinite(tr.penetration_m[i]))
      e.push_back(tr.penetration_m[i]), f.push_back(tr.force_N[i]);
  if (e.empty()) return {};
  std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
  std::nth_element(f.begin(), f.begin() + f.size() / 2, f.end());
  return {e[e.size() / 2], f[f.size() / 2]};
}

double median_of(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

// The figures of docs/stabilizers.md, "After a rebound": the extended SFA
// forms over OPERATORS (default 50) hands of the paper's flat surface at 3,
// 5 and 10 N/mm. Per cell: stable runs, the benchmark's displayed stiffness
// (median over the runs that have one; how many have none), the displayed
// stiffness of the final hold f/e (inside the original boundary by 2 counts
// or more; "outside" counts the hands held closer or outside), the
// first-touch rate-hardness, the boundary shift, the energy generated
// (median, largest) and the smallest slack of the guard's bound.
TEST_CASE("measure extended SFA forms over the population", "[.measure]") {
  const int operators = std::getenv("OPERATORS") ? std::atoi(std::getenv("OPERATORS")) : 50;
  const char* labels =
      std::getenv("LABELS") ? std::getenv("LABELS") : "extended_sfa_rebound,extended_sfa_plain_rebound,extended_sfa_literal";
  std::vector<std::string> forms;
  for (std::string rest = labels; !rest.empty();) {
    const auto comma = rest.find(',');
    forms.push_back(rest.substr(0, comma));
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
  }
  for (const double k : {3000.0, 5000.0, 10000.0})
    for (const std::string& label : forms) {
      int stable = 0, no_kd = 0, outside = 0, within25 = 0;
      std::vector<double> kd, hold_kd, hr, shift, egen;
      double worst = INFINITY, egen_max = 0.0;
      for (int sample = 0; sample < operators; ++sample) {
        const RunOutcome out = run("paper/flat_surface.json", label, k, sample);
        stable += out.metrics.stable ? 1 : 0;
        if (std::isfinite(out.metrics.displayed_stiffness)) kd.push_back(out.metrics.displayed_stiffness);
        else ++no_kd;
        const Hold h = final_hold(out.trace);
        if (std::isfinite(h.e_m) && h.e_m >= 2 * out.trace.encoder_step_m) {
          hold_kd.push_back(h.f_N / h.e_m);
          within25 += std::abs(h.f_N / h.e_m - k) <= 0.25 * k ? 1 : 0;
        } else if (std::isfinite(h.e_m)) {
          ++outside;
        }
        hr.push_back(first_touch_rate_hardness(out.trace));
        shift.push_back(out.metrics.boundary_shift);
        egen.push_back(out.metrics.energy.total_J);
        egen_max = std::max(egen_max, out.metrics.energy.total_J);
        const Slack s = slack_of(out.trace);
        if (s.contacts_ended > 0) worst = std::min(worst, s.smallest_J);
      }
      std::printf("%-24s %4.0f N/mm  stable %2d/%d  k_d %.2f N/mm (%d none)  hold k_d %.2f N/mm (%d within 25%%, %d "
                  "outside)  H_R first %.2f N/mm  shift %.2f mm  E_gen %.2f mJ (max %.2f)  slack min %.3f mJ\n",
                  label.c_str(), k / 1000, stable, operators, median_of(kd) / 1000, no_kd, median_of(hold_kd) / 1000,
                  within25, outside, median_of(hr) / 1000, median_of(shift) * 1e3, median_of(egen) * 1e3,
                  egen_max * 1e3, worst * 1e3);
    }
}
