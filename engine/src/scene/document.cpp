#include "document.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "../schema/hints.hpp"
#include "haptic/errors.hpp"
#include "haptic/scene.hpp"

namespace haptic::scene_files {
namespace fs = std::filesystem;
using nlohmann::json;
using schema::join;

namespace {

std::string read_text(const fs::path& file, const std::string& display, const char* what) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw SceneError(display + ": cannot open " + what + " (" + std::strerror(EISDIR) + ")");
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const int error = errno ? errno : ENOENT;
    throw SceneError(display + ": cannot open " + what + " (" + std::strerror(error) + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(display + ": cannot read " + what);
  return text.str();
}

// nlohmann reports the byte offset of the last character it read (1-based);
// turn it into the line and column an editor shows.
std::string syntax_error(const std::string& display, const std::string& text,
                         const json::parse_error& e) {
  const std::size_t offset = std::min<std::size_t>(e.byte ? e.byte - 1 : 0, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  const std::size_t column = offset - line_start + 1;
  // what() is "[json.exception.parse_error.101] parse error at line L, column C: syntax error while ...".
  std::string what = e.what();
  if (const auto colon = what.find(": "); what.starts_with("[json.exception") && colon != std::string::npos)
    what = what.substr(colon + 2);
  if (what.starts_with("syntax error ")) what = what.substr(13);
  return display + ":" + std::to_string(line) + ":" + std::to_string(column) + ": syntax error: " +
         what;
}

// JSON keeps the last of two equal keys in an object; in a scene that is a
// silent typo ("stiffness" written twice), so the parse refuses it. Follows
// the parser's events to know the JSON path of the object.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string display) : display_(std::move(display)) {}

  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        if (!frames_.empty() && frames_.back().array)
          path_.push_back(std::to_string(frames_.back().next_index++));
        frames_.push_back({event == E::array_start, 0, {}});
        break;
      case E::key: {
        const std::string key = parsed.get<std::string>();
        if (!frames_.back().keys.insert(key).second) {
          path_.push_back(key);
          throw SceneError(display_ + ": " + join(path_, ".") +
                           ": duplicate key (JSON would keep only the last value)");
        }
        path_.push_back(key);
        break;
      }
      case E::value:
        if (frames_.empty()) break;  // a document that is a single value
        if (frames_.back().array)
          ++frames_.back().next_index;
        else
          path_.pop_back();
        break;
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        if (!frames_.empty()) path_.pop_back();  // the key or index of the finished container
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    std::size_t next_index;
    std::set<std::string> keys;
  };
  std::string display_;
  std::vector<Frame> frames_;
  std::vector<std::string> path_;
};

}  // namespace

json read_json(const fs::path& file, const std::string& display, const char* what) {
  const std::string text = read_text(file, display, what);
  try {
    return json::parse(text, DuplicateKeyCheck(display), /*allow_exceptions=*/true,
                       /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    throw SceneError(syntax_error(display, text, e));
  } catch (const json::out_of_range& e) {
    // The parser's only one (406): a number beyond a double, e.g. 1e999,
    // reported without its place; the first occurrence of it gives the line.
    const std::string what = e.what();
    const auto open = what.find('\'');
    const auto close = what.rfind('\'');
    const std::string number =
        open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const std::size_t at = number.empty() ? std::string::npos : text.find(number);
    const std::string place =
        at == std::string::npos ? "" : ":" + std::to_string(1 + std::count(text.begin(), text.begin() + at, '\n'));
    throw SceneError(display + place + ": the number " + number +
                     " is too large for a double (at most about 1.8e308)");
  }
}


}  // namespace haptic::scene_files

namespace haptic {

nlohmann::json read_json_document(const std::filesystem::path& file, const char* what) {
  return scene_files::read_json(file, file.string(), what);
}

}  // namespace haptic
