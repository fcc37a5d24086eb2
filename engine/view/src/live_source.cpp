#include "haptic/view/live_source.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "haptic/errors.hpp"
#include "haptic/scene_builder.hpp"
#include "haptic/units.hpp"

namespace haptic::view {
namespace {

template <class... Args>
std::string format(const char* f, Args... args) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, f, args...);
  return buffer;
}

}  // namespace

LiveSource::LiveSource(const Scene& scene, PluginRegistry& registry, ServoChannel& channel, Engine& engine)
    : scene_(scene), registry_(registry), channel_(channel), device_(engine.device().info()),
      blend_s_(engine.options().swap_blend_s) {
  registry_.scan();
  for (const PluginInfo& p : registry_.plugins())
    if (p.kind == PluginKind::stabilizer) summary_.stabilizers.push_back(p.name);
  std::sort(summary_.stabilizers.begin(), summary_.stabilizers.end());
  summary_.mode = "live";
  summary_.name = scene.name;
  summary_.description = scene.description;
  summary_.device = device_;
  summary_.device_name = device_.model.empty() ? scene.devices[0].device.plugin : device_.model;
  summary_.objects = scene.objects;
  summary_.stabilizer = scene.devices[0].stabilizer.plugin;
  summary_.controls = true;
  signal_names_.push_back(engine.stabilizer().signal_names());
  channel_.set_label(scene.devices[0].stabilizer.plugin);
}

nlohmann::json LiveSource::scene() const { return scene_message(summary_); }

nlohmann::json LiveSource::tick() {
  const ServoSnapshot snap = channel_.snapshot();
  const auto& names = signal_names_[std::min<std::size_t>(snap.swaps, signal_names_.size() - 1)];
  const bool ended = ended_.load(std::memory_order_acquire);
  nlohmann::json m = tick_message(snap, names, ended ? fault_ : std::string());
  if (ended) m["running"] = false;
  return m;
}

void LiveSource::finish(const std::string& fault) {
  fault_ = fault.empty() ? "the run has ended" : fault;
  ended_.store(true, std::memory_order_release);
}

std::filesystem::path LiveSource::mesh_file(std::size_t index) const {
  return view::mesh_file(scene_.objects, index);
}

nlohmann::json LiveSource::command(const nlohmann::json& message, std::vector<nlohmann::json>& broadcast) {
  const std::string type = message["type"].get<std::string>();
  if (type == "play" || type == "pause" || type == "seek" || type == "speed")
    return reply(message, false, "\"" + type + "\" is for recorded logs (haptic view LOG.csv); this is a live run");
  if (type != "swap" && type != "stiffness" && type != "stop")
    return reply(message, false, "unknown command \"" + type + "\"; a live run takes swap, stiffness and stop");
  if (ended_.load(std::memory_order_acquire))
    return reply(message, false, "the run has ended (" + fault_ + "); nothing was changed");
  if (type == "swap") return swap(message);
  if (type == "stiffness") return stiffness(message, broadcast);
  channel_.request_stop();
  return reply(message, true, "stop requested: the servo loop zeroes the force and stops");
}

nlohmann::json LiveSource::swap(const nlohmann::json& message) {
  if (!message.contains("stabilizer") || !message["stabilizer"].is_string())
    return reply(message, false, "swap needs \"stabilizer\": the name of a stabilizer plugin");
  const std::string name = message["stabilizer"].get<std::string>();
  if (std::find(summary_.stabilizers.begin(), summary_.stabilizers.end(), name) == summary_.stabilizers.end()) {
    return reply(message, false,
                 "unknown stabilizer \"" + name.substr(0, 64) + "\"; the registry found: " + join(summary_.stabilizers));
  }
  // The scene's keys the new plugin knows (kv, ...) are kept, as `run --stabilizer` does.
  Scene next = scene_;
  replace_stabilizer(next, name, registry_);
  auto stabilizer = build_stabilizer(next, next.devices[0].stabilizer, registry_, device_);
  std::vector<std::string> names = stabilizer->signal_names();
  const double force = channel_.latest().applied_force_N.norm();
  if (!channel_.request_swap(std::move(stabilizer), name))
    return reply(message, false, "the servo loop's command queue is full; nothing was changed, try again");
  signal_names_.push_back(std::move(names));
  swaps_.push_back({message.value("id", nlohmann::json()), signal_names_.size() - 1, name, force, -1.0});
  return reply(message, true, "swap to " + name + " queued (cross-fade over " +
                                  format("%.0f ms", blend_s_ * 1e3) + ")");
}

