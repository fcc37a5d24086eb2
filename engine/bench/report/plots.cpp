#include "haptic/bench/report/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <fstream>
#include <iterator>
#include <sstream>

#include "haptic/bench/metrics/displayed_stiffness.hpp"
#include "haptic/bench/metrics/pressing_paths.hpp"
#include "haptic/bench/metrics/rate_hardness.hpp"
#include "haptic/bench/report/decimate.hpp"
#include "haptic/bench/runner/parallel_for.hpp"
#include "haptic/bench/verdicts/stability.hpp"
#include "haptic/hints.hpp"
#include "haptic/errors.hpp"

namespace haptic::bench {
namespace fs = std::filesystem;

namespace {

// The time figure: 4 panels of 300 x 150 pixels per row; the loops: 300 x 270 per panel (PNG encoding is
// most of gnuplot's time, so the figures are no larger than they need). The grids are the plot areas
// inside the panels, a little larger than drawn, never coarser.
constexpr int kTimeWidth = 1200, kTimeRowHeight = 150, kLoopWidth = 300, kLoopHeight = 270;
constexpr PixelGrid kTimePanel{0, 1, 250, 0, 1, 110};
// A loop is a thin line that wanders over the panel: 2-pixel cells (a path that comes back to a cell
// is drawn again, so finer cells cost much and show nothing more).
constexpr PixelGrid kLoopPanel{0, 1, 125, 0, 1, 110};

// K in N/mm for a title: "5 N/mm".
std::string newtons_per_mm(double k_N_per_m) {
  std::ostringstream s;
  s << k_N_per_m * 1e-3 << " N/mm";
  return s.str();
}

// One block of a gnuplot data file. Blocks are separated by two blank lines and read with `index`; a
// break in a path is one blank line, never two in a row (that would start another block).
void write_block(std::FILE* f, std::span<const double> x, std::span<const double> y,
                 const std::vector<std::size_t>& keep) {
  bool at_break = true;  // nothing written yet counts as a break: no blank line first
  for (const std::size_t i : keep) {
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      std::fprintf(f, "%.5g %.5g\n", x[i], y[i]);
      at_break = false;
    } else if (!at_break) {
      std::fprintf(f, "\n");
      at_break = true;
    }
  }
  // An empty block still needs a line, or its separator would merge with the one before.
  std::fprintf(f, at_break ? "# empty\n\n\n" : "\n\n");
}

PixelGrid grid_for(const PixelGrid& shape, std::pair<double, double> x, std::pair<double, double> y) {
  PixelGrid g = shape;
  g.x0 = x.first;
  g.x1 = x.second;
  g.y0 = y.first;
  g.y1 = y.second;
  return g;
}

}  // namespace

std::vector<std::string> plot_formats(const std::string& text, const std::string& option) {
  const std::vector<std::string> known{"png", "svg"};
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty()) continue;
    if (std::find(known.begin(), known.end(), item) == known.end())
      throw Error(option + " \"" + text + "\": expected png, svg or png,svg, found \"" + item + "\"" +
                  did_you_mean(item, known));
    if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
  }
  if (out.empty()) throw Error(option + ": expected png, svg or png,svg, found \"" + text + "\"");
  return out;
}

std::string gnuplot_terminal(const std::string& format, int width, int height, int font_size) {
  std::ostringstream s;
  // noenhanced: names such as sfa_budget are text, not subscripts.
  s << "set terminal " << (format == "svg" ? "svg" : "pngcairo") << " noenhanced size " << width << "," << height
    << " font 'Sans," << font_size << "'\n";
  return s.str();
}

PlotWriter::PlotWriter(fs::path dir, std::vector<std::string> formats)
    : dir_(std::move(dir)), formats_(std::move(formats)) {
  fs::create_directories(dir_ / "data");
}

