#include "haptic/bench/statistics.hpp"
#include "haptic/bench/runner/zwidth.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <numeric>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <thread>

#include "haptic/bench/runner/bench_runner.hpp"
#include "haptic/bench/runner/cell_statistics.hpp"
#include "haptic/bench/runner/parallel_for.hpp"
#include "haptic/bench/report/plots.hpp"
#include "haptic/bench/report/progress_bar.hpp"
#include "haptic/bench/report/slice_merge.hpp"
#include "haptic/bench/report/table.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::bench {

namespace {

// One operator sample's run at one stiffness, reduced to what the search reads.
struct SampleRun {
  std::exception_ptr error;  // the run could not be built or run
  bool stable = true, stopped_early = false;
  double displayed = 0;  // of the whole run unless stopped_early
  std::string reason;    // the whole run's unless stopped_early (a later engine fault would name itself)
  std::string device_model;
  double period_s = 0;
  nlohmann::json device_damping;  // the device's "damping" (null when not given)
};

// What every run of one cell shares (kept alive by the batches that helpers hold).
struct CellScene {
  Scene base;
  std::string stabilizer;
};

SampleRun run_sample(const CellScene& cell, double k, int op, const ZWidthOptions& o, SharedRegistry& shared,
                     bool stop_once_unstable) {
  SampleRun r;
  try {
    RunSpec spec{0, 0, cell.stabilizer, k, 0, op};
    const Scene run_scene = scene_for_run(cell.base, spec, o.settings, shared);
    MetricsOptions reads;
    reads.verdict_and_stiffness_only = true;
    const RunOutcome out = simulate(run_scene, shared, false, reads, o.duration_s, stop_once_unstable);
    r.stable = out.metrics.stable;
    r.stopped_early = out.stopped_early;
    r.displayed = out.metrics.displayed_stiffness;
    r.reason = out.metrics.stability_reason;
    r.device_model = out.device_model;
    r.period_s = out.trace.period_s;
    r.device_damping = run_scene.devices[0].device.config.value("damping", nlohmann::json());
  } catch (...) {
    r.error = std::current_exception();
  }
  return r;
}

// The operator samples 1 .. operators of one stiffness, in the search's
// order (`order[position]` is the sample index, 0-based): claimed position by
// position by the cell that asks (and by idle threads once no cell is left
// to start), read in that order by that cell. A sample claimed past the
// cell's decision is run for nothing and read by no one.
struct Batch {
  std::shared_ptr<const CellScene> cell;
  double k = 0;
  int count = 0;
  std::vector<int> order;
  std::atomic<int> next{0};
  std::vector<SampleRun> results;  // by position
  std::vector<char> done;
  std::mutex mutex;
  std::condition_variable ready;
};

// The batches open for help, and whether any cell is still searching.
struct HelpBoard {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::shared_ptr<Batch>> open;
  std::size_t searching = 0;  // cells started or still to start
};

void run_claimed(Batch& b, int index, const ZWidthOptions& o, SharedRegistry& shared) {
  SampleRun r = run_sample(*b.cell, b.k, b.order[static_cast<std::size_t>(index)] + 1, o, shared, true);
  std::lock_guard lock(b.mutex);
  b.results[index] = std::move(r);
  b.done[index] = 1;
  b.ready.notify_all();
}

// An idle thread: runs unclaimed samples of open batches until no cell is searching.
void help(HelpBoard& board, const ZWidthOptions& o, SharedRegistry& shared) {
  for (;;) {
    std::shared_ptr<Batch> b;
    int index = -1;
    {
      std::unique_lock lock(board.mutex);
      board.changed.wait(lock, [&] {
        if (board.searching == 0) return true;
        for (const auto& open : board.open)
          if (open->next.load() < open->count) return true;
        return false;
      });
      if (board.searching == 0) return;
      for (const auto& open : board.open)
        if ((index = open->next.fetch_add(1)) < open->count) {
          b = open;
          break;
        }
      if (!b) continue;
    }
    run_claimed(*b, index, o, shared);
  }
}

}  // namespace

