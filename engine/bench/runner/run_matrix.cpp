#include "haptic/bench/runner/run_matrix.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <limits>
#include <sstream>

#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::bench {

std::vector<RunSpec> expand(const std::vector<SceneMatrix>& matrix) {
  std::vector<RunSpec> out;
  for (std::size_t s = 0; s < matrix.size(); ++s)
    for (double k : matrix[s].stiffness)
      for (const auto& stab : matrix[s].stabilizers)
        for (int seed = 0; seed < matrix[s].seeds; ++seed)
          for (int op = 0; op < std::max(1, matrix[s].operators); ++op) out.push_back({out.size(), s, stab, k, seed, op});
  return out;
}

Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("junk");
    const std::string rest = text.substr(slash + 1);
    s.count = std::stoi(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw Error("--shard: expected I/N (for example 2/8), found \"" + text + "\"");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw Error("--shard " + text + ": need 1 <= I <= N (slices are numbered from 1)");
  return s;
}

bool in_shard(std::size_t index, const Shard& shard) {
  return static_cast<int>(index % static_cast<std::size_t>(shard.count)) == shard.index - 1;
}

std::vector<RunSpec> slice(const std::vector<RunSpec>& runs, const Shard& shard) {
  std::vector<RunSpec> out;
  for (const auto& r : runs)
    if (in_shard(r.index, shard)) out.push_back(r);
  return out;
}

namespace {
std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  return s.substr(b);
}
}  // namespace

std::vector<double> parse_quantity_list(const std::string& text, const char* si_unit, const std::string& option,
                                        bool scene_allowed) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(trim(item));
  // A unit written once at the end ("1,3,5 N/mm", "1,3,5N/mm") applies to
  // every bare number; "scene" carries none ("1,5 N/mm,scene": on the 5).
  std::string unit;
  for (auto it = items.rbegin(); it != items.rend(); ++it)
    if (!(scene_allowed && *it == "scene")) {
      unit = split_written_quantity(*it).unit;
      break;
    }
  std::vector<double> out;
  for (const auto& item : items) {
    if (scene_allowed && item == "scene") {
      out.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const bool has_unit = !split_written_quantity(item).unit.empty();
    const std::string text_item = has_unit || unit.empty() ? item : item + " " + unit;
    if (needs_unit(nlohmann::json(text_item), si_unit))
      throw Error(needs_unit_message(option + " \"" + text + "\"", text, si_unit, option + " "));
    try {
      out.push_back(to_si(nlohmann::json(text_item), si_unit, option));
    } catch (const std::exception& e) {
      throw Error(option + " \"" + text + "\": " + e.what());
    }
  }
  if (out.empty()) throw Error(option + ": empty list");
  return out;
}

std::vector<double> parse_stiffness_list(const std::string& text) {
  return parse_quantity_list(text, "N/m", "--stiffness", true);
}

std::vector<double> stiffness_list_from_json(const nlohmann::json& list, const std::string& where) {
  std::vector<double> out;
  if (!list.is_array()) throw Error(where + ": expected a list of stiffnesses");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i] == "scene") out.push_back(std::numeric_limits<double>::quiet_NaN());
    else out.push_back(to_si(list[i], "N/m", where + "." + std::to_string(i)));
  }
  return out;
}

nlohmann::json to_json(const std::vector<SceneMatrix>& matrix) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : matrix) {
    nlohmann::json k = nlohmann::json::array();
    for (double v : m.stiffness) k.push_back(std::isnan(v) ? nlohmann::json("scene") : nlohmann::json(v));
    out.push_back({{"scene", m.scene.generic_string()},
                   {"stabilizers", m.stabilizers},
                   {"stiffness", k},
                   {"seeds", m.seeds},
                   {"operators", m.operators},
                   {"overrides", m.overrides},
                   {"settings", m.settings}});
  }
  return out;
}

}  // namespace haptic::bench