void PlotWriter::add_run(const RunSpec& run, const Scene& scene, const RunOutcome& o) {
  if (run.seed_offset != 0) return;
  const ContactTrace& tr = o.trace;
  const auto episodes = contact_episodes(tr);
  const auto paths = pressing_paths(tr, episodes, default_path_hysteresis(tr));
  const auto stiff = path_stiffness(tr, paths);
  const auto rh = rate_hardness_series(tr, paths);
  const std::size_t n = tr.size();
  // The series in the figure's units: mm, N, N/mm.
  std::vector<double> e(n), f(n), kd(n, NAN), h(n), loop_e(n), loop_f(n);
  for (std::size_t i = 0; i < n; ++i) {
    e[i] = tr.penetration_m[i] * 1e3;
    f[i] = tr.force_N[i];
    h[i] = rh[i] * 1e-3;
    // The loops: force against penetration while touching or pushed in.
    const bool loaded = tr.force_N[i] > 0 || tr.penetration_m[i] > 0;
    loop_e[i] = loaded ? e[i] : NAN;
    loop_f[i] = loaded ? f[i] : NAN;
  }
  for (std::size_t k = 0; k < stiff.size(); ++k) {
    const std::size_t to = k + 1 < stiff.size() ? stiff[k + 1].end : n;
    for (std::size_t i = stiff[k].end; i < to; ++i) kd[i] = stiff[k].secant_N_per_m * 1e-3;
  }
  const double duration = static_cast<double>(o.ticks) * tr.period_s;
  const std::pair<double, double> time{0.0, duration};
  // The penetration panel shows e >= -1 mm: free flight far above the wall is off the plot.
  auto e_range = finite_range(e);
  e_range.first = std::max(e_range.first, -1.0);
  std::vector<double> e_shown = e;
  for (auto& v : e_shown)
    if (v < -1.0) v = -1.0;

  const std::string stem = run_stem(run, scene);
  const fs::path data = dir_ / "data" / (stem + ".dat");
  {
    std::FILE* file = std::fopen(data.c_str(), "w");
    if (!file) throw Error("cannot write " + data.string());
    std::fprintf(file, "# blocks: 0 t_s e_mm; 1 t_s f_N; 2 t_s k_d_N_per_mm; 3 t_s H_R_N_per_mm; 4 e_mm f_N; "
                       "5 t_s H_R_N_per_mm of one-sample paths; 6 e_mm f_N of K (decimated to the pixels drawn)\n");
    write_block(file, tr.time_s, e_shown, decimate_series(tr.time_s, e_shown, grid_for(kTimePanel, time, e_range)));
    write_block(file, tr.time_s, f, decimate_series(tr.time_s, f, grid_for(kTimePanel, time, finite_range(f))));
    write_block(file, tr.time_s, kd, decimate_series(tr.time_s, kd, grid_for(kTimePanel, time, finite_range(kd))));
    // Lines along each pressing path, broken where it has no value; a path of one sample (a bounce's) is
    // a point of its own block, which a line would not draw.
    const auto kept = decimate_path(tr.time_s, h, grid_for(kTimePanel, time, finite_range(h)));
    std::vector<std::size_t> lines, points;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const auto finite = [&](std::size_t j) { return j < kept.size() && std::isfinite(h[kept[j]]); };
      const bool alone = finite(k) && (k == 0 || !finite(k - 1)) && !finite(k + 1);
      (alone ? points : lines).push_back(kept[k]);
    }
    write_block(file, tr.time_s, h, lines);
    write_block(file, loop_e, loop_f,
                decimate_path(loop_e, loop_f, grid_for(kLoopPanel, finite_range(loop_e), finite_range(loop_f))));
    write_block(file, tr.time_s, h, points);
    // K from the origin to the deepest penetration drawn: data, so that it is clipped to the panel.
    const double k = std::isnan(run.stiffness) && !scene.objects.empty() ? scene.objects[0].material.stiffness_N_per_m
                                                                       : run.stiffness;
    const double e_max = finite_range(loop_e).second;
    std::fprintf(file, "0 0\n%.5g %.5g\n\n\n", e_max, std::isfinite(k) ? k * 1e-3 * e_max : 0.0);
    std::fclose(file);
  }

  const std::string verdict = o.metrics.stable ? "stable" : std::string("NO ") + to_string(o.metrics.instability);
  std::lock_guard lock(mutex_);
  const std::string fig = scene.name + "_" + (std::isnan(run.stiffness) ? std::string("scene") : [&] {
    char k[64];
    std::snprintf(k, sizeof k, "%gNmm", run.stiffness * 1e-3);
    return std::string(k);
  }());
  Group& g = groups_[fig];
  g.scene = scene.name;
  g.stem = fig;
  // K in N/mm: the run's, or the scene's own (each object's when they differ).
  std::string k;
  if (!std::isnan(run.stiffness)) {
    k = "K = " + newtons_per_mm(run.stiffness);
  } else {
    std::vector<double> ks;
    for (const auto& obj : scene.objects)
      if (std::find(ks.begin(), ks.end(), obj.material.stiffness_N_per_m) == ks.end())
        ks.push_back(obj.material.stiffness_N_per_m);
    std::ostringstream list;
    for (std::size_t i = 0; i < ks.size(); ++i) list << (i ? ", " : "K = ") << ks[i] * 1e-3;
    k = list.str() + " N/mm" + (ks.size() > 1 ? " (the scene's objects; dashed: the first's)" : " (the scene's)");
  }
  g.desired_N_per_m = std::isnan(run.stiffness)
                          ? (scene.objects.empty() ? NAN : scene.objects[0].material.stiffness_N_per_m)
                          : run.stiffness;
  g.title = scene.name + ", " + k + ", on " + o.device_model;
  g.duration_s = duration;
  g.entries.push_back({run.index, run.stabilizer, verdict, data,
                       {e_range, finite_range(f), finite_range(kd), finite_range(h)}, finite_range(loop_e),
                       finite_range(loop_f)});
}

