#pragma once
// Reading a JSON document of a scene or profile (internal): comments
// allowed, a duplicate key refused with its JSON path, a syntax error or an
// out-of-range number reported with the file's line and column.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace haptic::scene_files {

// `display` names the file in messages, `what` says what it is ("scene
// file", "device profile"). Throws SceneError.
nlohmann::json read_json(const std::filesystem::path& file, const std::string& display, const char* what);

}  // namespace haptic::scene_files