std::vector<ZWidthCell> zwidth(const std::filesystem::path& file, PluginRegistry& registry, const ZWidthOptions& o) {
  SharedRegistry shared{registry, {}};
  std::vector<std::string> devices = o.devices;
  if (devices.empty()) devices.push_back("");
  struct Task {
    std::size_t device;
    std::string stabilizer;
    double damping;
  };
  std::vector<Task> tasks;
  for (std::size_t d = 0; d < devices.size(); ++d)
    for (std::size_t s = 0; s < o.stabilizers.size(); ++s)
      if (!o.shard || in_shard(d * o.stabilizers.size() + s, *o.shard))
        for (double b : o.damping) tasks.push_back({d, o.stabilizers[s], b});
  std::vector<Scene> bases;
  for (const auto& d : devices) {
    auto ov = o.overrides;
    if (!d.empty()) ov.push_back("device.profile=" + d);
    bases.push_back(load_scene(file, ov));
  }
  std::vector<ZWidthCell> cells(tasks.size());
  ProgressBar progress(tasks.size(), "zwidth", o.progress);
  HelpBoard board;
  board.searching = tasks.size();
  std::atomic<std::size_t> next_cell{0};
  const auto search = [&](std::size_t i) {
      const Task& t = tasks[i];
      auto cell_scene = std::make_shared<CellScene>(CellScene{bases[t.device], t.stabilizer});
      for (auto& obj : cell_scene->base.objects) obj.material.damping_N_s_per_m = t.damping;
      ZWidthCell& c = cells[i];
      c.stabilizer = t.stabilizer;
      c.damping_N_s_per_m = t.damping;
      // Stable for at least min_stable_fraction of the population at
      // stiffness k? Samples 1 .. operators (all drawn, so every press is
      // scaled to this device's continuous force), read in order; stops once
      // too many fail. A run is stopped once it is known to be unstable
      // (early_verdict.hpp): its verdict is exact, while its displayed
      // stiffness and (should the engine fault later) its reason are not, so
      // those are taken from the whole run, run again, where the result reads them.
      const int allowed = o.operators - static_cast<int>(std::ceil(o.min_stable_fraction * o.operators - 1e-9));
      // Per sample (0-based), the lowest K it was found unstable at so far
      // (infinity: never): a K reads its samples from the lowest such K up
      // (ties and the never-failed in index order), the likeliest to fail
      // first. Whether a K is stable does not depend on the order (all
      // samples are read when it is, more than `allowed` failures decide
      // when it is not); a failing K is decided after fewer runs.
      std::vector<double> failed_at(static_cast<std::size_t>(o.operators), std::numeric_limits<double>::infinity());
      std::vector<double> displayed;  // k_d of the population at the last stable K: K_max's in the end
      std::vector<int> displayed_partial;  // samples of `displayed` stopped early (their k_d is the prefix's)
      double displayed_k = 0;
      std::string first_failure;      // of the last K evaluated
      int first_failure_op = 0;
      bool first_failure_partial = false;
      int note_op = 0;
      double note_k = 0;
      bool note_partial = false;
      auto stable = [&](double k) {
        int failed = 0;
        first_failure.clear();
        first_failure_partial = false;
        std::vector<double> kd(static_cast<std::size_t>(o.operators), std::numeric_limits<double>::quiet_NaN());
        std::vector<int> partial;
        auto b = std::make_shared<Batch>();
        b->cell = cell_scene;
        b->k = k;
        b->count = o.operators;
        b->order.resize(static_cast<std::size_t>(o.operators));
        std::iota(b->order.begin(), b->order.end(), 0);
        std::stable_sort(b->order.begin(), b->order.end(), [&](int x, int y) {
          return failed_at[static_cast<std::size_t>(x)] < failed_at[static_cast<std::size_t>(y)];
        });
        b->results.resize(static_cast<std::size_t>(o.operators));
        b->done.assign(static_cast<std::size_t>(o.operators), 0);
        {
          std::lock_guard lock(board.mutex);
          board.open.push_back(b);
        }
        board.changed.notify_all();
        const auto close = [&] {
          b->next.store(b->count);  // nothing more to claim
          std::lock_guard lock(board.mutex);
          board.open.erase(std::find(board.open.begin(), board.open.end(), b));
        };
        try {
          for (int j = 0; j < o.operators; ++j) {
            for (;;) {
              {
                std::unique_lock lock(b->mutex);
                if (b->done[j]) break;
              }
              if (const int claim = b->next.fetch_add(1); claim < b->count) {
                run_claimed(*b, claim, o, shared);
              } else {
                std::unique_lock lock(b->mutex);
                b->ready.wait(lock, [&] { return b->done[j] != 0; });
                break;
              }
            }
            SampleRun out;
            {
              std::lock_guard lock(b->mutex);
              out = std::move(b->results[j]);
            }
            const int op = b->order[static_cast<std::size_t>(j)] + 1;
            if (out.error) std::rethrow_exception(out.error);
            ++c.runs;
            if (c.device.empty()) {
              c.device = out.device_model;
              // Colgate & Schenkel: b_m > K T / 2 + |B|.
              const double bm = out.device_damping.is_null()
                                    ? std::numeric_limits<double>::quiet_NaN()
                                    : to_si(out.device_damping, "N*s/m", "device.damping");
              c.passivity_bound_N_per_m = std::max(0.0, 2.0 * (bm - std::abs(t.damping)) * (1.0 / out.period_s));
            }
            kd[static_cast<std::size_t>(op - 1)] = out.displayed;
            if (out.stopped_early) partial.push_back(op);
            if (!out.stable) {
              if (failed == 0) {
                first_failure = "operator sample " + std::to_string(op) + ": " + out.reason;
                first_failure_op = op;
                first_failure_partial = out.stopped_early;
              }
              double& lowest = failed_at[static_cast<std::size_t>(op - 1)];
              lowest = std::min(lowest, k);
              if (++failed > allowed) {
                close();
                return false;
              }
            }
          }
        } catch (...) {
          close();
          throw;
        }
        close();
        displayed = kd;
        displayed_partial = partial;
        displayed_k = k;
        return true;
      };
      const auto noted = [&](double k) {
        c.note = first_failure;
        note_op = first_failure_op;
        note_partial = first_failure_partial;
        note_k = k;
      };
      const double nan = std::numeric_limits<double>::quiet_NaN();
      double lo = o.k_min_N_per_m, hi = o.k_max_N_per_m;
      // The note is always the first failing hand of the unstable end of the bracket.
      bool failed_cell = false;
      try {
        if (stable(hi)) {
          c.k_stable_N_per_m = hi;
          c.k_unstable_N_per_m = nan;
        } else {
          noted(hi);
          if (!stable(lo)) {
            c.k_stable_N_per_m = nan;
            c.k_unstable_N_per_m = lo;
            noted(lo);
          } else {
            for (int step = 0; step < o.steps; ++step) {
              const double mid = std::sqrt(lo * hi);
              if (stable(mid)) lo = mid;
              else {
                hi = mid;
                noted(mid);
              }
            }
            c.k_stable_N_per_m = lo;
            c.k_unstable_N_per_m = hi;
          }
        }
      } catch (const std::exception& e) {
        // A run that cannot be built fails this cell, not the process.
        c.k_stable_N_per_m = c.k_unstable_N_per_m = nan;
        c.note = std::string("error: ") + e.what();
        failed_cell = true;
      }
      // What the result reads of a stopped run, from the whole run (not counted again).
      try {
        if (!failed_cell && note_partial) {
          const SampleRun whole = run_sample(*cell_scene, note_k, note_op, o, shared, false);
          if (whole.error) std::rethrow_exception(whole.error);
          c.note = "operator sample " + std::to_string(note_op) + ": " + whole.reason;
        }
        for (const int op : displayed_partial) {
          const SampleRun whole = run_sample(*cell_scene, displayed_k, op, o, shared, false);
          if (whole.error) std::rethrow_exception(whole.error);
          displayed[static_cast<std::size_t>(op - 1)] = whole.displayed;
        }
      } catch (const std::exception& e) {
        c.k_stable_N_per_m = c.k_unstable_N_per_m = nan;
        c.note = std::string("error: ") + e.what();
      }
      const nlohmann::json kd = median_iqr(displayed);
      c.displayed_median_N_per_m = kd["median"].is_number() ? kd["median"].get<double>() : nan;
      c.displayed_q1_N_per_m = kd["iqr"][0].is_number() ? kd["iqr"][0].get<double>() : nan;
      c.displayed_q3_N_per_m = kd["iqr"][1].is_number() ? kd["iqr"][1].get<double>() : nan;
      progress.advance();
  };
  // Each thread searches cells while any is left to start, then helps the
  // cells still searching with their next samples (so that the last long
  // searches do not leave a core idle).
  const int threads = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<std::size_t>(tasks.size(), 1))));
  parallel_for(static_cast<std::size_t>(threads), threads, [&](std::size_t) {
    for (std::size_t i; (i = next_cell.fetch_add(1)) < tasks.size();) {
      try {
        search(i);
      } catch (...) {
        std::lock_guard lock(board.mutex);
        --board.searching;
        board.changed.notify_all();
        throw;
      }
      std::lock_guard lock(board.mutex);
      --board.searching;
      board.changed.notify_all();
    }
    help(board, o, shared);
  });
  progress.finish();
  return cells;
}