void strip_empty_groups(const fs::path& svg) {
  std::ifstream in(svg);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::string out;
  out.reserve(text.size());
  // A "<g ...>" followed by nothing but white space and "</g>" draws nothing: gnuplot writes one per
  // style change, a few hundred kB on a big multiplot.
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 3, "<g ") == 0) {
      const std::size_t open_end = text.find('>', i);
      std::size_t j = open_end == std::string::npos ? text.size() : open_end + 1;
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (open_end != std::string::npos && text[open_end - 1] != '/' && text.compare(j, 4, "</g>") == 0) {
        i = j + 4;
        while (i < text.size() && text[i] == '\n') ++i;
        continue;
      }
    }
    out += text[i++];
  }
  std::ofstream(svg) << out;
}

void run_gnuplot(const fs::path& script) {
  const std::string cmd = "gnuplot " + script.string() + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw Error("cannot run gnuplot (install gnuplot-nox)");
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  const int rc = pclose(p);
  if (rc != 0) throw Error("gnuplot failed on " + script.string() + ": " + output);
}

void check_gnuplot(const std::string& option) {
  std::FILE* p = popen("gnuplot --version 2>&1", "r");
  char buf[256];
  while (p && std::fgets(buf, sizeof buf, p)) {
  }
  if (!p || pclose(p) != 0)
    throw Error(option + ": cannot run gnuplot, which draws the figures (Debian: apt-get install gnuplot-nox); "
                "nothing was run");
}