nlohmann::json LiveSource::stiffness(const nlohmann::json& message, std::vector<nlohmann::json>& broadcast) {
  if (!message.contains("object") || !message["object"].is_number_integer())
    return reply(message, false, "stiffness needs \"object\": an object index from 0 to " +
                                     std::to_string(scene_.objects.size()) + " (exclusive)");
  const auto index = message["object"].get<std::int64_t>();
  if (index < 0 || static_cast<std::size_t>(index) >= scene_.objects.size())
    return reply(message, false, "\"object\" " + std::to_string(index) + " is not an object of this scene (it has " +
                                     std::to_string(scene_.objects.size()) + ")");
  if (!message.contains("stiffness"))
    return reply(message, false, "stiffness needs \"stiffness\": a number in N/m or a string such as \"2 N/mm\"");
  const double k = to_si(message["stiffness"], "N/m", "\"stiffness\"");
  if (!(k >= 0.0 && k <= kMaxStiffness_N_per_m))
    return reply(message, false, "\"stiffness\" " + format("%g N/mm", k * 1e-3) +
                                     " is out of range: from 0 to " +
                                     format("%g N/mm", kMaxStiffness_N_per_m * 1e-3));
  const auto i = static_cast<std::size_t>(index);
  SceneObject& object = scene_.objects[i];
  Material material = object.material;
  material.stiffness_N_per_m = k;
  std::uint64_t sequence = 0;
  const TickRecord now = channel_.latest(&sequence);
  if (!channel_.request_material(i, material, &object.material))
    return reply(message, false, "the servo loop's command queue is full; nothing was changed, try again");
  // The servo thread ramps the material over the blend time; the result is
  // read 100 ms of ticks later, when the hand has settled a little.
  const auto settle = static_cast<std::uint64_t>(std::ceil(0.1 * device_.rate_hz));
  materials_.push_back({message.value("id", nlohmann::json()), sequence + settle, i,
                        object.material.stiffness_N_per_m, k, now.applied_force_N.norm(), now.penetration_m});
  object.material = material;
  summary_.objects[i].material = material;
  broadcast.push_back(scene());
  return reply(message, true, object.name + ": stiffness " + format("%g N/mm", k * 1e-3) + " queued (ramped over " +
                                  format("%.0f ms)", blend_s_ * 1e3));
}

void LiveSource::poll(double, std::vector<nlohmann::json>& broadcast) {
  channel_.collect();  // stabilizers a swap replaced are deleted here, not on the servo thread
  if (ended_.load(std::memory_order_acquire)) {
    // Changes the servo loop never finished applying are reported as such.
    auto not_done = [&](const nlohmann::json& id, const char* command) {
      broadcast.push_back(result(id, command, false,
                                 std::string("the run ended before the ") + command + " took effect (" + fault_ + ")"));
    };
    for (const auto& p : swaps_) not_done(p.id, "swap");
    for (const auto& p : materials_) not_done(p.id, "stiffness");
    swaps_.clear();
    materials_.clear();
    return;
  }
  const ServoSnapshot snap = channel_.snapshot();
  const double force = snap.tick.applied_force_N.norm();
  std::erase_if(swaps_, [&](PendingSwap& p) {
    if (snap.swaps >= p.swap && p.taken_at_s < 0) p.taken_at_s = snap.tick.time_s;
    // Done once its blend has finished, or a later swap has replaced it.
    if (!(snap.swaps > p.swap || (snap.swaps == p.swap && snap.blend >= 1.0))) return false;
    summary_.stabilizer = snap.stabilizer;
    nlohmann::json m = result(p.id, "swap", true,
                              p.stabilizer + " took over at " +
                                  format("%.3f s after a %.0f ms blend", p.taken_at_s, blend_s_ * 1e3) + "; |F| " +
                                  format("%.3f N -> %.3f N", p.force_before_N, force));
    m["stabilizer"] = p.stabilizer;
    m["time_s"] = p.taken_at_s;
    m["force_before_N"] = p.force_before_N;
    m["force_after_N"] = force;
    broadcast.push_back(std::move(m));
    return true;
  });
  std::erase_if(materials_, [&](const PendingMaterial& p) {
    if (snap.sequence < p.after_sequence) return false;
    nlohmann::json m = result(
        p.id, "stiffness", true,
        scene_.objects[p.object].name + ": stiffness " +
            format("%g -> %g N/mm", p.stiffness_before * 1e-3, p.stiffness_after * 1e-3) + "; e " +
            format("%.3f -> %.3f mm", p.penetration_before_m * 1e3, snap.tick.penetration_m * 1e3) + ", |F| " +
            format("%.3f -> %.3f N", p.force_before_N, force));
    m["object"] = p.object;
    m["time_s"] = snap.tick.time_s;
    m["stiffness_N_per_m"] = p.stiffness_after;
    m["force_before_N"] = p.force_before_N;
    m["force_after_N"] = force;
    broadcast.push_back(std::move(m));
    return true;
  });
}

}  // namespace haptic::view
