#pragma once
// The scene's objects, their shapes and materials, checked against key
// tables like a plugin's (internal).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "../schema/hints.hpp"
#include "haptic/config.hpp"
#include "haptic/scene_object.hpp"

namespace haptic::scene_files {

// Object `index` of the scene at `where`; relative mesh files resolve
// against `scene_dir`. Throws SceneError.
// The key a path below an object of that shape names ("size", "position.1",
// "material.stiffness", "rotation.angle"), or none.
std::optional<ConfigKey> object_key(ShapeType shape, std::string_view path);

SceneObject scene_object(const nlohmann::json& value, std::size_t index, const schema::Where& where,
                         const std::filesystem::path& scene_dir);

}  // namespace haptic::scene_files
