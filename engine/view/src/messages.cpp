#include "haptic/view/messages.hpp"

#include <cmath>

namespace haptic::view {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// JSON has no infinity: an unset bound or an unbounded length is null.
nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }
nlohmann::json finite_vec_or_null(const Eigen::Vector3d& v) {
  return v.allFinite() ? vec(v) : nlohmann::json();
}

std::string mesh_format(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".stl" ? "stl" : "obj";
}

}  // namespace

nlohmann::json scene_message(const SceneSummary& s) {
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const SceneObject& o = s.objects[i];
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : o.points_m) points.push_back(vec(p));
    const bool mesh = o.shape == ShapeType::mesh;
    const Eigen::Quaterniond& q = o.orientation;
    objects.push_back({
        {"index", i},
        {"name", o.name},
        {"shape", shape_name(o.shape)},
        {"position_m", vec(o.position_m)},
        {"orientation_xyzw", {q.x(), q.y(), q.z(), q.w()}},
        {"normal", vec(o.normal)},
        {"half_extents_m", vec(o.half_extents_m)},
        {"radius_m", o.radius_m},
        {"length_m", finite_or_null(o.length_m)},
        {"points_m", points},
        {"mesh_url", mesh ? nlohmann::json("/api/mesh/" + std::to_string(i)) : nlohmann::json()},
        {"mesh_format", mesh ? nlohmann::json(mesh_format(o.mesh_file)) : nlohmann::json()},
        {"mesh_scale", o.mesh_scale},
        {"material",
         {{"stiffness_N_per_m", o.material.stiffness_N_per_m},
          {"damping_N_s_per_m", o.material.damping_N_s_per_m},
          {"friction", o.material.friction}}},
    });
  }
  nlohmann::json device = {{"name", s.device_name}};
  if (s.device) {
    device["rate_hz"] = s.device->rate_hz;
    device["max_force_N"] = s.device->max_force_N;
    device["workspace_min_m"] = finite_vec_or_null(s.device->workspace_min_m);
    device["workspace_max_m"] = finite_vec_or_null(s.device->workspace_max_m);
  }
  return {
      {"type", "scene"},   {"mode", s.mode},     {"name", s.name},
      {"description", s.description},            {"device", device},
      {"objects", objects}, {"stabilizers", s.stabilizers}, {"stabilizer", s.stabilizer},
      {"controls", s.controls}, {"playback", s.playback},
  };
}

nlohmann::json tick_message(const ServoSnapshot& snap, const std::vector<std::string>& signal_names,
                            std::string_view fault) {
  const TickRecord& t = snap.tick;
  nlohmann::json contacts = nlohmann::json::array();
  for (std::size_t i = 0; i < snap.contacts_shown; ++i) {
    const Contact& c = snap.contacts[i];
    contacts.push_back({{"object", c.object >= 0 ? nlohmann::json(c.object) : nlohmann::json()},
                        {"point_m", vec(c.point_world_m)},
                        {"normal", vec(c.normal_world)},
                        {"depth_m", c.depth_m}});
  }
  // The secant stiffness F.n / e along the deepest contact's normal; below
  // 10 um of penetration the ratio is mostly quantization noise.
  nlohmann::json secant;
  if (snap.contacts_shown > 0 && t.penetration_m > 10e-6)
    secant = t.applied_force_N.dot(snap.contacts[0].normal_world) / t.penetration_m;
  nlohmann::json signals = nlohmann::json::object();
  for (std::size_t i = 0; i < snap.signal_count && i < signal_names.size(); ++i)
    signals[signal_names[i]] = finite_or_null(snap.signals[i]);
  return {
      {"type", "tick"},
      {"seq", snap.sequence},
      {"time_s", t.time_s},
      {"position_m", vec(t.device.position_m)},
      {"velocity_m_per_s", vec(t.device.velocity_m_per_s)},
      {"proxy_m", vec(t.proxy_m)},
      {"force_N", vec(t.applied_force_N)},
      {"commanded_force_N", vec(t.commanded_force_N)},
      {"penetration_m", t.penetration_m},
      {"secant_stiffness_N_per_m", secant},
      {"contacts", contacts},
      {"stabilizer", snap.stabilizer},
      {"blend", snap.blend},
      {"swaps", snap.swaps},
      {"signals", signals},
      {"running", snap.running},
      {"fault", std::string(fault)},
      {"playback", nullptr},
  };
}

nlohmann::json reply(const nlohmann::json& command, bool ok, std::string message) {
  const bool object = command.is_object();
  return {
      {"type", "reply"},
      {"id", object && command.contains("id") ? command["id"] : nlohmann::json()},
      {"command", object && command.contains("type") ? command["type"] : nlohmann::json()},
      {"ok", ok},
      {"message", std::move(message)},
  };
}

nlohmann::json result(const nlohmann::json& id, const char* command, bool ok, std::string message) {
  return {{"type", "result"}, {"id", id}, {"command", command}, {"ok", ok}, {"message", std::move(message)}};
}

std::filesystem::path mesh_file(const std::vector<SceneObject>& objects, std::size_t index) {
  if (index >= objects.size() || objects[index].shape != ShapeType::mesh) return {};
  return objects[index].mesh_file;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

}  // namespace haptic::view
