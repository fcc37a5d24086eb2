#include "haptic/bench/study/study_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

#include "haptic/bench/report/table.hpp"
#include "haptic/bench/study/contact_study.hpp"
#include "haptic/bench/study/ranking_study.hpp"
#include "haptic/errors.hpp"
#include "haptic/units.hpp"

namespace haptic::bench::study {
namespace {

// The paper's figures as the scene writes them ("466 ms"), in SI.
nlohmann::json paper_si(const nlohmann::json& paper, const std::string& where) {
  nlohmann::json out = nlohmann::json::object();
  const std::vector<std::string> times = {"mean_a", "sd_a", "mean_b", "sd_b", "mean_difference", "ci95_low",
                                          "ci95_high"};
  for (const auto& [key, value] : paper.items()) {
    if (key.rfind('_', 0) == 0) continue;
    if (std::find(times.begin(), times.end(), key) != times.end()) out[key] = to_si(value, "s", where + "." + key);
    else out[key] = value;
  }
  return out;
}

struct Headline {
  std::string name, unit;
};

std::vector<Headline> headlines(const std::string& task) {
  if (task == "contact") return {{"rt_difference", "s"}, {"perceptual_difference", "s"}};
  return {{"percent_correct", "%"}, {"kendall_tau", ""}};
}

std::vector<double> contact_headlines(const ContactResult& r) {
  return {r.reaction_time.mean_difference, r.perceptual_difference_s};
}

std::vector<double> ranking_headlines(const RankingResult& r) {
  double pc = 0, tau = 0;
  for (double v : r.percent_correct) pc += v;
  for (double v : r.kendall_tau_mean) tau += v;
  return {r.percent_correct.empty() ? NAN : pc / static_cast<double>(r.percent_correct.size()),
          r.kendall_tau_mean.empty() ? NAN : tau / static_cast<double>(r.kendall_tau_mean.size())};
}

Observer with_overrides(Observer o, const std::vector<std::pair<std::string, double>>& overrides) {
  for (const auto& [name, value] : overrides) o = with_parameter(o, name, value);
  return o;
}

nlohmann::json numbers(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(number_or_null(x));
  return out;
}

}  // namespace

nlohmann::json run_study(const StudyRequest& request, PluginRegistry& registry) {
  const StudyScene scene = load_study_scene(request.scene, request.overrides);
  for (const auto& dir : scene.bench.scene.plugin_paths) registry.add_search_dir(dir);
  const StudySection& study = scene.study;
  const int participants = request.participants > 0 ? request.participants : study.participants;
  if (participants > 1000)
    throw Error(request.scene + ": " + std::to_string(participants) + " participants: at most 1000");
  std::vector<std::string> labels = request.stabilizers;
  if (labels.empty()) labels.push_back(scene.bench.scene.devices[0].stabilizer.plugin);
  for (const auto& [name, value] : request.observer_overrides) (void)with_parameter(nominal_observer(), name, value);
  const std::uint64_t seed = scene.bench.scene.seed;
  const auto overrides = request.observer_overrides;
  const ObserverChoice drawn = [seed, overrides](int k) { return with_overrides(draw_observer(seed, static_cast<std::size_t>(k)), overrides); };

  nlohmann::json report = {{"scene", request.scene},
                           {"name", scene.bench.scene.name},
                           {"task", study.task},
                           {"participants", participants},
                           {"seed", seed},
                           {"observer", "drawn per participant (draw_observer(seed, participant))"},
                           {"observer_overrides", nlohmann::json::object()},
                           {"paper", paper_si(study.paper, request.scene + ": _study.paper")},
                           {"results", nlohmann::json::array()}};
  for (const auto& [name, value] : overrides) report["observer_overrides"][name] = value;
  if (study.task == "contact") report["tracking_speed"] = study.contact.tracking_speed_m_per_s;

  // The sensitivity of the first label: every parameter at its range's ends, the others nominal.
  const auto tornado = [&](const std::function<std::vector<double>(const ObserverChoice&)>& predict) {
    const auto base = predict([&](int) { return with_overrides(nominal_observer(), overrides); });
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& p : observer_parameters()) {
      const auto at = [&](double value) {
        return predict([&, value](int) { return with_parameter(with_overrides(nominal_observer(), overrides), p.name, value); });
      };
      const auto low = at(p.low), high = at(p.high);
      nlohmann::json row = {{"parameter", p.name}, {"unit", p.unit}, {"low", p.low}, {"high", p.high},
                            {"source", p.source}, {"at_low", numbers(low)}, {"at_high", numbers(high)},
                            {"swing", number_or_null(std::abs(high[0] - low[0]))}};
      rows.push_back(row);
    }
    std::stable_sort(rows.begin(), rows.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
      const double x = a["swing"].is_number() ? a["swing"].get<double>() : -1.0;
      const double y = b["swing"].is_number() ? b["swing"].get<double>() : -1.0;
      return x > y;
    });
    nlohmann::json names = nlohmann::json::array();
    for (const auto& h : headlines(study.task)) names.push_back({{"name", h.name}, {"unit", h.unit}});
    report["sensitivity"] = {{"stabilizer", labels[0]}, {"observer", "nominal_observer() for every participant"},
                             {"headlines", names}, {"nominal", numbers(base)}, {"parameters", rows}};
  };

  for (std::size_t i = 0; i < labels.size(); ++i) {
    std::size_t runs = 0;
    if (study.task == "contact") {
      ContactStudy s(scene, labels[i], registry, participants, request.jobs);
      const ContactResult r = s.analyse(drawn);
      auto j = to_json(r, study.contact);
      if (i == 0 && request.sensitivity)
        tornado([&](const ObserverChoice& o) { return contact_headlines(s.analyse(o)); });
      runs = s.simulated_runs();
      j["simulated_runs"] = runs;
      report["results"].push_back(j);
    } else {
      RankingStudy s(scene, labels[i], registry, participants, request.jobs);
      const RankingResult r = s.analyse(drawn);
      auto j = to_json(r, study.ranking);
      if (i == 0 && request.sensitivity)
        tornado([&](const ObserverChoice& o) { return ranking_headlines(s.analyse(o)); });
      j["simulated_runs"] = s.simulated_runs();
      report["results"].push_back(j);
    }
  }
  return report;
}

