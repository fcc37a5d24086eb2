#include "haptic/bench/metrics/early_verdict.hpp"

namespace haptic::bench {

std::optional<RunVerdict> unstable_before_end(const ContactTrace& prefix, const MetricsContext& ctx,
                                              const MetricsOptions& o) {
  const std::size_t n = prefix.size();
  // Without a segment on every tick the run is one phase to its end.
  if (n == 0 || prefix.operator_segment.size() != n) return std::nullopt;
  // Inside a hold segment the last phase is still open.
  if (ctx.hold_segments.count(prefix.operator_segment.back()) > 0) return std::nullopt;
  RunVerdict v = judge_run(prefix, ctx, o);
  if (v.stable()) return std::nullopt;
  return v;
}

}  // namespace haptic::bench
