#include "haptic/bench/verdicts/verdict_validation.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/runner/parallel_for.hpp"
#include "haptic/bench/metrics/pressing_paths.hpp"
#include "haptic/bench/report/table.hpp"

namespace haptic::bench {

EnergyVerdict energy_criterion(const ContactTrace& tr, double begin_s, double end_s, double K, double m, double b,
                               double limit_m) {
  EnergyVerdict v;
  const std::size_t n = tr.size();
  if (tr.dissipated_energy_J.size() != n || n == 0) return v;
  const auto at = [&](double time) {
    std::size_t i = 0;
    while (i + 1 < n && tr.time_s[i] < time) ++i;
    return i;
  };
  const double third = (end_s - begin_s) / 3.0;
  const std::size_t a = at(begin_s + third), c = at(end_s - third), z = at(end_s);
  if (z <= c || c <= a) return v;
  // Bouncing: a contact is active when the handle leaves with more kinetic
  // energy than it landed with (the push's work cancels at the boundary).
  if (tr.kinetic_energy_J.size() == n) {
    std::vector<double> gain;
    for (const auto& ep : contact_episodes(tr))
      if (ep.from_free_space && ep.exits && ep.begin > 0 && tr.time_s[ep.begin] >= begin_s + 1.5 * third &&
          tr.time_s[ep.end] <= end_s && tr.kinetic_energy_J[ep.begin - 1] > 1e-12)
        gain.push_back(tr.kinetic_energy_J[ep.end] / tr.kinetic_energy_J[ep.begin - 1]);
    if (gain.size() >= 2) {
      std::sort(gain.begin(), gain.end());
      v.bounces = gain.size();
      v.contact_energy_gain = gain[gain.size() / 2];
      v.unstable = v.contact_energy_gain >= 1.0;
      return v;
    }
  }
  v.middle_dissipated_J = tr.dissipated_energy_J[c] - tr.dissipated_energy_J[a];
  v.dissipated_J = tr.dissipated_energy_J[z] - tr.dissipated_energy_J[c];
  const double w = std::sqrt(K / m), amplitude = 0.5 * limit_m;
  v.tolerated_power_W = 0.5 * b * w * w * amplitude * amplitude;
  const double seconds = tr.time_s[z] - tr.time_s[c];
  v.unstable = v.dissipated_J > v.tolerated_power_W * seconds && v.dissipated_J >= 0.9 * v.middle_dissipated_J;
  return v;
}

bool ValidationCase::correct() const {
  const bool stable = verdict == Instability::none;
  if (stable != truth_stable) return false;
  return !truth_kind || *truth_kind == verdict;
}

namespace {

using Case = std::function<ValidationCase()>;

double limit_for(double q) {
  const StabilityOptions o;
  return std::max(o.max_peak_to_peak_counts * q, o.min_peak_to_peak_m);
}

// The plain spring on a floor at y = 0 under a constant 1 N push, no
// friction: the Colgate-Schenkel oracle with an impact.
struct Colgate {
  double b, T, q;
  int delay;
  double factor;           // K / bound
  double height_m, speed;  // start above the floor (0: 0.2 mm above equilibrium, at rest), downward speed
  double seconds;
};

ValidationCase colgate_case(const Colgate& c, SharedRegistry& shared) {
  const double mass = 0.075, push = 1.0;
  const double bound = c.delay == 0 ? 2.0 * c.b / c.T : 2.0 * c.b / (3.0 * c.T);
  const double K = c.factor * bound;
  const double y0 = c.height_m > 0 ? c.height_m : -push / K + 0.2e-3;
  nlohmann::json doc = {
      {"name", "colgate"},
      {"duration", c.seconds},
      {"seed", 1},
      {"device",
       {{"plugin", "simulated"}, {"model", "oracle"}, {"mass", mass}, {"damping", c.b}, {"friction", 0.0},
        {"rate", 1.0 / c.T}, {"encoder_resolution", c.q}, {"max_force", 8.5}, {"continuous_force", 8.5},
        {"delay_samples", c.delay}, {"initial_position", {0.0, y0, 0.0}}, {"initial_velocity", {0.0, -c.speed, 0.0}}}},
      {"collision", {{"plugin", "bullet"}}},
      {"stabilizer", {{"plugin", "none"}}},
      {"objects",
       {{{"name", "floor"}, {"shape", "plane"}, {"position", {0, 0, 0}}, {"normal", {0, 1, 0}},
         {"material", {{"stiffness", K}, {"damping", 0.0}, {"friction", 0.0}}}}}},
      {"operator", {{"type", "constant_push"}, {"force", {0.0, -push, 0.0}}}}};
  std::ostringstream name;
  name.precision(3);
  name << "b=" << c.b << " T=" << c.T * 1e3 << "ms q=" << c.q * 1e3 << "mm" << (c.delay ? " delay=1" : "") << " K="
       << c.factor << "x bound, ";
  if (c.height_m > 0) name << "from " << c.height_m * 1e3 << " mm at " << c.speed << " m/s";
  else name << "at rest";
  name << ", " << c.seconds << " s";
  ValidationCase out;
  out.group = c.delay ? "colgate_delay" : "colgate";
  out.name = name.str();
  out.truth_stable = c.factor < 1.0;
  const Scene scene = parse_scene(doc, "validation: " + out.name);
  const RunOutcome r = simulate(scene, shared, false);
  out.verdict = r.metrics.instability;
  out.reason = r.metrics.stability_reason;
  const double t0 = first_contact_time(r.trace.time_s, r.trace.touching);
  out.energy_unstable =
      energy_criterion(r.trace, t0, r.trace.time_s.back(), K, mass, c.b, limit_for(c.q)).unstable;
  return out;
}

// Synthetic traces at 1 kHz on a 1 N/mm wall (penetration e, force K e unless
// given), judged as a run without a script.
ContactTrace synthetic(double seconds, double q, const std::function<double(double)>& e,
                       const std::function<double(std::size_t, double)>& extra_force = nullptr) {
  ContactTrace tr;
  tr.period_s = 1e-3;
  tr.encoder_step_m = q;
  const double K = 1000.0;
  for (std::size_t i = 0; i * 1e-3 < seconds; ++i) {
    const double t = static_cast<double>(i) * 1e-3;
    double y = e(t);
    if (q > 0) y = q * std::round(y / q);
    double f = y > 0 ? K * y : 0.0;
    if (extra_force && y > 0) f += extra_force(i, t);
    tr.push_back(t, y, f, y > 0, false, 0);
  }
  return tr;
}

// Heights of a ball's flights (m) under 13 m/s^2 with 50 ms of contact
// between them, then contact; as penetration (> 0 inside).
std::function<double(double)> ball(std::vector<double> heights) {
  return [heights](double t) {
    const double g = 13.0, rest = 0.3e-3;
    double t0 = 0;
    for (double h : heights) {
      t0 += 0.05;
      const double v = std::sqrt(2 * g * h), d = 2 * v / g;
      if (t < t0) return rest;
      if (t < t0 + d) {
        const double u = t - t0;
        return -(v * u - 0.5 * g * u * u);
      }
      t0 += d;
    }
    return rest;
  };
}

ValidationCase synthetic_case(std::string name, bool stable, Instability kind, const ContactTrace& tr) {
  ValidationCase out;
  out.group = "synthetic";
  out.name = std::move(name);
  out.truth_stable = stable;
  out.truth_kind = kind;
  const RunMetrics m = compute_metrics(tr, MetricsContext{{1000.0}, {"wall"}, {}});
  out.verdict = m.instability;
  out.reason = m.stability_reason;
  return out;
}

std::vector<Case> synthetic_cases() {
  const double q = 0.03e-3, pi = std::numbers::pi;
  std::vector<Case> out;
  out.push_back([=] {
    // A passivity controller's spikes on a handle held still at 1 mm (one
    // count of dither): +2.25 N and -2.55 N every few samples, as TDPA does.
    std::mt19937 rng(7);
    std::bernoulli_distribution coin(0.5);
    std::vector<double> dither(3001);
    for (auto& d : dither) d = coin(rng) ? q : 0.0;
    auto e = [dither, q](double t) { return 1e-3 + dither[static_cast<std::size_t>(std::lround(t * 1e3)) % dither.size()]; };
    auto spikes = [](std::size_t i, double) { return i % 5 == 0 ? 2.25 : i % 5 == 1 ? -2.55 : 0.0; };
    return synthetic_case("force chatter on a still handle", false, Instability::force_chatter, synthetic(3.0, q, e, spikes));
  });
  out.push_back([=] {
    std::vector<double> h;
    for (int k = 0; k < 8; ++k) h.push_back(4e-3 * std::pow(0.6, k));
    return synthetic_case("decaying bounce (heights x0.6)", true, Instability::none, synthetic(3.0, q, ball(h)));
  });
  out.push_back([=] {
    return synthetic_case("sustained bounce (1 mm to the end)", false, Instability::bouncing,
                          synthetic(3.0, q, ball(std::vector<double>(40, 1e-3))));
  });
  out.push_back([=] {
    return synthetic_case("slow drift (0.5 mm/s deeper)", true, Instability::none,
                          synthetic(3.0, q, [](double t) { return 1e-3 + 0.5e-3 * t; }));
  });
  out.push_back([=] {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.7, 0.7);
    std::vector<double> noise(3001);
    for (auto& v : noise) v = u(rng) * q;
    auto e = [noise, q](double t) { return 1e-3 + 0.5 * q + noise[static_cast<std::size_t>(std::lround(t * 1e3)) % noise.size()]; };
    return synthetic_case("quantization dither (one count)", true, Instability::none, synthetic(3.0, q, e));
  });
  out.push_back([=] {
    return synthetic_case("growing oscillation (x e^{2t})", false, Instability::growing,
                          synthetic(3.0, q, [=](double t) { return 1e-3 + 2e-6 * std::exp(t / 0.5) * std::sin(2 * pi * 30 * t); }));
  });
  out.push_back([=] {
    return synthetic_case("limit cycle (0.3 mm peak-to-peak)", false, Instability::limit_cycle,
                          synthetic(3.0, q, [=](double t) { return 1e-3 + 0.15e-3 * std::sin(2 * pi * 30 * t); }));
  });
  return out;
}

ValidationCase recorded_case(const std::filesystem::path& file, std::vector<std::string> overrides, std::string name,
                             bool stable, std::optional<Instability> kind, SharedRegistry& shared,
                             std::optional<double> energy_stiffness) {
  ValidationCase out;
  out.group = "recorded";
  out.name = std::move(name);
  out.truth_stable = stable;
  out.truth_kind = kind;
  const Scene scene = load_scene(file, overrides);
  const RunOutcome r = simulate(scene, shared, false);
  out.verdict = r.metrics.instability;
  out.reason = r.metrics.stability_reason;
  if (energy_stiffness) {
    const double t0 = first_contact_time(r.trace.time_s, r.trace.touching);
    // The Phantom Premium profile: 75 g, 0.5 N*s/m.
    out.energy_unstable =
        energy_criterion(r.trace, t0, r.trace.time_s.back(), *energy_stiffness, 0.075, 0.5, limit_for(r.trace.encoder_step_m))
            .unstable;
  }
  return out;
}

}  // namespace

