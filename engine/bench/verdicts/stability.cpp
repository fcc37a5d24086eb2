#include "haptic/bench/statistics.hpp"
#include "haptic/bench/verdicts/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "haptic/bench/metrics/least_squares.hpp"

namespace haptic::bench {

const char* to_string(Instability kind) {
  switch (kind) {
    case Instability::none: return "none";
    case Instability::growing: return "growing";
    case Instability::limit_cycle: return "limit_cycle";
    case Instability::bouncing: return "bouncing";
    case Instability::force_chatter: return "force_chatter";
    case Instability::fault: return "fault";
  }
  return "?";
}

namespace {

// Peak-to-peak of the residual after removing the least-squares parabola of
// the block: the operator's voluntary motion (below a few Hz: a ramp and
// its curvature over 0.1 s) goes, an oscillation of 10 Hz or more (a period
// or more per block, which a parabola cannot follow) stays, give or take the
// part of its extremes the parabola takes up (up to 15 % for 4 periods).
double detrended_peak_to_peak(std::span<const double> t, std::span<const double> y, std::size_t begin,
                              std::size_t end) {
  // Centred, scaled time for a well-conditioned normal system.
  const double t0 = 0.5 * (t[begin] + t[end - 1]), h = std::max(0.5 * (t[end - 1] - t[begin]), 1e-12);
  double s[5] = {0, 0, 0, 0, 0}, r[3] = {0, 0, 0};
  for (std::size_t i = begin; i < end; ++i) {
    const double u = (t[i] - t0) / h;
    double p = 1;
    for (int k = 0; k < 5; ++k, p *= u) s[k] += p;
    r[0] += y[i], r[1] += u * y[i], r[2] += u * u * y[i];
  }
  // [s0 s1 s2; s1 s2 s3; s2 s3 s4] c = r by Cramer's rule.
  const auto det3 = [](double a, double b, double c, double d, double e, double f, double g, double hh, double i) {
    return a * (e * i - f * hh) - b * (d * i - f * g) + c * (d * hh - e * g);
  };
  const double d = det3(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
  double c0 = r[0] / s[0], c1 = 0, c2 = 0;
  if (std::abs(d) > 1e-12 * std::abs(s[0] * s[2] * s[4])) {
    c0 = det3(r[0], s[1], s[2], r[1], s[2], s[3], r[2], s[3], s[4]) / d;
    c1 = det3(s[0], r[0], s[2], s[1], r[1], s[3], s[2], r[2], s[4]) / d;
    c2 = det3(s[0], s[1], r[0], s[1], s[2], r[1], s[2], s[3], r[2]) / d;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = begin; i < end; ++i) {
    const double u = (t[i] - t0) / h;
    const double residual = y[i] - (c0 + c1 * u + c2 * u * u);
    lo = std::min(lo, residual);
    hi = std::max(hi, residual);
  }
  return hi - lo;
}

struct Block {
  std::size_t begin, end;
};

// Consecutive blocks of `length` seconds with at least 4 samples in [begin, end).
std::vector<Block> blocks_of(std::span<const double> t, std::size_t begin, std::size_t end, double length) {
  std::vector<Block> out;
  if (end <= begin) return out;
  std::size_t i = begin;
  const double t0 = t[begin];
  for (std::size_t k = 0;; ++k) {
    const double lo = t0 + static_cast<double>(k) * length, hi = lo + length;
    if (hi > t[end - 1] + 1e-12 * std::abs(hi) + 1e-12) break;
    std::size_t j = i;
    while (j < end && t[j] < hi) ++j;
    if (j - i >= 4) out.push_back({i, j});  // a parabola through 3 samples leaves nothing
    i = j;
  }
  return out;
}



double mean_of(const std::vector<double>& v, std::size_t a, std::size_t b) {
  double s = 0;
  for (std::size_t k = a; k < b; ++k) s += v[k];
  return b > a ? s / static_cast<double>(b - a) : 0.0;
}


}  // namespace

double first_contact_time(std::span<const double> time_s, std::span<const double> in_contact) {
  for (std::size_t i = 0; i < std::min(time_s.size(), in_contact.size()); ++i)
    if (in_contact[i] >= 0.5) return time_s[i];
  return std::numeric_limits<double>::infinity();
}

StabilityResult classify_stability(const ContactSignals& s, double t_begin_s, double t_end_s,
                                   const StabilityOptions& o) {
  const std::span<const double> t = s.time_s, y = s.position_m;
  const std::size_t n = t.size();
  if (y.size() != n || (!s.in_contact.empty() && s.in_contact.size() != n) ||
      (!s.vibration_N.empty() && s.vibration_N.size() != n) || (!s.segment.empty() && s.segment.size() != n))
    throw std::invalid_argument("classify_stability: time, position, contact and vibration series differ in length");
  std::size_t begin = 0, end = n;
  while (begin < end && t[begin] < t_begin_s) ++begin;
  while (end > begin && t[end - 1] > t_end_s) --end;
  if (end - begin < 6) throw std::invalid_argument("classify_stability: the window holds fewer than 6 samples");
  const double t_first = t[begin], t_last = t[end - 1];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double q = o.encoder_step_m;
  const double floor = std::max(o.noise_floor_counts * q, o.noise_floor_m);
  const double limit = std::max(o.max_peak_to_peak_counts * q, o.min_peak_to_peak_m);
  const double min_height = std::max(o.min_flight_height_counts * q, o.min_flight_height_m);
  const bool force = !s.vibration_N.empty();

  StabilityResult r;
  std::ostringstream why;
  why.precision(3);

  // 1-2. Flights and whether they die out.
  std::vector<char> flying(end - begin, 0);
  std::size_t settled_from = begin;  // first sample after the last bounce
  if (!s.in_contact.empty()) {
    for (std::size_t i = begin; i < end;) {
      if (s.in_contact[i] >= 0.5) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j < end && s.in_contact[j] < 0.5) ++j;
      r.samples_out_of_contact += j - i;
      const double y0 = y[i > begin ? i - 1 : i];
      double h = 0;
      for (std::size_t k = i; k < j; ++k) h = std::max(h, std::abs(y[k] - y0));
      if (h >= min_height) {
        // Speeds at lift-off and landing: slopes over a few samples at the
        // flight's ends (at most a third of it).
        const std::size_t edge = std::clamp<std::size_t>((j - i) / 3, 2, 5);
        const double out_speed = j - i >= 4 ? std::abs(least_squares_slope(t, y, i, i + edge)) : 0.0;
        const double in_speed = j - i >= 4 ? std::abs(least_squares_slope(t, y, j - edge, j)) : 0.0;
        r.flights.push_back({t[i], j < end ? t[j] : t_last, h, j < end, out_speed, in_speed});
        for (std::size_t k = i; k < j; ++k) flying[k - begin] = 1;
        settled_from = j;
      }
      i = j;
    }
  }
  const std::size_t nf = r.flights.size();
  bool bouncing = false;
  if (nf > 0) {
    const Flight& last = r.flights.back();
    r.bounces_ended = last.returned && t_last - last.end_s >= o.settled_min_s - 1e-9;
    // Ended by themselves: the operator did the same thing (one script
    // segment) from the first flight until contact had held settled_min_s.
    r.bounces_ended_unaided = r.bounces_ended;
    if (r.bounces_ended && !s.segment.empty()) {
      std::size_t a = begin, b = begin;
      while (a < end && t[a] < r.flights.front().begin_s) ++a;
      while (b < end && t[b] <= last.end_s + o.settled_min_s) ++b;
      for (std::size_t k = a; k < b; ++k) r.bounces_ended_unaided = r.bounces_ended_unaided && s.segment[k] == s.segment[a];
    }
    // A short sequence (< 6 flights) that ended is an impact transient
    // whatever the operator did; a long one only if it ended by itself.
    // Otherwise the bounces decay when each contact gives back less speed
    // than it received (median restitution < 1: the contact dissipates, as
    // a wall below the passivity bound does) and their heights fall: six or
    // more by growth_limit from each third of the flights to the next, fewer
    // from the first to the last; a single flight when it came back.
    std::vector<double> h, e;
    for (std::size_t k = 0; k < nf; ++k) {
      h.push_back(r.flights[k].height_m);
      if (k > 0 && r.flights[k - 1].landing_speed > 0 && r.flights[k].lift_off_speed > 0)
        e.push_back(r.flights[k].lift_off_speed / r.flights[k - 1].landing_speed);
    }
    r.bounce_restitution = median(e);
    // NaN (unmeasured) counts as dissipative.
    const bool dissipative = !(r.bounce_restitution >= o.max_dissipative_restitution);
    const std::size_t third = std::max<std::size_t>(1, nf / 3);
    const double first = mean_of(h, 0, third), final = mean_of(h, nf - third, nf);
    r.bounce_height_ratio = nf >= 2 ? final / std::max(first, 1e-300) : 0.0;
    bool decaying = nf >= 6 ? r.bounces_ended_unaided : r.bounces_ended;
    if (nf >= 6) {
      const double middle = mean_of(h, third, nf - third);
      r.bounce_decay_early = middle / std::max(first, 1e-300);
      r.bounce_decay_late = final / std::max(middle, 1e-300);
      decaying = decaying || (dissipative && middle * o.growth_limit < first && final * o.growth_limit < middle);
    } else {
      decaying = decaying || (dissipative && nf >= 2 && final * o.growth_limit < first) || (nf == 1 && last.returned);
    }
    bouncing = !decaying;
  }

