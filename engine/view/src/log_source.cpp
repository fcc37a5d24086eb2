#include "haptic/view/log_source.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "haptic/errors.hpp"

namespace haptic::view {
namespace {

constexpr double kMinSpeed = 0.01, kMaxSpeed = 100.0;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::string strip_cr(std::string s) {
  if (!s.empty() && s.back() == '\r') s.pop_back();
  return s;
}

}  // namespace

LogSource::LogSource(const std::filesystem::path& csv, const Scene* scene, const std::string& device) : file_(csv) {
  const std::string where = csv.string();
  std::ifstream in(csv);
  if (!in) throw Error(where + ": cannot read the log");
  std::string line;
  if (!std::getline(in, line)) throw Error(where + ": the log is empty (expected a header line of column names)");
  columns_ = split(strip_cr(line));

  auto find = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto it = std::find(columns_.begin(), columns_.end(), name);
    if (it == columns_.end()) return std::nullopt;
    return static_cast<std::size_t>(it - columns_.begin());
  };
  // A log of several devices prefixes each device's columns with "NAME.".
  std::vector<std::string> devices;
  for (const auto& col : columns_)
    if (col.size() > 4 && col.ends_with(".x_m")) devices.push_back(col.substr(0, col.size() - 4));
  std::string prefix;
  if (!device.empty()) {
    if (std::find(devices.begin(), devices.end(), device) == devices.end())
      throw Error(where + ": no device \"" + device + "\" in the log" +
                  (devices.empty() ? std::string(" (it has one device; leave --device out)")
                                   : " (it has " + join(devices) + ")"));
    prefix = device + ".";
  } else if (!find("x_m") && !devices.empty()) {
    throw Error(where + ": the log has several devices (" + join(devices) + "); --device NAME picks one");
  }
  auto required = [&](const std::string& name) {
    const auto c = find(name);
    if (!c) throw Error(where + ": line 1: no column \"" + name + "\" (a log of haptic run --record has it)");
    return *c;
  };
  const char* axes[3] = {"x", "y", "z"};
  c_.time = required("time_s");
  for (int i = 0; i < 3; ++i) {
    c_.position[i] = required(prefix + axes[i] + "_m");
    c_.force[i] = required(prefix + "f" + axes[i] + "_N");
    c_.velocity[i] = find(prefix + "v" + axes[i] + "_m_per_s");
    c_.force_cmd[i] = find(prefix + "f" + axes[i] + "_cmd_N");
    c_.proxy[i] = find(prefix + "proxy_" + axes[i] + "_m");
  }
  c_.penetration = find(prefix + "penetration_m");
  c_.contacts = find(prefix + "contacts");
  const std::string stabilizer_prefix = prefix + "stabilizer.";
  for (std::size_t i = 0; i < columns_.size() && c_.signals.size() < ServoSnapshot::kMaxSignals; ++i)
    if (columns_[i].rfind(stabilizer_prefix, 0) == 0) {
      c_.signals.push_back(i);
      signal_names_.push_back(columns_[i].substr(stabilizer_prefix.size()));
    }

  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    line = strip_cr(line);
    if (line.empty()) continue;
    const auto fields = split(line);
    if (fields.size() != columns_.size())
      throw Error(where + ": line " + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                  " values for " + std::to_string(columns_.size()) + " columns");
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const char* begin = fields[i].c_str();
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      // An underflow to a denormal is a value (a decayed energy), and so is
      // "inf" as the recorder writes it; a finite number too large is not.
      const bool overflow = std::isinf(v) && fields[i].find_first_of("iI") == std::string::npos;
      if (end == begin || *end != '\0' || overflow)
        throw Error(where + ": line " + std::to_string(line_number) + ", column " + std::to_string(i + 1) + " (" +
                    columns_[i] + "): \"" + fields[i].substr(0, 40) + "\" is not a number");
      data_.push_back(v);
    }
    const double t = data_[rows_ * columns_.size() + c_.time];
    if (!std::isfinite(t) || (!time_.empty() && t < time_.back()))
      throw Error(where + ": line " + std::to_string(line_number) + ": time_s " + fields[c_.time] +
                  " is not finite or goes back in time");
    time_.push_back(t);
    ++rows_;
  }
  if (rows_ == 0) throw Error(where + ": the log has a header but no rows");
  now_s_ = time_.front();

  summary_.mode = "log";
  summary_.name = scene ? scene->name : csv.stem().string();
  summary_.description = "recorded log " + csv.filename().string();
  summary_.device_name = device.empty() ? (scene ? scene->devices[0].device.plugin : std::string("recorded")) : device;
  if (scene) summary_.objects = scene->objects;
  summary_.stabilizer = scene ? scene->devices[0].stabilizer.plugin : "recorded";
  summary_.controls = false;
  summary_.playback = {{"duration_s", end_s() - start_s()}, {"rows", rows_}};
}

