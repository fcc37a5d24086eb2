#include "haptic/bench/report/run_spool.hpp"

#include <cerrno>
#include <cstring>
#include <string>

#include "haptic/errors.hpp"

namespace haptic::bench {
namespace {

// A value's dump(2) as it reads nested `depth` spaces deep: dump() indents
// the lines after the first by the depth, and JSON text has no raw newline
// inside a string, so every '\n' starts a line.
std::string nested(const nlohmann::json& value, std::size_t depth) {
  const std::string text = value.dump(2);
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (char c : text) {
    out += c;
    if (c == '\n') out.append(depth, ' ');
  }
  return out;
}

}  // namespace

RunSpool::RunSpool() : file_(std::tmpfile()) {
  if (!file_) throw Error(std::string("bench --json: cannot make a temporary file for the runs: ") + std::strerror(errno));
}

void RunSpool::add(const nlohmann::json& run) {
  // An element of "runs", itself a member of the report: 4 spaces deep.
  const std::string text = (runs_ ? ",\n    " : "    ") + nested(run, 4);
  if (std::fwrite(text.data(), 1, text.size(), file_.get()) != text.size())
    throw Error(std::string("bench --json: cannot write the runs' temporary file: ") + std::strerror(errno));
  ++runs_;
}

void RunSpool::write(std::ostream& out, const nlohmann::json& head) const {
  // The members in the order dump() writes them (an object's keys, sorted).
  out << "{";
  bool first = true;
  for (const auto& [key, value] : head.items()) {
    out << (first ? "\n  " : ",\n  ") << nlohmann::json(key).dump() << ": ";
    first = false;
    if (key != "runs" || runs_ == 0) {
      out << nested(value, 2);
      continue;
    }
    out << "[\n";
    std::FILE* f = file_.get();
    std::fflush(f);
    std::rewind(f);
    char buffer[1 << 16];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) out.write(buffer, static_cast<std::streamsize>(n));
    if (std::ferror(f)) throw Error("bench --json: cannot read back the runs' temporary file");
    std::fseek(f, 0, SEEK_END);
    out << "\n  ]";
  }
  out << (first ? "}" : "\n}");
}

}  // namespace haptic::bench
