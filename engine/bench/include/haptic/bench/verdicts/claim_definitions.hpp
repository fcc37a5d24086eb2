#pragma once
// What each of the seed paper's claims means, measured: one definition per
// kind of claim, with the seed's own words, where they stand, the measure
// that reads them, why that measure, and the mechanism where the claim
// fails for most hands (docs/mechanisms.md). A scene's "_claims" rows name a
// definition and a cell; docs/claims.md is this table, printed by
// `haptic claims definitions`.
#include <span>
#include <string>

namespace haptic::bench {

enum class ClaimTest {
  stable,       // every run stable, within the device's limits
  unstable,     // no run stable
  near,         // |value - target| <= tolerance * target
  at_most,      // value <= target
  at_least,     // value >= target
  ranked,       // per-object values rise with the objects' desired stiffness, each step above a Weber fraction
  only_family,  // the stabilizers that display >= target on both measures are some of the named family, and some
};

struct ClaimDefinition {
  const char* id;
  const char* title;       // short, for the table: "first-touch H_R = k_de"
  const char* seed_words;  // a short quote
  const char* where;       // section and figure
  const char* metric;      // the run record's field it reads (a row may name another, e.g. an axis)
  ClaimTest test;
  const char* measure;     // what that field is, in one line
  const char* why;         // why this measure reads the words
  const char* mechanism;   // where it fails for most hands: the mechanism, in one line ("" when it holds)
};

std::span<const ClaimDefinition> claim_definitions();
// The definition `id`; throws Error naming `where`, with "did you mean".
const ClaimDefinition& claim_definition(const std::string& id, const std::string& where);

// The compliance discrimination threshold a ranking is judged by: adjacent
// walls count as told apart only when their measured values differ by more
// than this Weber fraction. A stylus gives no skin deformation cue, so the
// force/displacement figure applies: 22 % (Tan et al. 1995); with skin cues
// 15 % (Bergmann Tiest & Kappers 2009, whose thresholds trebled without
// them). docs/claims.md.
inline constexpr double kStiffnessWeberFraction = 0.22;

// The markdown table of every definition (docs/claims.md).
std::string claim_definitions_markdown();

}  // namespace haptic::bench