std::vector<ValidationCase> validate_classifier(PluginRegistry& registry, const ValidationOptions& options) {
  SharedRegistry shared{registry, {}};
  std::vector<Case> cases;
  struct Pair {
    double b, T, q;
    int delay;
  };
  const Pair pairs[] = {{0.5, 1e-3, 0.03e-3, 0}, {1.0, 0.5e-3, 0.0, 0},       {2.0, 1e-3, 0.01e-3, 0},
                        {0.25, 0.25e-3, 0.0, 0}, {0.5, 1e-3, 0.0, 1},          {2.0, 1e-3, 0.01e-3, 1}};
  struct Impact {
    double height_m, speed;
  };
  const Impact impacts[] = {{0.0, 0.0}, {5e-3, 0.0}, {2e-3, 0.1}, {10e-3, 0.5}};
  for (const auto& p : pairs)
    for (double factor : {0.8, 1.25})
      for (const auto& i : impacts)
        for (double seconds : {2.0, 6.0})
          cases.push_back([&shared, c = Colgate{p.b, p.T, p.q, p.delay, factor, i.height_m, i.speed, seconds}] {
            return colgate_case(c, shared);
          });
  for (auto& c : synthetic_cases()) cases.push_back(std::move(c));
  const auto dir = options.scenes_dir;
  cases.push_back([&shared, dir] {
    return recorded_case(dir / "flat_wall.json",
                         {"duration=10 s", "device.friction=0", "objects.0.material.stiffness=0.7 N/mm"},
                         "flat_wall, 0.7 N/mm (0.7 x 2b/T), no friction, 10 s: a decaying bounce", true, Instability::none,
                         shared, 700.0);
  });
  cases.push_back([&shared, dir] {
    return recorded_case(dir / "paper" / "flat_surface.json", {"stabilizer.plugin=tdpa", "objects.0.material.stiffness=5 N/mm"},
                         "flat_surface, tdpa at 5 N/mm: the passivity controller's buzz", false,
                         Instability::force_chatter, shared, std::nullopt);
  });

  std::vector<ValidationCase> out(cases.size());
  try {
    parallel_for(cases.size(), options.jobs, [&](std::size_t i) { out[i] = cases[i](); });
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("classifier validation: ") + e.what());
  }
  return out;
}