nlohmann::json zwidth_json(const std::vector<ZWidthCell>& cells, const ZWidthOptions& o,
                           const std::filesystem::path& scene) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : cells)
    list.push_back({{"device", c.device},
                    {"stabilizer", c.stabilizer},
                    {"virtual_damping", c.damping_N_s_per_m},
                    {"k_max", number_or_null(c.k_stable_N_per_m)},
                    {"k_unstable", number_or_null(c.k_unstable_N_per_m)},
                    {"passivity_bound", number_or_null(c.passivity_bound_N_per_m)},
                    {"displayed_stiffness_at_k_max", {{"median", number_or_null(c.displayed_median_N_per_m)},
                                                      {"iqr", {number_or_null(c.displayed_q1_N_per_m), number_or_null(c.displayed_q3_N_per_m)}}}},
                    {"runs", c.runs},
                    {"unstable_reason", c.note}});
  // The request, so that a merge can tell slices of one run from another's.
  nlohmann::json request = {{"scene", scene.generic_string()},
                            {"stabilizers", o.stabilizers},
                            {"devices", o.devices},
                            {"damping", o.damping},
                            {"duration", o.duration_s > 0 ? nlohmann::json(o.duration_s) : nlohmann::json("scene")},
                            {"overrides", o.overrides},
                            {"operators", o.operators},
                            {"min_stable_fraction", o.min_stable_fraction},
                            {"k_min", o.k_min_N_per_m},
                            {"k_max", o.k_max_N_per_m},
                            {"steps", o.steps}};
  if (o.shard) request["shard"] = std::to_string(o.shard->index) + "/" + std::to_string(o.shard->count);
  return {{"zwidth", request}, {"cells", list}};
}

