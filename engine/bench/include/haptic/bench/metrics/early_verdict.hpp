#pragma once
// A run's stability verdict known before the run ends, so that a run found
// unstable need not be simulated to its end (the Z-width search's early stop).
//
// Why the verdict of the prefix is the verdict of the whole run (judge_run):
//  - the verdict is that of the first unstable contact phase, in time order
//    (judge_phases), and each phase is judged on the samples of its own
//    window only (classify_stability reads t, y, contact, band force and
//    segment inside [t_begin, t_end], and no sample after t_end);
//  - the band force is a causal filter (band_force: each value from the
//    forces up to its tick), so its values inside a window do not depend on
//    what comes after it;
//  - a phase is a maximal run of ticks in the hold segments, from its first
//    touching tick to its last tick (contact_phases): once the prefix ends on
//    a tick outside the hold segments, every phase of the prefix is closed,
//    and it is a phase of the whole run with the same window.
// So when the prefix ends outside the hold segments and one of its phases is
// unstable, the whole run is unstable with that phase's kind and reason,
// whatever follows. (A fault of the engine later would still make it
// unstable; simulate() then reports the fault as the reason instead.)
// The premise: the operator's segment is known for every tick of the run
// (a scripted hand always reports one; other operators never do).
#include <optional>

#include "haptic/bench/metrics/contact_trace.hpp"
#include "haptic/bench/metrics/run_metrics.hpp"
#include "haptic/bench/verdicts/verdict.hpp"

namespace haptic::bench {

// judge_run(prefix) when it is already the whole run's verdict and unstable
// (the conditions above); nullopt while the verdict can still change or the
// closed phases are stable.
std::optional<RunVerdict> unstable_before_end(const ContactTrace& prefix, const MetricsContext& context,
                                              const MetricsOptions& options = {});

}  // namespace haptic::bench
