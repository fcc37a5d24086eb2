#pragma once
// What every message about a scene or plugin value shares (internal to the
// core library): where the value is, how a found value is shown, which keys
// are for people only, and "did you mean" for a misspelt name.
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/hints.hpp"

namespace haptic::schema {

// "FILE: a.b.c": where a value is. `path` is the JSON path, "" for the
// document itself.
struct Where {
  std::string file;
  std::string path;
  std::string str() const { return path.empty() ? file : file + ": " + path; }
  Where operator/(const std::string& key) const { return {file, path.empty() ? key : path + "." + key}; }
  Where operator/(std::size_t index) const { return *this / std::to_string(index); }
};

[[noreturn]] void fail(const Where& where, const std::string& what);

// Keys any object of a scene may carry for people ("description",
// "comment", "notes", "source", "sources", and every "_..." key); never read.
bool is_documentation_key(std::string_view key);

using haptic::did_you_mean;  // haptic/hints.hpp

std::string join(const std::vector<std::string>& items, const char* separator = ", ");
// A found value for "..., found X": strings quoted, containers by type and a
// shortened dump, so a message stays one readable line.
std::string found(const nlohmann::json& value);
std::string with_article(const std::string& noun);

}  // namespace haptic::schema