nlohmann::json merge_zwidth(const std::vector<nlohmann::json>& slices, const std::vector<std::string>& files) {
  // Cells are profile-major, then stabilizer, then B; a unit is a (profile, stabilizer) pair.
  const auto layout = [](const nlohmann::json& request) {
    const auto list = [&](const char* key) -> const nlohmann::json& {
      if (!request.contains(key) || !request[key].is_array()) throw Error(std::string("no zwidth.") + key + " list");
      return request[key];
    };
    const nlohmann::json &stabilizers = list("stabilizers"), &damping = list("damping");
    SliceLayout l;
    l.units = std::max<std::size_t>(1, list("devices").size()) * stabilizers.size();
    l.per_unit = damping.size();
    l.misplaced = [&stabilizers, &damping](std::size_t at, const nlohmann::json& cell) {
      const nlohmann::json& stabilizer = stabilizers[(at / damping.size()) % stabilizers.size()];
      const nlohmann::json& b = damping[at % damping.size()];
      const bool fits = cell.is_object() && cell.value("stabilizer", nlohmann::json()) == stabilizer &&
                        cell.value("virtual_damping", nlohmann::json()) == b;
      return fits ? std::string() : "the " + stabilizer.dump() + " at B = " + b.dump() + " N*s/m";
    };
    return l;
  };
  return merge_slice_files(slices, files, {"zwidth merge", "zwidth", "cells", "cell", "Z-width request"}, layout);
}

