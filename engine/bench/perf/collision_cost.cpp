#include "haptic/bench/perf/collision_cost.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "haptic/collision.hpp"
#include "haptic/errors.hpp"
#include "haptic/percentile.hpp"
#include "haptic/units.hpp"

namespace haptic::bench {

namespace {

constexpr double kRateHz = 1000.0;
constexpr double kSpeed = 0.08;   // m/s, slide speed of the CHAI3D comparison
constexpr double kInside = 0.001; // m, HIP depth below the surface

inline double now_us() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return double(ts.tv_sec) * 1e6 + double(ts.tv_nsec) * 1e-3;
}

// Mean cost per call of fn(i) over [0, n), timed in chunks without a clock
// read per call; the median chunk is kept, so a preempted chunk (other
// processes on the machine) does not count.
template <class F>
double chunked_mean_us(std::size_t n, F&& fn) {
  constexpr std::size_t kChunks = 11;
  std::vector<double> means;
  const std::size_t per = std::max<std::size_t>(1, n / kChunks);
  for (std::size_t start = 0; start + per <= n; start += per) {
    const double a = now_us();
    for (std::size_t i = start; i < start + per; ++i) fn(i);
    means.push_back((now_us() - a) / double(per));
  }
  if (means.empty()) return 0.0;
  std::nth_element(means.begin(), means.begin() + means.size() / 2, means.end());
  return means[means.size() / 2];
}


// UV sphere as CHAI3D builds it: (stacks+1) x (slices+1) vertices, two
// triangles per cell (the pole ones degenerate).
void write_uv_sphere(const std::filesystem::path& file, double radius, int slices, int stacks) {
  std::ofstream out(file);
  if (!out) throw Error("collision benchmark: cannot write " + file.string());
  char line[128];
  for (int i = 0; i <= stacks; ++i) {
    const double th = M_PI * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2.0 * M_PI * j / slices;
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", radius * std::sin(th) * std::cos(ph),
                    radius * std::cos(th), -radius * std::sin(th) * std::sin(ph));
      out << line;
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const int a = i * row + j + 1, b = a + 1, c = a + row, d = c + 1;
      out << "f " << a << ' ' << c << ' ' << d << "\nf " << a << ' ' << d << ' ' << b << '\n';
    }
}

// A great circle tilted against the grid, radius r, at kSpeed; the HIP comes
// in from 2 cm outside along the normal first.
void circle_path(CollisionCase& c, const Eigen::Vector3d& center, double r, std::size_t ticks) {
  const Eigen::Vector3d e1 = Eigen::Vector3d(1.0, 0.35, 0.2).normalized();
  const Eigen::Vector3d e2 = e1.cross(Eigen::Vector3d(0.1, 0.2, 1.0)).normalized();
  const double w = kSpeed / r / kRateHz;  // rad per tick
  for (int i = 0; i <= 40; ++i) c.approach.push_back(center + (r + 0.02 * (1.0 - i / 40.0)) * e1);
  for (std::size_t i = 0; i < ticks; ++i) {
    const double a = w * double(i);
    c.path.push_back(center + r * (std::cos(a) * e1 + std::sin(a) * e2));
  }
}

}  // namespace