  // 3-4. The settled contact's envelope.
  const double settled_t = (settled_from < end ? t[settled_from] : t_last) + o.settle_s;
  std::size_t sb = settled_from;
  while (sb < end && t[sb] < settled_t) ++sb;
  r.settled_begin_s = sb < end ? t[sb] : t_last;
  bool growing = false, sustained = false;
  if (end > sb && end - sb >= 9) {
    const double span = t_last - t[sb];
    const auto blocks = blocks_of(t, sb, end, std::min(o.block_s, span / 3.0));
    if (blocks.size() >= 3) {
      std::vector<double> env;
      for (const auto& b : blocks) env.push_back(detrended_peak_to_peak(t, y, b.begin, b.end));
      r.blocks = env.size();
      const std::size_t third = std::max<std::size_t>(1, env.size() / 3);
      r.first_envelope_m = mean_of(env, 0, third);
      r.last_envelope_m = mean_of(env, env.size() - third, env.size());
      r.peak_to_peak_m = *std::max_element(env.end() - static_cast<std::ptrdiff_t>(third), env.end());
      r.peak_to_peak_counts = q > 0 ? r.peak_to_peak_m / q : 0.0;
      r.growth = std::max(r.last_envelope_m, floor) / std::max(r.first_envelope_m, floor);
      // Growing to at least half the limit: an envelope that grows from one
      // count to two is the operator's motion changing, not an instability.
      growing = r.growth > o.growth_limit && r.last_envelope_m > std::max(2.0 * floor, 0.5 * limit);
      sustained = r.peak_to_peak_m > limit && r.growth >= 1.0 / o.growth_limit;
    }
  }
  // 5. Felt vibration: the loudest chatter_min_s of the settled contact.
  // Force chatter: a stretch of blocks louder than chatter_N that lasts
  // chatter_min_s, unless it is the impact ringing down (it starts with the
  // settled contact and its rms falls from third to third).
  bool chatter = false;
  r.felt_vibration_N = nan;
  if (force && end > sb) {
    const auto blocks = blocks_of(t, sb, end, o.block_s);
    std::vector<double> ms;  // mean square per block
    for (const auto& b : blocks) ms.push_back(std::pow(band_rms(s.vibration_N, b.begin, b.end), 2));
    const std::size_t m = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(o.chatter_min_s / o.block_s)));
    if (ms.size() < m) {
      r.felt_vibration_N = band_rms(s.vibration_N, sb, end);
    } else {
      r.felt_vibration_N = 0;
      for (std::size_t k = 0; k + m <= ms.size(); ++k)
        r.felt_vibration_N = std::max(r.felt_vibration_N, std::sqrt(mean_of(ms, k, k + m)));
    }
    const double loud = o.chatter_N * o.chatter_N;
    for (std::size_t k = 0; k < ms.size() && !chatter;) {
      if (ms[k] <= loud) {
        ++k;
        continue;
      }
      std::size_t j = k;
      while (j < ms.size() && ms[j] > loud) ++j;
      if (j - k >= m) {
        // The impact ringing down: the stretch starts with the settled
        // contact (within settle_s), its rms falls from the first to the last
        // third, and the operator does the same thing throughout (a buzz that
        // goes on once the operator drags or presses is not the impact's).
        bool ringing_down = false;
        if (t[blocks[k].begin] <= t[sb] + o.settle_s + 1e-9 && j - k >= 3) {
          const std::size_t third = (j - k) / 3;
          const double first = mean_of(ms, k, k + third), last = mean_of(ms, j - third, j);
          ringing_down = last * o.growth_limit * o.growth_limit < first;
          for (std::size_t i = blocks[k].begin; ringing_down && !s.segment.empty() && i < blocks[j - 1].end; ++i)
            ringing_down = s.segment[i] == s.segment[blocks[k].begin];
        }
        if (!ringing_down) {
          chatter = true;
          r.chatter_begin_s = t[blocks[k].begin];
          r.chatter_end_s = t[blocks[j - 1].end - 1];
        }
      }
      k = j;
    }
  }

  // 6. Settling time over the whole phase.
  {
    const auto blocks = blocks_of(t, begin, end, o.block_s);
    double loud_until = t_first;
    bool last_loud = false;
    for (const auto& b : blocks) {
      bool loud = detrended_peak_to_peak(t, y, b.begin, b.end) > limit;
      if (force && band_rms(s.vibration_N, b.begin, b.end) > o.settle_N) loud = true;
      for (std::size_t k = b.begin; k < b.end && !loud; ++k) loud = flying[k - begin] != 0;
      if (loud) loud_until = t[b.end - 1];
      last_loud = loud;
    }
    r.settling_time_s = last_loud ? nan : loud_until - t_first;
  }

  const auto flights_text = [&] {
    std::ostringstream f;
    f.precision(3);
    f << nf << " bounce" << (nf == 1 ? "" : "s") << " (heights " << r.flights.front().height_m * 1e3;
    if (nf > 1) f << " ... " << r.flights.back().height_m * 1e3;
    f << " mm, the last back at " << r.flights.back().end_s << " s)";
    return f.str();
  };
  if (bouncing) {
    r.kind = Instability::bouncing;
    why << "bouncing: " << flights_text() << ", ";
    if (nf == 1) why << "still in flight at the end";
    else if (r.bounce_restitution >= o.max_dissipative_restitution)
      why << "each contact gives back the speed it gets (median restitution " << r.bounce_restitution << ")";
    else why << "heights not decaying " << (nf >= 6 ? "from third to third " : "") << "(last / first " << r.bounce_height_ratio << ")";
    if (r.bounces_ended) why << ", until the operator changed what it did";
  } else if (growing) {
    r.kind = Instability::growing;
    why << "growing oscillation: envelope ratio " << r.growth << " > " << o.growth_limit << ", peak-to-peak "
        << r.peak_to_peak_m * 1e3 << " mm";
  } else if (sustained) {
    r.kind = Instability::limit_cycle;
    why << "limit cycle: peak-to-peak " << r.peak_to_peak_m * 1e3 << " mm > limit " << limit * 1e3
        << " mm, envelope ratio " << r.growth;
  } else if (chatter) {
    r.kind = Instability::force_chatter;
    why << "force chatter: felt vibration " << r.felt_vibration_N << " N rms, above " << o.chatter_N << " N from "
        << r.chatter_begin_s << " s to " << r.chatter_end_s << " s, while the position stays within "
        << r.peak_to_peak_m * 1e3 << " mm";
  } else {
    why << "peak-to-peak " << r.peak_to_peak_m * 1e3 << " mm (limit " << limit * 1e3 << " mm), envelope ratio "
        << r.growth;
    if (force) why << ", felt vibration " << r.felt_vibration_N << " N rms";
    if (nf > 0) why << "; " << flights_text() << (r.bounces_ended ? " that died out" : " decaying");
    if (nf >= 2 && !std::isnan(r.bounce_restitution)) why << ", median restitution " << r.bounce_restitution;
    if (r.blocks == 0) why << "; settled contact too short to judge its oscillation";
  }
  r.reason = why.str();
  return r;
}

}  // namespace haptic::bench