std::string zwidth_table(const std::vector<ZWidthCell>& cells) {
  Table t({"device", "stabilizer", "B [N*s/m]", "K_max [N/mm]", "unstable at [N/mm]", "k_d at K_max [N/mm]",
           "2(b_m-B)/T [N/mm]", "runs"});
  for (const auto& c : cells) {
    std::string k = std::isnan(c.k_stable_N_per_m) ? "< " + fixed(c.k_unstable_N_per_m * 1e-3, 2)
                    : std::isnan(c.k_unstable_N_per_m) ? ">= " + fixed(c.k_stable_N_per_m * 1e-3, 2)
                                                       : fixed(c.k_stable_N_per_m * 1e-3, 2);
    // What the population felt at K_max: median [IQR] of the displayed stiffness.
    const std::string kd = std::isnan(c.displayed_median_N_per_m)
                               ? "-"
                               : fixed(c.displayed_median_N_per_m * 1e-3, 2) + " [" +
                                     fixed(c.displayed_q1_N_per_m * 1e-3, 2) + "-" +
                                     fixed(c.displayed_q3_N_per_m * 1e-3, 2) + "]";
    t.add_row({c.device, c.stabilizer, fixed(c.damping_N_s_per_m, 2), k, fixed(c.k_unstable_N_per_m * 1e-3, 2), kd,
               fixed(c.passivity_bound_N_per_m * 1e-3, 2), std::to_string(c.runs)});
  }
  return t.render();
}