std::vector<CollisionCase> standard_collision_cases(const std::filesystem::path& work_dir, std::size_t ticks,
                                                    const nlohmann::json& backends, const std::string& where) {
  std::filesystem::create_directories(work_dir);
  if (!backends.is_object() || !backends.contains("primitives") || !backends.contains("meshes") ||
      !backends["meshes"].is_array())
    throw Error(where + ": expected {\"primitives\": {collision section}, \"meshes\": [{\"name\", "
                "\"collision\", \"probe_radius\"?}, ...]}");
  const nlohmann::json& primitives = backends["primitives"];
  std::vector<CollisionCase> cases;
  const Material material{1000.0, 0.0, 0.0};
  {
    CollisionCase c;
    c.name = "plane";
    SceneObject o;
    o.shape = ShapeType::plane;
    o.material = material;
    c.objects.push_back(o);
    c.collision = primitives;
    for (int i = 0; i <= 40; ++i) c.approach.emplace_back(0.0, 0.02 - (0.02 + kInside) * i / 40.0, 0.0);
    const double r = 0.05, w = kSpeed / r / kRateHz;
    for (std::size_t i = 0; i < ticks; ++i)
      c.path.emplace_back(r * std::sin(w * double(i)), -kInside, r * (1.0 - std::cos(w * double(i))));
    cases.push_back(std::move(c));
  }
  {
    CollisionCase c;
    c.name = "cylinder_r65mm_infinite";
    SceneObject o;
    o.shape = ShapeType::cylinder;
    o.radius_m = 0.065;
    o.material = material;
    c.objects.push_back(o);
    c.collision = primitives;
    const double r = 0.065 - kInside;
    for (int i = 0; i <= 40; ++i) c.approach.emplace_back(r + 0.02 * (1.0 - i / 40.0), 0.0, 0.0);
    // A helix: around the axis and along it, 8 cm/s in total.
    const double vt = kSpeed * 0.8, va = kSpeed * 0.6;
    for (std::size_t i = 0; i < ticks; ++i) {
      const double a = vt / r / kRateHz * double(i);
      c.path.emplace_back(r * std::cos(a), va / kRateHz * double(i), r * std::sin(a));
    }
    cases.push_back(std::move(c));
  }
  const int grids[] = {23, 71, 224};
  for (int n : grids) {
    const auto file = work_dir / ("uv_sphere_" + std::to_string(n) + "x" + std::to_string(n) + ".obj");
    write_uv_sphere(file, 0.05, n, n);
    const auto add = [&](const std::string& suffix, nlohmann::json collision, double surface_m) {
      CollisionCase c;
      c.triangles = 2LL * n * n;
      c.name = "sphere_mesh_" + std::to_string(n) + "x" + std::to_string(n) + "_" + suffix;
      SceneObject o;
      o.shape = ShapeType::mesh;
      o.mesh_file = file;
      o.material = material;
      c.objects.push_back(o);
      c.collision = std::move(collision);
      circle_path(c, Eigen::Vector3d::Zero(), surface_m - kInside, ticks);
      cases.push_back(std::move(c));
    };
    for (std::size_t k = 0; k < backends["meshes"].size(); ++k) {
      const nlohmann::json& mesh = backends["meshes"][k];
      const std::string at = where + ": meshes." + std::to_string(k);
      if (!mesh.is_object() || !mesh.contains("name") || !mesh["name"].is_string() || !mesh.contains("collision"))
        throw Error(at + ": expected {\"name\": ..., \"collision\": {...}}");
      // A sphere probe grows the surface by its radius: the HIP (its centre)
      // stays 1 mm under the grown surface.
      const double probe = mesh.contains("probe_radius") ? to_si(mesh["probe_radius"], "m", at + ".probe_radius") : 0.0;
      add(mesh["name"].get<std::string>(), mesh["collision"], 0.05 + probe);
    }
  }
  return cases;
}

