#include "overrides.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

#include "../schema/hints.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene.hpp"

namespace haptic {
namespace {

using nlohmann::json;
using schema::found;
using schema::join;

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

std::string override_path(const std::string& assignment) {
  const auto eq = assignment.find('=');
  return eq == std::string::npos ? std::string() : trim(assignment.substr(0, eq));
}

}  // namespace

bool scene_files::is_profile_override(const std::string& assignment) {
  const std::string path = override_path(assignment);
  return path == "device.profile" || (path.starts_with("devices.") && path.ends_with(".device.profile"));
}


void apply_override(json& document, const std::string& assignment, const std::string& file) {
  const auto eq = assignment.find('=');
  const std::string path = eq == std::string::npos ? std::string() : trim(assignment.substr(0, eq));
  if (path.empty())
    throw SceneError(file + ": --set \"" + assignment +
                     "\": expected PATH=VALUE, e.g. stabilizer.plugin=sfa or stabilizer.kv=\"0.8 N/mm\"");
  const std::string text = assignment.substr(eq + 1);
  json value;
  try {
    value = json::parse(text);
  } catch (const json::exception&) {
    value = text;  // "0.8 N/mm", a plugin name, ...
  }
  const std::string prefix = file + ": --set " + path + ": ";
  std::vector<std::string> parts;
  {
    std::stringstream in(path);
    std::string part;
    while (std::getline(in, part, '.')) parts.push_back(part);
    if (path.back() == '.') parts.emplace_back();
  }
  json* node = &document;
  std::string walked;  // the path of *node
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    const std::string here = walked.empty() ? part : walked + "." + part;
    const std::string parent = walked.empty() ? "the document" : walked;
    if (part.empty()) throw SceneError(prefix + "empty component in the path");
    if (node->is_object()) {
      if (last) {
        (*node)[part] = std::move(value);
        return;
      }
      const auto it = node->find(part);
      if (it == node->end()) {
        std::vector<std::string> keys;
        for (const auto& [k, v] : node->items()) keys.push_back(k);
        throw SceneError(prefix + here + " does not exist (keys of " + parent + ": " +
                         (keys.empty() ? "none" : join(keys)) + ")");
      }
      node = &*it;
    } else if (node->is_array()) {
      const bool digits = std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (!digits || part.size() > 9)
        throw SceneError(prefix + parent + " is an array; expected an element index, found \"" + part + "\"");
      const std::size_t index = std::stoul(part);
      if (index >= node->size())
        throw SceneError(prefix + here + " does not exist (" + parent + " has " +
                         std::to_string(node->size()) + (node->size() == 1 ? " element)" : " elements)"));
      if (last) {
        (*node)[index] = std::move(value);
        return;
      }
      node = &(*node)[index];
    } else {
      throw SceneError(prefix + parent + " is " + found(*node) + ", not an object or an array");
    }
    walked = here;
  }
}

}  // namespace haptic