std::string confusion_table(const std::vector<ValidationCase>& cases) {
  const Instability kinds[] = {Instability::none, Instability::bouncing, Instability::growing, Instability::limit_cycle,
                               Instability::force_chatter, Instability::fault};
  std::vector<std::string> header{"truth \\ verdict"};
  for (auto k : kinds) header.push_back(to_string(k));
  header.push_back("correct");
  Table t(header);
  std::map<std::string, std::vector<const ValidationCase*>> rows;
  std::vector<std::string> order;
  for (const auto& c : cases) {
    const std::string row = c.truth_stable ? "stable" : c.truth_kind ? std::string("unstable: ") + to_string(*c.truth_kind)
                                                                     : "unstable";
    if (!rows.count(row)) order.push_back(row);
    rows[row].push_back(&c);
  }
  std::size_t right = 0, energy_cases = 0, energy_agree = 0;
  for (const auto& row : order) {
    std::vector<std::string> cells{row};
    for (auto k : kinds) {
      std::size_t n = 0;
      for (const auto* c : rows[row]) n += c->verdict == k;
      cells.push_back(std::to_string(n));
    }
    std::size_t ok = 0;
    for (const auto* c : rows[row]) {
      ok += c->correct();
      if (c->energy_unstable) {
        ++energy_cases;
        energy_agree += *c->energy_unstable == !c->truth_stable;
      }
    }
    right += ok;
    cells.push_back(std::to_string(ok) + "/" + std::to_string(rows[row].size()));
    t.add_row(cells);
  }
  std::ostringstream out;
  out << t.render() << right << " of " << cases.size() << " cases judged right; the energy criterion agrees with the truth on "
      << energy_agree << " of " << energy_cases << " cases it applies to\n";
  for (const auto& c : cases)
    if (!c.correct() || (c.energy_unstable && *c.energy_unstable == c.truth_stable))
      out << "  " << (c.correct() ? "energy disagrees: " : "WRONG: ") << c.group << ": " << c.name << ": " << to_string(c.verdict)
          << " (" << c.reason << ")\n";
  return out.str();
}

nlohmann::json to_json(const std::vector<ValidationCase>& cases) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : cases) {
    nlohmann::json j = {{"group", c.group},           {"name", c.name},     {"truth_stable", c.truth_stable},
                        {"verdict", to_string(c.verdict)}, {"reason", c.reason}, {"correct", c.correct()}};
    j["truth_kind"] = c.truth_kind ? nlohmann::json(to_string(*c.truth_kind)) : nlohmann::json();
    j["energy_unstable"] = c.energy_unstable ? nlohmann::json(*c.energy_unstable) : nlohmann::json();
    out.push_back(j);
  }
  return out;
}

}  // namespace haptic::bench