CollisionCostReport measure_collision_cost(const std::vector<CollisionCase>& cases, PluginRegistry& registry) {
  CollisionCostReport report;
  {
    std::vector<double> d(20001);
    for (auto& x : d) {
      const double a = now_us();
      x = now_us() - a;
    }
    std::sort(d.begin(), d.end());
    report.timer_overhead_us = nearest_rank(d, 0.5);
  }
  auto summarize = [&](CollisionCost& out, std::vector<double>& cost) {
    for (auto& x : cost) x = std::max(0.0, x - report.timer_overhead_us);
    std::sort(cost.begin(), cost.end());
    out.ticks = cost.size();
    if (cost.empty()) return;
    out.p50_us = nearest_rank(cost, 0.5);
    out.p99_us = nearest_rank(cost, 0.99);
    out.max_us = cost.back();
  };

  // Baseline: one plane y = 0, written by hand (what any backend must at
  // least do: a dot product, a comparison, one contact).
  {
    const std::size_t n = 50000;
    std::vector<Eigen::Vector3d> path(n);
    for (std::size_t i = 0; i < n; ++i)
      path[i] = {0.05 * std::sin(1.6e-3 * double(i)), -kInside, 0.05 * std::cos(1.6e-3 * double(i))};
    Contact contact;
    volatile double sink = 0.0;
    auto plane = [&](const Eigen::Vector3d& h) noexcept {
      const double depth = -h.y();
      if (depth <= 0.0) return std::size_t(0);
      contact.object = 0;
      contact.point_world_m = {h.x(), 0.0, h.z()};
      contact.normal_world = Eigen::Vector3d::UnitY();
      contact.depth_m = depth;
      return std::size_t(1);
    };
    std::vector<double> cost(n);
    std::size_t hits = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = now_us();
      hits += plane(path[i]);
      cost[i] = now_us() - a;
      sink = sink + contact.depth_m;
    }
    report.analytic_plane.mean_us = chunked_mean_us(n, [&](std::size_t i) {
      hits += plane(path[i]);
      sink = sink + contact.depth_m;
    });
    report.analytic_plane.name = "analytic_plane_by_hand";
    report.analytic_plane.contact_ticks = hits / 2;
    summarize(report.analytic_plane, cost);
    report.analytic_plane.ratio_to_plane = 1.0;
  }

  DeviceInfo device;
  device.model = "collision benchmark";
  for (const auto& c : cases) {
    PluginSection section;
    if (!c.collision.is_object() || !c.collision.contains("plugin") || !c.collision["plugin"].is_string())
      throw Error("collision benchmark " + c.name + ": its collision section names no plugin");
    section.plugin = c.collision["plugin"].get<std::string>();
    section.config = c.collision;
    section.config.erase("plugin");
    section.where = "collision benchmark " + c.name + ": collision";
    PluginContext context;
    context.device = &device;
    context.objects = c.objects;
    auto backend = registry.create_collision(section, context);
    std::vector<Contact> contacts(std::max<std::size_t>(backend->capacity(), 1));
    // Warm-up: the whole path once (caches, lazy binding), then the timed runs.
    auto run_approach = [&] {
      backend->reset();
      for (const auto& h : c.approach) backend->query(h, contacts);
    };
    run_approach();
    for (const auto& h : c.path) backend->query(h, contacts);
    run_approach();
    CollisionCost out;
    out.name = c.name;
    out.triangles = c.triangles;
    std::vector<double> cost(c.path.size());
    for (std::size_t i = 0; i < c.path.size(); ++i) {
      const double a = now_us();
      const std::size_t k = backend->query(c.path[i], contacts);
      cost[i] = now_us() - a;
      out.contact_ticks += k > 0 ? 1 : 0;
    }
    run_approach();
    out.mean_us = chunked_mean_us(c.path.size(), [&](std::size_t i) { backend->query(c.path[i], contacts); });
    summarize(out, cost);
    out.ratio_to_plane = report.analytic_plane.mean_us > 0 ? out.mean_us / report.analytic_plane.mean_us : 0.0;
    report.cases.push_back(out);
  }
  return report;
}

nlohmann::json to_json(const CollisionCostReport& report) {
  auto one = [](const CollisionCost& c) {
    return nlohmann::json{{"name", c.name},       {"triangles", c.triangles},
                          {"p50_us", c.p50_us},   {"p99_us", c.p99_us},
                          {"max_us", c.max_us},   {"mean_us", c.mean_us},
                          {"ratio_to_analytic_plane", c.ratio_to_plane},
                          {"ticks", c.ticks},     {"contact_ticks", c.contact_ticks}};
  };
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : report.cases) cases.push_back(one(c));
  return {{"cases", cases}, {"analytic_plane", one(report.analytic_plane)},
          {"timer_overhead_us", report.timer_overhead_us}};
}

std::string format_collision_cost(const CollisionCostReport& report) {
  std::ostringstream s;
  char line[256];
  std::snprintf(line, sizeof line, "%-30s %9s %8s %8s %8s %8s %9s %8s\n", "case", "triangles", "p50_us",
                "p99_us", "max_us", "mean_us", "x_plane", "contact");
  s << line;
  auto row = [&](const CollisionCost& c) {
    std::snprintf(line, sizeof line, "%-30s %9lld %8.3f %8.3f %8.2f %8.3f %9.1f %7.1f%%\n", c.name.c_str(),
                  c.triangles, c.p50_us, c.p99_us, c.max_us, c.mean_us, c.ratio_to_plane,
                  c.ticks ? 100.0 * double(c.contact_ticks) / double(c.ticks) : 0.0);
    s << line;
  };
  row(report.analytic_plane);
  for (const auto& c : report.cases) row(c);
  std::snprintf(line, sizeof line, "(per-tick figures have the %.3f us clock-read overhead removed)\n",
                report.timer_overhead_us);
  s << line;
  return s.str();
}

}  // namespace haptic::bench
