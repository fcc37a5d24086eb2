// The plugin's scenes load, build through the registry and run in the
// engine with the simulated Phantom and the hand operator.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "haptic/scene_builder.hpp"
#include "haptic/engine.hpp"
#include "haptic/scene.hpp"
#include "test_paths.hpp"

using namespace haptic;

namespace {

struct Run {
  std::vector<TickRecord> ticks;
  std::vector<Contact> first_contact;  // per tick, the first contact (object -1 if none)
};

Run run_scene(const std::string& file, double seconds = 0.0) {
  const Scene scene = load_scene(haptic::test::scene_path(file));
  auto engine = build_engine(scene, haptic::test::registry());
  const double period = 1.0 / engine->device().info().rate_hz;
  const auto n = std::size_t(std::llround((seconds > 0 ? seconds : scene.duration_s) / period));
  Run run;
  engine->start();
  for (std::size_t i = 0; i < n; ++i) {
    REQUIRE(engine->tick(period));
    run.ticks.push_back(engine->last());
    run.first_contact.push_back(engine->contacts().empty() ? Contact{} : engine->contacts()[0]);
    engine->device().simulation()->advance(period);
  }
  engine->stop();
  return run;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST_CASE("cylinder scene: contact kept while sliding along and around; displayed stiffness logged", "[bullet][scene]") {
  const Run run = run_scene("cylinder.json");
  // From the first contact until the release starts (the last 1.25 s) the
  // probe must stay on the cylinder.
  std::size_t first = 0;
  while (first < run.ticks.size() && run.ticks[first].contact_count == 0) ++first;
  REQUIRE(first < run.ticks.size());
  const std::size_t last = run.ticks.size() - 1250;
  std::size_t lost = 0;
  std::vector<double> k_normal, k_axis[3];
  double max_depth = 0.0;
  for (std::size_t i = first + 50; i < last; ++i) {
    const TickRecord& t = run.ticks[i];
    if (t.contact_count == 0) ++lost;
    max_depth = std::max(max_depth, t.penetration_m);
    const Contact& c = run.first_contact[i];
    if (c.object != 0 || c.depth_m < 1e-4) continue;
    // Displayed stiffness: commanded force over the HIP's offset from the proxy.
    k_normal.push_back(t.commanded_force_N.dot(c.normal_world) / c.depth_m);
    const Eigen::Vector3d offset = t.proxy_m - t.device.position_m;
    for (int a = 0; a < 3; ++a)
      if (std::abs(offset[a]) > 1e-4) k_axis[a].push_back(t.commanded_force_N[a] / offset[a]);
  }
  std::cout << "cylinder scene: " << run.ticks.size() << " ticks, contact from tick " << first
            << ", lost " << lost << ", max penetration " << max_depth * 1e3 << " mm\n"
            << "  displayed stiffness (median, N/mm): normal " << median(k_normal) * 1e-3 << ", x "
            << median(k_axis[0]) * 1e-3 << " (" << k_axis[0].size() << " ticks), y " << median(k_axis[1]) * 1e-3
            << " (" << k_axis[1].size() << "), z " << median(k_axis[2]) * 1e-3 << " (" << k_axis[2].size()
            << ")  [desired 5 N/mm]\n";
  CHECK(lost == 0);
  CHECK(max_depth < 0.005);
  CHECK(k_normal.size() > 1000);
}

TEST_CASE("four walls, torus mesh and CHAI3D sphere scenes run and touch their objects", "[bullet][scene]") {
  {
    const Run run = run_scene("four_walls.json");
    std::vector<int> touched(4, 0);
    for (const auto& c : run.first_contact)
      if (c.object >= 0) ++touched[std::size_t(c.object)];
    for (int i = 0; i < 4; ++i) CHECK(touched[i] > 100);
  }
  {
    const Run run = run_scene("mesh_torus.json");
    std::size_t contact = 0;
    for (const auto& t : run.ticks) contact += t.contact_count > 0;
    CHECK(contact > run.ticks.size() / 2);
  }
  {
    const Run run = run_scene("chai3d_sphere.json");
    std::size_t contact = 0;
    for (const auto& t : run.ticks) contact += t.contact_count > 0;
    CHECK(contact > run.ticks.size() / 2);
  }
}