namespace {

double num(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
}

std::string ms(double s) { return fixed(s * 1e3, 0); }
std::string mean_sd_ms(double m, double sd) { return ms(m) + " ± " + ms(sd); }
std::string text_of(const nlohmann::json& paper, const char* key) {
  if (!paper.contains(key)) return "-";
  const auto& v = paper[key];
  return v.is_string() ? v.get<std::string>() : v.dump();
}
std::string percent(double v) { return std::isfinite(v) ? fixed(v, 1) + " %" : "-"; }
std::string stiffness_text(double k) { return fixed(k * 1e-3, 1) + " N/mm"; }

std::string contact_text(const nlohmann::json& report) {
  const auto& paper = report["paper"];
  const auto& results = report["results"];
  std::vector<std::string> header = {"measure"};
  for (const auto& r : results) header.push_back(r["stabilizer"].get<std::string>());
  header.push_back("paper");
  Table t(header);
  t.left_align(0);
  const auto walls = results[0]["walls"];
  const auto row = [&](const std::string& name, const std::function<std::string(const nlohmann::json&)>& cell,
                       const std::string& paper_cell) {
    std::vector<std::string> cells = {name};
    for (const auto& r : results) cells.push_back(cell(r));
    cells.push_back(paper_cell);
    t.add_row(cells);
  };
  const auto rt = [](const nlohmann::json& r) { return r["reaction_time"]; };
  row("analysed (excluded)", [](const nlohmann::json& r) {
    return std::to_string(r["analysed"].get<int>()) + " (" + std::to_string(r["excluded"].get<int>()) + ")"; },
      paper.contains("n") ? text_of(paper, "n") + " (" + text_of(paper, "excluded") + ")" : "-");
  row("RT at " + stiffness_text(walls[0].get<double>()) + " (ms)",
      [&](const nlohmann::json& r) { return mean_sd_ms(num(rt(r), "mean_a"), num(rt(r), "sd_a")); },
      mean_sd_ms(num(paper, "mean_a"), num(paper, "sd_a")));
  row("RT at " + stiffness_text(walls[1].get<double>()) + " (ms)",
      [&](const nlohmann::json& r) { return mean_sd_ms(num(rt(r), "mean_b"), num(rt(r), "sd_b")); },
      mean_sd_ms(num(paper, "mean_b"), num(paper, "sd_b")));
  // Differences to 0.1 ms: a few ms of mechanics are the point of the split.
  const auto ms1 = [](double x) { return fixed(x * 1e3, 1); };
  row("mean difference [95 % CI] (ms)",
      [&](const nlohmann::json& r) {
        return ms1(num(rt(r), "mean_difference")) + " [" + ms1(num(rt(r), "ci95_low")) + ", " +
               ms1(num(rt(r), "ci95_high")) + "]";
      },
      ms(num(paper, "mean_difference")) + " [" + ms(num(paper, "ci95_low")) + ", " + ms(num(paper, "ci95_high")) + "]");
  row("  mechanical part (ms)", [&](const nlohmann::json& r) { return ms1(num(r, "mechanical_difference")); }, "-");
  row("  perceptual part (ms)", [&](const nlohmann::json& r) { return ms1(num(r, "perceptual_difference")); }, "-");
  row("paired t (df)",
      [&](const nlohmann::json& r) { return fixed(num(rt(r), "t"), 2) + " (" + fixed(num(rt(r), "df"), 0) + ")"; },
      text_of(paper, "t") + " (" + text_of(paper, "df") + ")");
  row("p (two-sided)",
      [&](const nlohmann::json& r) {
        const double p = num(rt(r), "p_two_sided");
        return p < 0.001 ? std::string("< 0.001") : fixed(p, 3);
      },
      text_of(paper, "p"));
  row("Cohen's d (paired)", [&](const nlohmann::json& r) { return fixed(num(rt(r), "cohens_d_paired"), 2); },
      text_of(paper, "cohens_d_paired"));
  row("simulated runs", [](const nlohmann::json& r) { return std::to_string(r["simulated_runs"].get<long long>()); }, "-");
  char head[256];
  std::snprintf(head, sizeof head, "%s (seed §VIII-A, contact detection): %d participants, tracking at %s mm/s\n",
                report["name"].get<std::string>().c_str(), report["participants"].get<int>(),
                fixed(num(report, "tracking_speed") * 1e3, 0).c_str());
  return head + t.render();
}

std::string ranking_text(const nlohmann::json& report) {
  const auto& paper = report["paper"];
  const auto& results = report["results"];
  std::string out;
  char head[256];
  std::snprintf(head, sizeof head, "%s (seed §VIII-B, stiffness ranking): %d participants\n",
                report["name"].get<std::string>().c_str(), report["participants"].get<int>());
  out += head;
  std::vector<std::string> header = {"measure"};
  for (const auto& r : results) header.push_back(r["stabilizer"].get<std::string>());
  header.push_back("paper");
  Table t(header);
  t.left_align(0);
  const auto& walls = results[0]["walls"];
  const auto paper_at = [&](const char* key, std::size_t i, bool pct) {
    if (!paper.contains(key) || !paper[key].is_array() || i >= paper[key].size() || !paper[key][i].is_number())
      return std::string("-");
    const double v = paper[key][i].get<double>();
    return pct ? percent(v) : fixed(v, 3);
  };
  for (std::size_t w = 0; w < walls.size(); ++w) {
    std::vector<std::string> cells = {"correct at " + stiffness_text(walls[w].get<double>())};
    for (const auto& r : results)
      cells.push_back(percent(r["percent_correct"][w].is_number() ? r["percent_correct"][w].get<double>() : NAN));
    cells.push_back(paper_at("percent_correct", w, true));
    t.add_row(cells);
  }
  const std::size_t trials = results[0]["kendall_tau_mean"].size();
  for (std::size_t k = 0; k < trials; ++k) {
    std::vector<std::string> cells = {"Kendall tau, main trial " + std::to_string(k + 1) + " (mean; pooled)"};
    for (const auto& r : results) {
      const auto& m = r["kendall_tau_mean"][k];
      const auto& p = r["kendall_tau_pooled"][k];
      cells.push_back(fixed(m.is_number() ? m.get<double>() : NAN, 3) + "; " +
                      fixed(p.is_number() ? p.get<double>() : NAN, 3));
    }
    cells.push_back(paper_at("kendall_tau", k, false));
    t.add_row(cells);
  }
  const auto yes_row = [&](const std::string& name, const char* key) {
    std::vector<std::string> cells = {name};
    for (const auto& r : results)
      cells.push_back(std::to_string(r[key].get<int>()) + " of " + std::to_string(r["participants_count"].get<int>()));
    cells.push_back(paper.contains(key) ? text_of(paper, key) + " of " + text_of(paper, "participants") : "-");
    t.add_row(cells);
  };
  yes_row("said a wall moved", "wall_moved_yes");
  yes_row("felt added vibration", "vibration_yes");
  {
    std::vector<std::string> cells = {"simulated runs"};
    for (const auto& r : results) cells.push_back(std::to_string(r["simulated_runs"].get<long long>()));
    cells.push_back("-");
    t.add_row(cells);
  }
  out += t.render();
  // What the rankings read: the touches' figures per wall, means over participants and main trials.
  Table felt({"stabilizer", "wall", "H_R1 [N/mm]", "k_d [N/mm]", "vib [mN]", "vib f [Hz]", "shift [mm]",
              "noise [mN]"});
  felt.left_align(0);
  felt.left_align(1);
  const auto feel_row = [&](const std::string& label, const std::string& wall, const nlohmann::json& f) {
    felt.add_row({label, wall, fixed(num(f, "first_touch_rate_hardness") * 1e-3, 2),
                  fixed(num(f, "displayed_stiffness") * 1e-3, 2), fixed(num(f, "felt_vibration") * 1e3, 1),
                  fixed(num(f, "vibration_frequency"), 0), fixed(num(f, "boundary_shift") * 1e3, 2),
                  fixed(num(f, "force_noise") * 1e3, 1)});
  };
  for (const auto& r : results)
    for (std::size_t w = 0; w < walls.size(); ++w)
      feel_row(r["stabilizer"].get<std::string>(), stiffness_text(walls[w].get<double>()), r["mean_feel"][w]);
  const auto& ref = results[0]["reference"];
  feel_row(ref["stabilizer"].get<std::string>() + " (reference)", stiffness_text(ref["stiffness"].get<double>()),
           results[0]["reference_feel"]);
  out += "\nwhat the hand felt, means over participants and main trials:\n" + felt.render();
  // Table I per label: rows actual rank, columns judged rank.
  for (const auto& r : results) {
    out += "\nconfusion, main trials (" + r["stabilizer"].get<std::string>() + "), % of each actual rank:\n";
    std::vector<std::string> h = {"actual \\ judged"};
    for (std::size_t c = 0; c < walls.size(); ++c) h.push_back(std::to_string(c + 1));
    Table c(h);
    c.left_align(0);
    for (std::size_t a = 0; a < walls.size(); ++a) {
      std::vector<std::string> cells = {std::to_string(a + 1) + " (" + stiffness_text(walls[a].get<double>()) + ")"};
      for (const auto& v : r["confusion_percent"][a]) cells.push_back(percent(v.is_number() ? v.get<double>() : NAN));
      c.add_row(cells);
    }
    out += c.render();
  }
  return out;
}

std::string sensitivity_text(const nlohmann::json& report) {
  if (!report.contains("sensitivity")) return "";
  const auto& s = report["sensitivity"];
  const auto& h = s["headlines"];
  const bool time = h[0]["unit"] == "s";
  const auto value = [&](const nlohmann::json& v, std::size_t i) {
    const double x = v[i].is_number() ? v[i].get<double>() : NAN;
    return h[i]["unit"] == "s" ? fixed(x * 1e3, 1) : fixed(x, h[i]["unit"] == "%" ? 1 : 3);
  };
  const auto unit = [&](std::size_t i) {
    return h[i]["unit"] == "s" ? std::string(" (ms)") : h[i]["unit"] == "%" ? std::string(" (%)") : std::string();
  };
  Table t({"parameter", "low .. high", h[0]["name"].get<std::string>() + unit(0) + " low", "high", "swing",
           h[1]["name"].get<std::string>() + unit(1) + " low", "high"});
  t.left_align(0);
  t.left_align(1);
  for (const auto& p : s["parameters"]) {
    const double swing = p["swing"].is_number() ? p["swing"].get<double>() : NAN;
    char range[96];
    const std::string range_unit = p["unit"].get<std::string>();  // "1": dimensionless, no unit shown
    std::snprintf(range, sizeof range, "%.4g .. %.4g%s%s", p["low"].get<double>(), p["high"].get<double>(),
                  range_unit == "1" || range_unit.empty() ? "" : " ", range_unit == "1" ? "" : range_unit.c_str());
    t.add_row({p["parameter"].get<std::string>(), range, value(p["at_low"], 0), value(p["at_high"], 0),
               time ? fixed(swing * 1e3, 1) : fixed(swing, 1), value(p["at_low"], 1), value(p["at_high"], 1)});
  }
  return "\nsensitivity (" + s["stabilizer"].get<std::string>() + ", every participant the nominal observer; " +
         h[0]["name"].get<std::string>() + " " + value(s["nominal"], 0) + ", " + h[1]["name"].get<std::string>() +
         " " + value(s["nominal"], 1) + " at nominal), each parameter at its range's ends, sorted by swing:\n" +
         t.render();
}

void add_row(std::vector<nlohmann::json>& rows, const nlohmann::json& report, const std::string& label,
             const std::string& measure, const std::string& unit, double predicted, double spread,
             nlohmann::json paper) {
  rows.push_back({{"scene", report["name"]}, {"task", report["task"]}, {"stabilizer", label},
                  {"measure", measure}, {"unit", unit}, {"predicted", number_or_null(predicted)},
                  {"spread", number_or_null(spread)}, {"paper", paper}});
}

nlohmann::json paper_number(const nlohmann::json& paper, const char* key) {
  return paper.contains(key) && paper[key].is_number() ? paper[key] : nlohmann::json();
}
nlohmann::json paper_item(const nlohmann::json& paper, const char* key, std::size_t i) {
  return paper.contains(key) && paper[key].is_array() && i < paper[key].size() && paper[key][i].is_number()
             ? paper[key][i]
             : nlohmann::json();
}

}  // namespace

