#pragma once
// What the view server shows: a live run (LiveSource) or a recorded log
// (LogSource). Every call comes from the server's one thread.
#include <cstddef>
#include <filesystem>
#include <vector>

#include <boost/config.hpp>
#include <nlohmann/json.hpp>

namespace haptic::view {

class BOOST_SYMBOL_VISIBLE ViewSource {
 public:
  virtual ~ViewSource();
  // The "scene" message.
  virtual nlohmann::json scene() const = 0;
  // The latest "tick" message.
  virtual nlohmann::json tick() = 0;
  // A command object from a page; returns its "reply". Messages for every
  // page (a changed scene) go into `broadcast`.
  virtual nlohmann::json command(const nlohmann::json& message, std::vector<nlohmann::json>& broadcast) = 0;
  // Called at the display rate with the wall time since the last call, s:
  // "result" messages of changes that took effect go into `broadcast`.
  virtual void poll(double elapsed_s, std::vector<nlohmann::json>& broadcast) = 0;
  // The mesh file of object `index` (empty when it has none).
  virtual std::filesystem::path mesh_file(std::size_t index) const = 0;
};

}  // namespace haptic::view
