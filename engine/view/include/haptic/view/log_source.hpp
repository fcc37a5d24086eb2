#pragma once
// The view of a recorded log (haptic run --record): the rows play back at a
// chosen speed, with pause and seek. Contacts are not in a log: the one
// shown is the proxy, with the normal along proxy - position.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <boost/config.hpp>

#include "haptic/scene.hpp"
#include "haptic/view/messages.hpp"
#include "haptic/view/view_source.hpp"

namespace haptic::view {

class BOOST_SYMBOL_VISIBLE LogSource final : public ViewSource {
 public:
  // `scene` (optional) gives the objects to draw. `device` picks one device
  // of a log of several ("NAME." columns). Throws Error naming the file,
  // line and column of what is wrong.
  LogSource(const std::filesystem::path& csv, const Scene* scene, const std::string& device = {});

  nlohmann::json scene() const override;
  nlohmann::json tick() override;
  nlohmann::json command(const nlohmann::json& message, std::vector<nlohmann::json>& broadcast) override;
  void poll(double elapsed_s, std::vector<nlohmann::json>& broadcast) override;
  std::filesystem::path mesh_file(std::size_t index) const override;

  std::size_t rows() const { return rows_; }
  double start_s() const { return time_.front(); }
  double end_s() const { return time_.back(); }
  double time_s() const { return now_s_; }
  bool playing() const { return playing_; }
  double speed() const { return speed_; }

 private:
  std::size_t row_at(double time_s) const;  // the last row at or before time_s
  double value(std::size_t row, std::optional<std::size_t> column) const;

  std::filesystem::path file_;
  SceneSummary summary_;
  std::vector<std::string> columns_;
  std::vector<double> data_;  // row-major
  std::size_t rows_ = 0;
  std::vector<double> time_;
  // Columns the player uses; position, force and time are required.
  struct Columns {
    std::size_t time = 0;
    std::size_t position[3] = {};
    std::size_t force[3] = {};
    std::optional<std::size_t> velocity[3], force_cmd[3], proxy[3], penetration, contacts;
    std::vector<std::size_t> signals;
  } c_;
  std::vector<std::string> signal_names_;
  double now_s_ = 0.0;
  bool playing_ = true;
  double speed_ = 1.0;
};

}  // namespace haptic::view
