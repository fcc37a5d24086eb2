#include "haptic/bench/report/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "haptic/bench/metrics/displayed_stiffness.hpp"
#include "haptic/bench/metrics/pressing_paths.hpp"
#include "haptic/bench/metrics/rate_hardness.hpp"
#include "haptic/errors.hpp"

namespace haptic::bench {
namespace fs = std::filesystem;

PlotWriter::PlotWriter(fs::path dir) : dir_(std::move(dir)) { fs::create_directories(dir_ / "data"); }

void PlotWriter::add_run(const RunSpec& run, const Scene& scene, const RunOutcome& o) {
  if (run.seed_offset != 0) return;
  const ContactTrace& tr = o.trace;
  const auto episodes = contact_episodes(tr);
  const auto paths = pressing_paths(tr, episodes, default_path_hysteresis(tr));
  const auto stiff = path_stiffness(tr, paths);
  const auto rh = rate_hardness_series(tr, paths);
  std::vector<double> kd(tr.size(), NAN);
  for (std::size_t k = 0; k < stiff.size(); ++k) {
    const std::size_t to = k + 1 < stiff.size() ? stiff[k + 1].end : tr.size();
    for (std::size_t i = stiff[k].end; i < to; ++i) kd[i] = stiff[k].secant_N_per_m;
  }
  const std::string stem = run_stem(run, scene);
  const fs::path data = dir_ / "data" / (stem + ".dat");
  {
    std::FILE* f = std::fopen(data.c_str(), "w");
    if (!f) throw Error("cannot write " + data.string());
    std::fprintf(f, "# t_s penetration_mm force_N displayed_stiffness_N_per_mm rate_hardness_N_per_mm\n");
    auto v = [](double x, double s) { return std::isfinite(x) ? x * s : NAN; };
    for (std::size_t i = 0; i < tr.size(); ++i)
      std::fprintf(f, "%.4f %.5g %.5g %.5g %.5g\n", tr.time_s[i], v(tr.penetration_m[i], 1e3), tr.force_N[i],
                   v(kd[i], 1e-3), v(rh[i], 1e-3));
    std::fclose(f);
  }
  std::lock_guard lock(mutex_);
  char k[64];
  if (std::isnan(run.stiffness)) std::snprintf(k, sizeof k, "scene");
  else std::snprintf(k, sizeof k, "%gNmm", run.stiffness * 1e-3);
  const std::string fig = scene.name + "_" + k;
  Group& g = groups_[fig];
  g.scene = scene.name;
  g.stem = fig;
  g.desired_N_per_m = std::isnan(run.stiffness)
                          ? (scene.objects.empty() ? NAN : scene.objects[0].material.stiffness_N_per_m)
                          : run.stiffness;
  char title[160];
  std::snprintf(title, sizeof title, "%s, %s%s, %s", scene.name.c_str(),
                std::isnan(run.stiffness) ? "scene stiffness" : "K = ",
                std::isnan(run.stiffness) ? "" : (std::to_string(run.stiffness * 1e-3).substr(0, 5) + " N/mm").c_str(),
                o.device_model.c_str());
  g.title = title;
  g.duration_s = static_cast<double>(o.ticks) * tr.period_s;
  g.entries.push_back({run.index, run.stabilizer, data});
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

std::vector<fs::path> PlotWriter::draw() const {
  std::lock_guard lock(mutex_);
  std::vector<fs::path> made;
  for (const auto& [stem, g0] : groups_) {
    Group g = g0;
    std::sort(g.entries.begin(), g.entries.end(), [](const Entry& a, const Entry& b) { return a.index < b.index; });
    const int rows = static_cast<int>(g.entries.size());
    const double kde = g.desired_N_per_m * 1e-3;
    for (const char* kind : {"png", "svg"}) {
      // Time figure: a row per stabilizer.
      const fs::path script = dir_ / "data" / (stem + "_time_" + kind + ".gp");
      const fs::path out = dir_ / (stem + "_time." + kind);
      std::ofstream s(script);
      if (std::string(kind) == "png")
        s << "set terminal pngcairo size 1600," << 60 + 190 * rows << " font 'Sans,10'\n";
      else
        s << "set terminal svg size 1600," << 60 + 190 * rows << " font 'Sans,10'\n";
      s << "set output '" << out.string() << "'\n"
        << "set termoption noenhanced\nset datafile missing NaN\nset grid\nset key off\nset offsets 0, 0, graph 0.08, 0\n"
        << "set xrange [0:" << g.duration_s << "]\n"
        << "set multiplot layout " << rows << ",4 title '" << g.title << "' font 'Sans,13'\n";
      for (int r = 0; r < rows; ++r) {
        const std::string d = "'" + g.entries[r].data.string() + "'";
        const std::string name = g.entries[r].stabilizer;
        const bool last = r == rows - 1;
        s << "set xlabel '" << (last ? "time [s]" : "") << "'\n";
        s << "set title '" << name << ": penetration'\nset ylabel 'e [mm]'\nset yrange [-1:*]\n"
          << "plot " << d << " using 1:2 with lines lw 1 lc rgb '#1f77b4'\nset autoscale y\n";
        s << "set title '" << name << ": force'\nset ylabel 'f [N]'\n"
          << "plot " << d << " using 1:3 with lines lw 1 lc rgb '#d62728'\n";
        s << "set title '" << name << ": displayed stiffness'\nset ylabel 'k_d [N/mm]'\nset yrange [0:*]\n"
          << "plot " << d << " using 1:4 with steps lw 1.5 lc rgb '#2ca02c'";
        if (std::isfinite(kde)) s << ", " << kde << " with lines dt 2 lc rgb 'black'";
        s << "\n";
        s << "set title '" << name << ": rate-hardness'\nset ylabel 'H_R [N/mm]'\nset yrange [0:*]\n"
          << "plot " << d << " using 1:5 with points pt 7 ps 0.3 lc rgb '#9467bd'";
        if (std::isfinite(kde)) s << ", " << kde << " with lines dt 2 lc rgb 'black'";
        s << "\nset autoscale y\n";
      }
      s << "unset multiplot\n";
      s.close();
      run_gnuplot(script);
      made.push_back(out);

      // Force-versus-penetration loops.
      const int cols = std::min(4, rows), lrows = (rows + cols - 1) / cols;
      const fs::path lscript = dir_ / "data" / (stem + "_loops_" + kind + ".gp");
      const fs::path lout = dir_ / (stem + "_loops." + kind);
      std::ofstream l(lscript);
      if (std::string(kind) == "png")
        l << "set terminal pngcairo size " << 380 * cols << "," << 60 + 330 * lrows << " font 'Sans,10'\n";
      else
        l << "set terminal svg size " << 380 * cols << "," << 60 + 330 * lrows << " font 'Sans,10'\n";
      l << "set output '" << lout.string() << "'\n"
        << "set termoption noenhanced\nset datafile missing NaN\nset grid\nset key off\nset xlabel 'penetration e [mm]'\nset ylabel 'f [N]'\n"
        << "set multiplot layout " << lrows << "," << cols << " title '" << g.title
        << ": force vs penetration' font 'Sans,13'\n";
      for (int r = 0; r < rows; ++r) {
        l << "set title '" << g.entries[r].stabilizer << "'\n"
          << "plot '" << g.entries[r].data.string() << "' using 2:($3 > 0 || $2 > 0 ? $3 : NaN) with lines lw 0.8 lc rgb '#1f77b4'";
        if (std::isfinite(kde)) l << ", (x > 0 ? " << kde << " * x : 1/0) with lines dt 2 lc rgb 'black'";
        l << "\n";
      }
      l << "unset multiplot\n";
      l.close();
      run_gnuplot(lscript);
      made.push_back(lout);
    }
  }
  return made;
}

}  // namespace haptic::bench
