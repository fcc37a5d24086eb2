#include "haptic/bench/statistics.hpp"
#include "haptic/bench/metrics/displayed_stiffness.hpp"

#include <cmath>
#include <limits>

#include "haptic/bench/metrics/felt_vibration.hpp"
#include "haptic/bench/metrics/least_squares.hpp"

namespace haptic::bench {

std::vector<PathStiffness> path_stiffness(const ContactTrace& trace, std::span<const PressingPath> paths,
                                          const DisplayedStiffnessOptions& options) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double min_depth = options.min_depth_m > 0.0 ? options.min_depth_m
                           : trace.encoder_step_m > 0.0 ? 2.0 * trace.encoder_step_m
                                                        : 20e-6;
  const bool axes = !trace.normal_x.empty() && !trace.force_x_N.empty();
  // Filtered within each contact episode only (NaN outside cuts the runs),
  // so that a spring's f = K e stays exact.
  std::vector<double> f = trace.force_N, e = trace.penetration_m;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (trace.touching[i] < 0.5) f[i] = e[i] = nan;
  const std::vector<double> f_k = kinesthetic_part(f, trace.period_s, options.kinesthetic_Hz);
  const std::vector<double> e_k = kinesthetic_part(e, trace.period_s, options.kinesthetic_Hz);
  std::vector<PathStiffness> out;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const PressingPath& p = paths[k];
    const double e = trace.penetration_m[p.end];
    // Deep enough in the raw and in the kinesthetic penetration (a one-sample
    // excursion to the deepest count is not a press).
    if (!(e >= min_depth - 1e-12) || !(e_k[p.end] >= min_depth - 1e-12) || trace.saturated[p.end] >= 0.5) continue;
    PathStiffness s;
    s.path = k;
    s.end = p.end;
    s.object = p.object;
    // Kinesthetic force over kinesthetic penetration at the deepest sample:
    // a one-sample spike of a passivity controller enters it through the
    // low-pass's impulse response, a few per cent of its height.
    s.secant_N_per_m = f_k[p.end] / e_k[p.end];
    s.slope_N_per_m = least_squares_slope(trace.penetration_m, trace.force_N, p.begin, p.end + 1, trace.saturated);
    for (int a = 0; a < 3; ++a) {
      s.axis_N_per_m[a] = nan;
      if (!axes) continue;
      const double n = (a == 0 ? trace.normal_x : a == 1 ? trace.normal_y : trace.normal_z)[p.end];
      const double fa = (a == 0 ? trace.force_x_N : a == 1 ? trace.force_y_N : trace.force_z_N)[p.end];
      if (std::abs(n) >= 0.3) s.axis_N_per_m[a] = fa / (e * n);
    }
    out.push_back(s);
  }
  return out;
}

namespace {
template <class Get>
double last_median(std::span<const PathStiffness> paths, int object, std::size_t count, Get get) {
  std::vector<double> v;
  for (std::size_t k = paths.size(); k-- > 0 && v.size() < count;)
    if (object < 0 || paths[k].object == object) v.push_back(get(paths[k]));
  return median(v);
}
}  // namespace

double displayed_stiffness(std::span<const PathStiffness> paths, int object, std::size_t summary_paths) {
  return last_median(paths, object, summary_paths, [](const PathStiffness& p) { return p.secant_N_per_m; });
}

double displayed_stiffness_slope(std::span<const PathStiffness> paths, int object, std::size_t summary_paths) {
  return last_median(paths, object, summary_paths, [](const PathStiffness& p) { return p.slope_N_per_m; });
}

double displayed_stiffness_axis(std::span<const PathStiffness> paths, int axis, std::size_t summary_paths) {
  std::vector<double> v;
  for (std::size_t k = paths.size(); k-- > 0 && v.size() < summary_paths;)
    if (std::isfinite(paths[k].axis_N_per_m[axis])) v.push_back(paths[k].axis_N_per_m[axis]);
  return median(v);
}

}  // namespace haptic::bench