std::vector<std::filesystem::path> zwidth_plots(const std::vector<ZWidthCell>& cells, const std::filesystem::path& dir,
                                                const ZWidthOptions& o, const std::vector<std::string>& formats) {
  namespace fs = std::filesystem;
  fs::create_directories(dir / "data");
  std::map<std::string, std::vector<const ZWidthCell*>> by_device;
  for (const auto& c : cells) by_device[c.device].push_back(&c);
  const double lo = o.k_min_N_per_m * 1e-3, hi = o.k_max_N_per_m * 1e-3;
  std::vector<fs::path> made;
  for (const auto& [device, list] : by_device) {
    std::string stem = "zwidth_" + device;
    for (auto& ch : stem)
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    std::vector<std::string> stabs;
    for (auto* c : list)
      if (std::find(stabs.begin(), stabs.end(), c->stabilizer) == stabs.end()) stabs.push_back(c->stabilizer);
    const fs::path data = dir / "data" / (stem + ".dat");
    {
      // A censored search (stable even at K_max, or unstable already at K_min) is no measurement: its own
      // columns, so that it is drawn as a bound and not as a bar of that height.
      std::ofstream d(data);
      d << "# one block per stabilizer, N/mm: B_N_s_per_m K_max K_max_censored_at_search_top K_unstable "
           "below_search_bottom felt_k_d felt_q1 felt_q3 bound_2(b_m-B)/T\n";
      const auto v = [](double x) { return std::isfinite(x) ? x : NAN; };
      for (const auto& s : stabs) {
        d << "# " << s << "\n";
        for (auto* c : list) {
          if (c->stabilizer != s) continue;
          const bool top = std::isnan(c->k_unstable_N_per_m) && std::isfinite(c->k_stable_N_per_m);
          const bool bottom = std::isnan(c->k_stable_N_per_m);
          const double ks = c->k_stable_N_per_m * 1e-3;
          d << c->damping_N_s_per_m << " " << v(top || bottom ? NAN : ks) << " " << v(top ? ks : NAN) << " "
            << v(c->k_unstable_N_per_m * 1e-3) << " " << v(bottom ? lo : NAN) << " "
            << v(c->displayed_median_N_per_m * 1e-3) << " " << v(c->displayed_q1_N_per_m * 1e-3) << " "
            << v(c->displayed_q3_N_per_m * 1e-3) << " " << v(c->passivity_bound_N_per_m * 1e-3) << "\n";
        }
        d << "\n\n";
      }
    }
    const bool single_b = list.size() == stabs.size();
    char search[160];
    std::snprintf(search, sizeof search, "largest K stable for %.0f %% of %d hands (searched %g to %g N/mm)",
                  100.0 * o.min_stable_fraction, o.operators, lo, hi);
    for (const auto& format : formats) {
      const fs::path script = dir / "data" / (stem + "_" + format + ".gp");
      const fs::path out = dir / (stem + "." + format);
      std::ofstream s(script);
      const std::string d = "'" + data.string() + "'";
      s << gnuplot_terminal(format, 1100, 650, 11) << "set output '" << out.string()
        << "'\nset grid ytics\nset logscale y\nset datafile missing NaN\n"
        << "set ylabel 'stiffness [N/mm]'\nset title 'Z-width on " << device << ": " << search << "'\n"
        << "set yrange [" << lo / 2 << ":" << hi * 2 << "]\n";
      if (single_b) {
        // Per stabilizer: K_max (a bar; hatched and marked >= when the search never found it unstable; a
        // triangle at K_min when unstable there already), and beside it the stiffness the hands felt at K_max.
        s << "set key outside bottom center horizontal\n"
          << "set style fill solid 0.7 border -1\nset boxwidth 0.34\nset xrange [-0.6:" << stabs.size() - 0.4
          << "]\nset xtics (";
        for (std::size_t i = 0; i < stabs.size(); ++i) s << (i ? ", " : "") << "'" << stabs[i] << "' " << i;
        s << ") rotate by -30\n"
          << "plot " << d << " using (column(-2) - 0.19):2 with boxes lc rgb '#1f77b4' title 'K_max (stable .. unstable bracket)', "
          << d << " using (column(-2) - 0.19):2:2:4 with yerrorbars lc rgb 'black' pt 0 notitle, "
          << d << " using (column(-2) - 0.19):3 with boxes fs pattern 4 lc rgb '#1f77b4' title 'stable at the search top: K_max >= this', "
          << d << " using (column(-2) - 0.19):3:(sprintf('>= %g', $3)) with labels offset 0,0.8 notitle, "
          << d << " using (column(-2) - 0.19):5 with points pt 11 ps 2 lc rgb '#d62728' title 'unstable at the search bottom: K_max < this', "
          << d << " using (column(-2) - 0.19):5:(sprintf('< %g', $5)) with labels offset 0,-1.2 notitle, "
          << d << " using (column(-2) + 0.19):6 with boxes lc rgb '#2ca02c' title 'felt k_d at K_max (median, IQR)', "
          << d << " using (column(-2) + 0.19):6:7:8 with yerrorbars lc rgb 'black' pt 0 notitle, "
          << d << " using (column(-2)):9 with points pt 5 ps 1.2 lc rgb 'black' title '2(b_m - B)/T'\n";
      } else {
        // Per stabilizer, K_max over B: a line where it was found, a triangle up where the search top was
        // still stable (K_max >= it), one down where the search bottom was already unstable (K_max < it);
        // dashed, the stiffness the hands felt at K_max. The key beside the plot, clear of the x label.
        s << "set key outside right top vertical\nset xlabel 'virtual damping B [N*s/m]'\n"
          << "set label 1 'dashed: felt k_d at K_max' at graph 0.01, graph 0.97 left\nplot ";
        for (std::size_t i = 0; i < stabs.size(); ++i)
          s << (i ? ", " : "") << d << " index " << i << " using 1:2 with linespoints lw 2 lt " << i + 1 << " title '"
            << stabs[i] << "', " << d << " index " << i << " using 1:3 with points pt 9 ps 2 lt " << i + 1
            << " title '" << stabs[i] << ": >= (search top)', " << d << " index " << i
            << " using 1:5 with points pt 11 ps 2 lt " << i + 1 << " title '" << stabs[i]
            << ": < (search bottom)', " << d << " index " << i << " using 1:6 with lines dt 2 lt " << i + 1
            << " notitle";
        s << ", " << d << " index 0 using 1:9 with lines dt 3 lc rgb 'black' title '2(b_m - B)/T'\n";
      }
      s.close();
      run_gnuplot(script);
      if (format == "svg") strip_empty_groups(out);
      made.push_back(out);
    }
  }
  return made;
}

}  // namespace haptic::bench
