#include "hints.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "haptic/errors.hpp"

namespace haptic::schema {
namespace {

// Lower case, '-' as '_': "SFA" and "sfa", "k-v" and "k_v" are the same name.
std::string folded(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = c == '-' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Edit distance (insertions, deletions, substitutions).
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

void fail(const Where& where, const std::string& what) { throw SceneError(where.str() + ": " + what); }

bool is_documentation_key(std::string_view key) {
  return key == "description" || key == "comment" || key == "notes" || key == "source" || key == "sources" ||
         key.starts_with("_");
}

}  // namespace haptic::schema

namespace haptic {

std::string did_you_mean(std::string_view name, const std::vector<std::string>& known) {
  const std::string n = schema::folded(name);
  const std::string* best = nullptr;
  std::size_t best_distance = 3;
  for (const auto& k : known) {
    // A short name is too close to everything: at most one edit below 4 letters.
    const std::size_t d = schema::distance(n, schema::folded(k));
    const std::size_t allowed = n.size() < 4 ? 1 : 2;
    if (d <= allowed && d < best_distance && name != k) {
      best = &k;
      best_distance = d;
    }
  }
  return best ? "; did you mean \"" + *best + "\"?" : "";
}

}  // namespace haptic

namespace haptic::schema {

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

std::string found(const nlohmann::json& v) {
  std::string text = v.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  if (v.is_array()) return "an array " + text;
  if (v.is_object()) return "an object " + text;
  return text;
}

std::string with_article(const std::string& noun) {
  const bool vowel = !noun.empty() && std::strchr("aeiou", noun.front()) != nullptr;
  return (vowel ? "an " : "a ") + noun;
}

}  // namespace haptic::schema
