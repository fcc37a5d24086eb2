#include "haptic/bench/report/slice_merge.hpp"

#include <map>

#include "haptic/errors.hpp"

namespace haptic::bench {

namespace {

// The first place where two requests differ, as a dotted path ("devices",
// "matrix.0.stabilizers"); "" when they are equal.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
  if (a == b) return "";
  const auto join = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (!b.contains(key)) return join(key);
      const std::string inner = first_difference(value, b[key], join(key));
      if (!inner.empty()) return inner;
    }
    for (const auto& [key, value] : b.items())
      if (!a.contains(key)) return join(key);
  }
  if (a.is_array() && b.is_array() && a.size() == b.size())
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string inner = first_difference(a[i], b[i], join(std::to_string(i)));
      if (!inner.empty()) return inner;
    }
  return path.empty() ? "the whole request" : path;
}

}  // namespace

std::vector<nlohmann::json> join_slices(const std::vector<SliceFile>& slices, std::size_t total,
                                        const std::string& command, const std::string& item,
                                        const std::string& request_kind) {
  if (slices.empty()) throw Error(command + ": no input files");
  const SliceFile& first = slices.front();
  std::map<std::size_t, std::pair<const nlohmann::json*, const std::string*>> placed;
  for (const auto& s : slices) {
    if (s.request != first.request)
      throw Error(command + ": " + s.file + " comes from another " + request_kind + " than " + first.file + " (" +
                  first_difference(first.request, s.request, "") + " differs)");
    if (s.positions.size() != s.items.size())
      throw Error(command + ": " + s.file + " holds " + std::to_string(s.items.size()) + " " + item + "s where its slice has " +
                  std::to_string(s.positions.size()));
    for (std::size_t k = 0; k < s.items.size(); ++k) {
      const std::size_t at = s.positions[k];
      if (at >= total)
        throw Error(command + ": " + s.file + ": " + item + " " + std::to_string(at) + " is outside the whole (" +
                    std::to_string(total) + " " + item + "s)");
      const auto [it, fresh] = placed.emplace(at, std::make_pair(&s.items[k], &s.file));
      if (!fresh)
        throw Error(command + ": " + item + " " + std::to_string(at) + " appears in more than one input (" +
                    *it->second.second + " and " + s.file + "); give each slice once");
    }
  }
  if (placed.size() != total) {
    std::string missing;
    int shown = 0;
    for (std::size_t i = 0; i < total && shown < 10; ++i)
      if (!placed.count(i)) {
        missing += (missing.empty() ? "" : ", ") + std::to_string(i);
        ++shown;
      }
    throw Error(command + ": " + std::to_string(total - placed.size()) + " of " + std::to_string(total) + " " + item +
                "s are missing (" + item + " " + missing + (total - placed.size() > 10 ? ", ..." : "") +
                "); give every slice");
  }
  std::vector<nlohmann::json> out;
  out.reserve(total);
  for (const auto& [at, entry] : placed) out.push_back(*entry.first);
  return out;
}

std::optional<Shard> recorded_shard(const nlohmann::json& header, const std::string& file,
                                    const std::string& command) {
  if (!header.is_object() || !header.contains("shard")) return std::nullopt;
  const nlohmann::json& text = header["shard"];
  try {
    if (text.is_string()) return parse_shard(text.get<std::string>());
  } catch (const Error&) {
  }
  throw Error(command + ": " + file + ": its \"shard\" is " + text.dump() +
              ", not \"I/N\" with 1 <= I <= N (a file of `--shard I/N`?)");
}

std::vector<std::size_t> shard_positions(std::size_t units, std::size_t per_unit, const std::optional<Shard>& shard) {
  std::vector<std::size_t> out;
  for (std::size_t u = 0; u < units; ++u)
    if (!shard || in_shard(u, *shard))
      for (std::size_t k = 0; k < per_unit; ++k) out.push_back(u * per_unit + k);
  return out;
}

nlohmann::json merge_slice_files(const std::vector<nlohmann::json>& docs, const std::vector<std::string>& files,
                                 const SliceKind& kind,
                                 const std::function<SliceLayout(const nlohmann::json& request)>& layout) {
  std::vector<SliceFile> parts;
  std::size_t total = 0;
  for (std::size_t i = 0; i < docs.size(); ++i) {
    const nlohmann::json& doc = docs[i];
    SliceFile part;
    part.file = i < files.size() ? files[i] : "input " + std::to_string(i + 1);
    if (!doc.is_object() || !doc.contains(kind.header) || !doc[kind.header].is_object() || !doc.contains(kind.items) ||
        !doc[kind.items].is_array())
      throw Error(kind.command + ": " + part.file + ": not the JSON of `haptic " + kind.header + " --json` (no \"" +
                  kind.header + "\" or no \"" + kind.items + "\")");
    const nlohmann::json& header = doc[kind.header];
    SliceLayout l;
    try {
      l = layout(header);
    } catch (const Error& e) {
      throw Error(kind.command + ": " + part.file + ": " + e.what());
    }
    const auto shard = recorded_shard(header, part.file, kind.command);
    part.request = header;
    part.request.erase("shard");
    part.positions = shard_positions(l.units, l.per_unit, shard);
    total = l.units * l.per_unit;
    const nlohmann::json& items = doc[kind.items];
    for (std::size_t k = 0; k < items.size(); ++k) {
      if (k < part.positions.size()) {
        const std::string expected = l.misplaced(part.positions[k], items[k]);
        if (!expected.empty())
          throw Error(kind.command + ": " + part.file + ": " + kind.item + " " + std::to_string(k) + " is not " +
                      expected + " that its slice holds there (was the file edited?)");
      }
      part.items.push_back(items[k]);
    }
    parts.push_back(std::move(part));
  }
  if (parts.empty()) throw Error(kind.command + ": no input files");
  nlohmann::json joined = join_slices(parts, total, kind.command, kind.item, kind.request_kind);
  return {{kind.header, parts.front().request}, {kind.items, std::move(joined)}};
}

}  // namespace haptic::bench
