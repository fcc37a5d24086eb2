#pragma once
// Z-width (Colgate & Brown 1994), automated: for each device profile,
// stabilizer and virtual damping B, the largest wall stiffness K rendered
// stably for at least min_stable_fraction of an operator population
// (operator_population.hpp, samples 1 .. operators, presses scaled to each
// device's continuous force), found by bisection in log K, with the
// displayed stiffness the population felt there. The stable (K, B) region
// is the set below K_max(B). A K reads its samples from the one found
// unstable at the lowest K so far up, so that an unstable K is decided
// after fewer runs (the verdicts do not depend on the order). A run stops once it is known unstable
// (early_verdict.hpp) and idle threads run the next samples of the searches
// still going; neither changes a figure or the runs counted.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haptic/bench/runner/run_matrix.hpp"
#include "haptic/registry.hpp"

namespace haptic::bench {

struct ZWidthOptions {
  std::vector<std::string> stabilizers;  // labels (settings may map them to plugins)
  std::vector<std::string> devices;      // profiles; empty = the scene's
  std::vector<double> damping{0.0};      // virtual damping B of every object, N*s/m
  int operators = 20;                    // population samples per K
  double min_stable_fraction = 0.95;     // K is stable when at least this share of them is
  double k_min_N_per_m = 100.0, k_max_N_per_m = 50000.0;
  int steps = 8;                         // bisection steps in log K (ratio (k_max/k_min)^(1/2^steps))
  double duration_s = 0;                 // 0 = the scene's
  std::vector<std::string> overrides;
  nlohmann::json settings = nlohmann::json::object();
  int jobs = 1;
  bool progress = false;
  // Slice I of N: only the (profile, stabilizer) pairs p (profile-major,
  // p = profile * stabilizers + stabilizer) with in_shard(p), every damping B of each.
  std::optional<Shard> shard;
};

struct ZWidthCell {
  std::string device, stabilizer;
  double damping_N_s_per_m = 0;
  double k_stable_N_per_m = 0;    // largest K found stable (NaN when even k_min is not)
  double k_unstable_N_per_m = 0;  // smallest K found unstable (NaN when even k_max is stable)
  double passivity_bound_N_per_m = 0;  // Colgate: 2 (b_m - |B|) / T (0 when b_m unknown)
  // Displayed stiffness over the population at K_max: median and quartiles (NaN when none).
  double displayed_median_N_per_m = 0, displayed_q1_N_per_m = 0, displayed_q3_N_per_m = 0;
  int runs = 0;
  std::string note;  // why the bracket's unstable end was unstable (its first failing sample, in the reading order)
};

std::vector<ZWidthCell> zwidth(const std::filesystem::path& scene, PluginRegistry& registry,
                               const ZWidthOptions& options);

// {"zwidth": {the request: scene, profiles, stabilizers, damping, search; "shard" in a slice}, "cells": [...]}.
nlohmann::json zwidth_json(const std::vector<ZWidthCell>& cells, const ZWidthOptions& options,
                           const std::filesystem::path& scene);
// The JSON of `zwidth --shard` slices (files[i] names slices[i] in messages)
// joined into the unsplit run's JSON, byte for byte (slice_merge.hpp). Throws
// Error naming the file: another scene or options, a pair twice or missing.
nlohmann::json merge_zwidth(const std::vector<nlohmann::json>& slices, const std::vector<std::string>& files);
std::string zwidth_table(const std::vector<ZWidthCell>& cells);
// Per device: with one B, a bar per stabilizer (K_max with its bracket, a
// censored search drawn as a bound: ">= K_max" at the search top, "< K_min"
// at its bottom) and the stiffness the hands felt beside it; with several B,
// K_max against B, a line per stabilizer. In each of `formats` ("png", "svg").
std::vector<std::filesystem::path> zwidth_plots(const std::vector<ZWidthCell>& cells, const std::filesystem::path& dir,
                                                const ZWidthOptions& options, const std::vector<std::string>& formats);

}  // namespace haptic::bench