std::string study_text(const nlohmann::json& report) {
  std::string out = report["task"] == "contact" ? contact_text(report) : ranking_text(report);
  return out + sensitivity_text(report);
}

std::vector<nlohmann::json> study_rows(const nlohmann::json& report) {
  std::vector<nlohmann::json> rows;
  const auto& paper = report["paper"];
  for (const auto& r : report["results"]) {
    const std::string label = r["stabilizer"];
    if (report["task"] == "contact") {
      const auto& t = r["reaction_time"];
      add_row(rows, report, label, "reaction_time_a", "s", num(t, "mean_a"), num(t, "sd_a"), paper_number(paper, "mean_a"));
      add_row(rows, report, label, "reaction_time_b", "s", num(t, "mean_b"), num(t, "sd_b"), paper_number(paper, "mean_b"));
      add_row(rows, report, label, "mean_difference", "s", num(t, "mean_difference"),
              (num(t, "ci95_high") - num(t, "ci95_low")) / 2, paper_number(paper, "mean_difference"));
      add_row(rows, report, label, "mechanical_difference", "s", num(r, "mechanical_difference"), NAN, nullptr);
      add_row(rows, report, label, "perceptual_difference", "s", num(r, "perceptual_difference"), NAN, nullptr);
      add_row(rows, report, label, "t", "", num(t, "t"), NAN, paper_number(paper, "t"));
      add_row(rows, report, label, "df", "", num(t, "df"), NAN, paper_number(paper, "df"));
      add_row(rows, report, label, "p_two_sided", "", num(t, "p_two_sided"), NAN, nullptr);
      add_row(rows, report, label, "cohens_d_paired", "", num(t, "cohens_d_paired"), NAN,
              paper_number(paper, "cohens_d_paired"));
      add_row(rows, report, label, "analysed", "", num(r, "analysed"), NAN, paper_number(paper, "n"));
    } else {
      const auto& walls = r["walls"];
      for (std::size_t w = 0; w < walls.size(); ++w) {
        add_row(rows, report, label, "percent_correct_" + std::to_string(w + 1), "%",
                r["percent_correct"][w].is_number() ? r["percent_correct"][w].get<double>() : NAN, NAN,
                paper_item(paper, "percent_correct", w));
        for (std::size_t c = 0; c < walls.size(); ++c) {
          const auto& v = r["confusion_percent"][w][c];
          nlohmann::json p;
          if (paper.contains("confusion_percent") && paper["confusion_percent"].is_array() &&
              w < paper["confusion_percent"].size() &&
              paper["confusion_percent"][w].is_array() && c < paper["confusion_percent"][w].size())
            p = paper["confusion_percent"][w][c];
          add_row(rows, report, label, "confusion_" + std::to_string(w + 1) + "_" + std::to_string(c + 1), "%",
                  v.is_number() ? v.get<double>() : NAN, NAN, p);
        }
      }
      for (std::size_t k = 0; k < r["kendall_tau_mean"].size(); ++k) {
        const auto& m = r["kendall_tau_mean"][k];
        const auto& p = r["kendall_tau_pooled"][k];
        add_row(rows, report, label, "kendall_tau_mean_" + std::to_string(k + 1), "", m.is_number() ? m.get<double>() : NAN,
                NAN, paper_item(paper, "kendall_tau", k));
        add_row(rows, report, label, "kendall_tau_pooled_" + std::to_string(k + 1), "",
                p.is_number() ? p.get<double>() : NAN, NAN, paper_item(paper, "kendall_tau", k));
      }
      add_row(rows, report, label, "wall_moved_yes", "", num(r, "wall_moved_yes"), NAN, paper_number(paper, "wall_moved_yes"));
      add_row(rows, report, label, "vibration_yes", "", num(r, "vibration_yes"), NAN, paper_number(paper, "vibration_yes"));
    }
  }
  return rows;
}

}  // namespace haptic::bench::study