namespace {

// A gnuplot string: single-quoted, a quote inside doubled.
std::string gp(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// A tic step giving about four labels over [lo, hi]: 1, 2 or 5 times a power of ten (an SVG keeps every
// label; four read as well as ten on a small panel).
double tic_step(double lo, double hi) {
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return 1.0;
  const double raw = span / 4.0, decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (raw <= m * decade) return m * decade;
  return 10.0 * decade;
}

}  // namespace

void PlotWriter::draw_group(const Group& g0, const std::string& format, std::vector<fs::path>& made) const {
  Group g = g0;
  std::sort(g.entries.begin(), g.entries.end(), [](const Entry& a, const Entry& b) { return a.index < b.index; });
  const int rows = static_cast<int>(g.entries.size());
  const double kde = g.desired_N_per_m * 1e-3;
  const std::string dashed = std::isfinite(kde) && g.title.find("dashed") == std::string::npos ? " (dashed: K)" : "";
  const std::string title = g.title + dashed;
  // One gnuplot for both figures of the group.
  const fs::path script = dir_ / "data" / (g.stem + "_" + format + ".gp");
  const fs::path time_out = dir_ / (g.stem + "_time." + format);
  const fs::path loops_out = dir_ / (g.stem + "_loops." + format);
  std::ofstream s(script);
  // Horizontal grid lines only: the vertical ones of 60 panels are a third of an SVG.
  s << gnuplot_terminal(format, kTimeWidth, 50 + kTimeRowHeight * rows, 9) << "set output " << gp(time_out.string())
    << "\nset grid ytics\nset key off\nset offsets 0, 0, graph 0.08, 0\n"
    << "set xrange [0:" << g.duration_s << "]\nset xtics " << tic_step(0, g.duration_s) << "\n"
    << "set multiplot layout " << rows << ",4 title " << gp(title) << " font 'Sans,12'\n";
  const char* ylabels[] = {"penetration e [mm]", "force f [N]", "k_d [N/mm]", "H_R [N/mm]"};
  const char* styles[] = {"with lines lw 1 lc rgb '#1f77b4'", "with lines lw 1 lc rgb '#d62728'",
                          "with steps lw 1.5 lc rgb '#2ca02c'", "with lines lw 1.5 lc rgb '#9467bd'"};
  for (int r = 0; r < rows; ++r) {
    const Entry& e = g.entries[r];
    // Time is read off the last row only (its tics and labels, repeated in every row, weigh on an SVG).
    if (r == rows - 1) s << "set xlabel 'time [s]'\nset xtics " << tic_step(0, g.duration_s) << " nomirror\n";
    else s << "unset xtics\n";
    for (int panel = 0; panel < 4; ++panel) {
      // The y range: e from -1 mm, the stiffnesses from 0 and up to K at least, the force as it is; up to
      // the next tic above, so that the tics are the ones counted here.
      double lo = e.ranges[panel].first, hi = e.ranges[panel].second;
      if (panel == 0) lo = -1.0;
      if (panel == 1) lo = std::min(lo, 0.0);
      if (panel >= 2) {
        lo = 0.0;
        if (std::isfinite(kde)) hi = std::max(hi, kde);
      }
      const double step = tic_step(lo, hi);
      hi = std::ceil(hi * 1.02 / step + 1e-9) * step;
      lo = panel == 1 ? std::floor(lo / step + 1e-9) * step : lo;
      // The row's title gives the stabilizer and its verdict; the y labels say what each panel is.
      s << "set title " << gp(panel == 0 ? e.stabilizer + ": " + e.verdict : "") << "\nset ylabel '"
        << ylabels[panel] << "'\nset ytics " << step << " nomirror\nset yrange [" << lo << ":" << hi << "]\n";
      // K as a dashed line: two points, not a sampled function.
      if (panel >= 2 && std::isfinite(kde))
        s << "set arrow 1 from graph 0, first " << kde << " to graph 1, first " << kde
          << " nohead dt 2 lc rgb 'black' back\n";
      s << "plot " << gp(e.data.string()) << " index " << panel << " using 1:2 " << styles[panel];
      if (panel == 3) s << ", " << gp(e.data.string()) << " index 5 using 1:2 with points pt 7 ps 0.3 lc rgb '#9467bd'";
      s << "\nunset arrow 1\n";
    }
  }
  s << "unset multiplot\nset xlabel ''\nset xtics autofreq\nset ytics autofreq\nset autoscale y\nset autoscale x\n"
       "set offsets 0, 0, 0, 0\nset grid\n";

  // Force-versus-penetration loops.
  const int cols = std::min(4, rows), lrows = (rows + cols - 1) / cols;
  s << gnuplot_terminal(format, kLoopWidth * cols, 50 + kLoopHeight * lrows, 9) << "set output "
    << gp(loops_out.string()) << "\nset xlabel 'penetration e [mm]'\nset ylabel 'f [N]'\n"
    << "set multiplot layout " << lrows << "," << cols << " title " << gp(g.title + ": force vs penetration" + dashed)
    << " font 'Sans,12'\n";
  for (int r = 0; r < rows; ++r) {
    const Entry& e = g.entries[r];
    s << "set title " << gp(e.stabilizer + ", " + e.verdict) << "\n";
    // The loop's own range (K's line, clipped, may leave it).
    const auto [f_lo, f_hi] = e.loop_f_range;
    s << "set yrange [" << std::min(0.0, f_lo) << ":" << (f_hi > 0 ? f_hi * 1.05 : 1.0) << "]\nset xtics "
      << tic_step(e.loop_e_range.first, e.loop_e_range.second) << " nomirror\nset ytics "
      << tic_step(std::min(0.0, f_lo), f_hi) << " nomirror\n";
    s << "plot " << gp(e.data.string()) << " index 4 using 1:2 with lines lw 0.8 lc rgb '#1f77b4'";
    if (std::isfinite(kde)) s << ", " << gp(e.data.string()) << " index 6 using 1:2 with lines dt 2 lc rgb 'black'";
    s << "\n";
  }
  s << "unset multiplot\n";
  s.close();
  run_gnuplot(script);
  if (format == "svg") {
    strip_empty_groups(time_out);
    strip_empty_groups(loops_out);
  }
  made.push_back(time_out);
  made.push_back(loops_out);
}

std::vector<fs::path> PlotWriter::draw(int jobs) const {
  std::lock_guard lock(mutex_);
  std::vector<const Group*> groups;
  for (const auto& [stem, g] : groups_) groups.push_back(&g);
  // One gnuplot per group and format, on the bench's threads; the list comes back in a fixed order.
  std::vector<std::vector<fs::path>> made(groups.size() * formats_.size());
  parallel_for(made.size(), jobs, [&](std::size_t i) {
    draw_group(*groups[i / formats_.size()], formats_[i % formats_.size()], made[i]);
  });
  std::vector<fs::path> out;
  for (auto& m : made) out.insert(out.end(), m.begin(), m.end());
  return out;
}

}  // namespace haptic::bench
