#pragma once
// The JSON messages of the view's protocol (docs/view.md): the scene a page
// draws and one tick of it. Shared by the live run and the log player.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/device.hpp"
#include "haptic/scene.hpp"
#include "haptic/servo_channel.hpp"

namespace haptic::view {

struct SceneSummary {
  std::string mode;  // "live" or "log"
  std::string name, description;
  std::optional<DeviceInfo> device;
  std::string device_name;
  std::vector<SceneObject> objects;
  std::vector<std::string> stabilizers;  // what a swap may choose
  std::string stabilizer;                // the active one
  bool controls = false;                 // swap, stiffness and stop are taken
  nlohmann::json playback;               // logs: {"duration_s", "rows"}; else null
};

// Mesh objects point at GET /api/mesh/INDEX.
nlohmann::json scene_message(const SceneSummary& summary);

// `signal_names` name snapshot.signals in order; `fault` is "" while running.
nlohmann::json tick_message(const ServoSnapshot& snapshot, const std::vector<std::string>& signal_names,
                            std::string_view fault);

// A reply to a command: {"type": "reply", "id", "command", "ok", "message"}.
nlohmann::json reply(const nlohmann::json& command, bool ok, std::string message);

// A change's outcome: {"type": "result", "id", "command", "ok", "message"};
// the caller adds the figures.
nlohmann::json result(const nlohmann::json& id, const char* command, bool ok, std::string message);

// The file of a mesh object (empty when `index` is not a mesh object).
std::filesystem::path mesh_file(const std::vector<SceneObject>& objects, std::size_t index);

// "a, b, c".
std::string join(const std::vector<std::string>& items);

}  // namespace haptic::view