double LogSource::value(std::size_t row, std::optional<std::size_t> column) const {
  return column ? data_[row * columns_.size() + *column] : 0.0;
}

std::size_t LogSource::row_at(double t) const {
  const auto it = std::upper_bound(time_.begin(), time_.end(), t);
  return it == time_.begin() ? 0 : static_cast<std::size_t>(it - time_.begin()) - 1;
}

nlohmann::json LogSource::scene() const { return scene_message(summary_); }

nlohmann::json LogSource::tick() {
  const std::size_t r = row_at(now_s_);
  ServoSnapshot snap;
  snap.sequence = r;
  TickRecord& t = snap.tick;
  t.time_s = time_[r];
  for (int i = 0; i < 3; ++i) {
    t.device.position_m[i] = value(r, c_.position[i]);
    t.applied_force_N[i] = value(r, c_.force[i]);
    t.device.velocity_m_per_s[i] = value(r, c_.velocity[i]);
    t.commanded_force_N[i] = c_.force_cmd[i] ? value(r, c_.force_cmd[i]) : t.applied_force_N[i];
    t.proxy_m[i] = c_.proxy[i] ? value(r, c_.proxy[i]) : t.device.position_m[i];
  }
  t.penetration_m = value(r, c_.penetration);
  const double contacts = value(r, c_.contacts);  // NaN and nonsense count as none
  t.contact_count = contacts >= 1.0 && contacts < 1e6 ? static_cast<std::size_t>(contacts) : 0;
  const Eigen::Vector3d gap = t.proxy_m - t.device.position_m;
  if (t.contact_count > 0 && gap.norm() > 0) {
    Contact& c = snap.contacts[0];
    c.point_world_m = t.proxy_m;
    c.normal_world = gap.normalized();
    c.depth_m = t.penetration_m;
    snap.contacts_shown = 1;
  }
  snap.signal_count = c_.signals.size();
  for (std::size_t i = 0; i < c_.signals.size(); ++i) snap.signals[i] = value(r, c_.signals[i]);
  snap.stabilizer = summary_.stabilizer;
  snap.running = true;
  nlohmann::json m = tick_message(snap, signal_names_, "");
  m["playback"] = {{"playing", playing_}, {"speed", speed_}, {"duration_s", end_s() - start_s()},
                   {"start_s", start_s()}, {"end_s", end_s()}};
  return m;
}

nlohmann::json LogSource::command(const nlohmann::json& message, std::vector<nlohmann::json>&) {
  const std::string type = message["type"].get<std::string>();
  auto number = [&](const char* key) -> std::optional<double> {
    if (!message.contains(key) || !message[key].is_number()) return std::nullopt;
    return message[key].get<double>();
  };
  if (type == "play") {
    if (now_s_ >= end_s()) now_s_ = start_s();  // at the end, play starts over
    playing_ = true;
    return reply(message, true, "playing");
  }
  if (type == "pause") {
    playing_ = false;
    return reply(message, true, "paused");
  }
  if (type == "seek") {
    const auto t = number("time_s");
    if (!t || !(*t >= start_s() && *t <= end_s()))
      return reply(message, false, "seek needs \"time_s\" within the log, " + std::to_string(start_s()) + " to " +
                                       std::to_string(end_s()) + " s");
    now_s_ = *t;
    return reply(message, true, "at " + std::to_string(*t) + " s");
  }
  if (type == "speed") {
    const auto s = number("speed");
    if (!s || !(*s >= kMinSpeed && *s <= kMaxSpeed))
      return reply(message, false, "speed needs \"speed\" from 0.01 to 100 (1 = real time)");
    speed_ = *s;
    return reply(message, true, "speed " + std::to_string(*s));
  }
  if (type == "swap" || type == "stiffness" || type == "stop")
    return reply(message, false, "a recorded log cannot be changed: \"" + type + "\" needs a live run (haptic run --view)");
  return reply(message, false, "unknown command \"" + type + "\"; a log takes play, pause, seek and speed");
}

void LogSource::poll(double elapsed_s, std::vector<nlohmann::json>&) {
  if (!playing_) return;
  now_s_ += speed_ * std::max(0.0, elapsed_s);
  if (now_s_ >= end_s()) {
    now_s_ = end_s();
    playing_ = false;
  }
}

std::filesystem::path LogSource::mesh_file(std::size_t index) const {
  return view::mesh_file(summary_.objects, index);
}

}  // namespace haptic::view
