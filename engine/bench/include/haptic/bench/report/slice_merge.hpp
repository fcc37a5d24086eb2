#pragma once
// Joining the JSON files of --shard slices (bench runs, Z-width cells, map
// points) back into the unsplit run's order. The slices must come from one
// request (the same scene and options), and every item of the whole must be
// in exactly one of them; each complaint names the file.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/runner/run_matrix.hpp"

namespace haptic::bench {

struct SliceFile {
  std::string file;                    // as named in messages
  nlohmann::json request;              // what every slice of one run shares (without its shard)
  std::vector<std::size_t> positions;  // where each of `items` goes in the whole
  std::vector<nlohmann::json> items;
};

// The items of every slice in the whole's order, `total` of them.
// `command` ("zwidth merge") and `item` ("cell") name them in messages;
// `request_kind` ("Z-width request") says what differs between two files.
// Throws Error.
std::vector<nlohmann::json> join_slices(const std::vector<SliceFile>& slices, std::size_t total,
                                        const std::string& command, const std::string& item,
                                        const std::string& request_kind);

// The "shard" entry ("I/N") of a slice's header; nullopt when there is none
// (an unsplit run). A malformed one is an Error naming `file`.
std::optional<Shard> recorded_shard(const nlohmann::json& header, const std::string& file,
                                    const std::string& command);

// Positions in the whole of the items of `shard` (the whole when nullopt),
// for a whole of `units` units of `per_unit` consecutive items each.
std::vector<std::size_t> shard_positions(std::size_t units, std::size_t per_unit, const std::optional<Shard>& shard);

// A kind of slice file: {HEADER: {the request..., "shard": "I/N"}, ITEMS: [...]}.
struct SliceKind {
  std::string command;       // "zwidth merge"
  std::string header, items;  // the keys: "zwidth", "cells"
  std::string item;          // "cell"
  std::string request_kind;  // "Z-width request"
};
// How a request lays out the whole: `units` units (what --shard deals out)
// of `per_unit` consecutive items, and what the item at a position must be:
// `misplaced` returns "" when `item` belongs there, else what belongs there.
struct SliceLayout {
  std::size_t units = 0, per_unit = 0;
  std::function<std::string(std::size_t position, const nlohmann::json& item)> misplaced;
};
// Slice files (files[i] names docs[i]) joined into the unsplit run's file,
// byte for byte: its request without "shard", its items in order. `layout`
// reads a request (throwing Error on what it lacks). Throws Error naming the file.
nlohmann::json merge_slice_files(const std::vector<nlohmann::json>& docs, const std::vector<std::string>& files,
                                 const SliceKind& kind,
                                 const std::function<SliceLayout(const nlohmann::json& request)>& layout);

}  // namespace haptic::bench
