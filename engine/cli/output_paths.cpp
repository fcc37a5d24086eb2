// Output paths checked before the work: a run on a real rig is not repeated
// because its log had nowhere to go.
#include <unistd.h>

#include <filesystem>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "command.hpp"
#include "haptic/errors.hpp"

namespace haptic::cli {
namespace fs = std::filesystem;

void prepare_output_file(const std::string& path, const std::string& option) {
  if (path.empty()) return;
  const fs::path file(path);
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code ec;
  const std::string head = option + " " + path + ": ";
  if (!fs::exists(folder, ec))
    throw Error(head + "the folder " + folder.string() + " does not exist (create it, or write elsewhere); "
                "nothing was run");
  if (!fs::is_directory(folder, ec)) throw Error(head + folder.string() + " is not a folder; nothing was run");
  if (fs::is_directory(file, ec)) throw Error(head + "is a folder; give a file name; nothing was run");
  const bool existed = fs::exists(file, ec);
  // Opening for append is the real test (permissions, a read-only file system) and changes nothing.
  if (!std::ofstream(file, std::ios::app))
    throw Error(head + "cannot be written (" + std::string(std::strerror(errno)) + "); nothing was run");
  if (!existed) fs::remove(file, ec);
}

void prepare_output_dir(const std::string& path, const std::string& option) {
  if (path.empty()) return;
  std::error_code ec;
  const std::string head = option + " " + path + ": ";
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw Error(head + "is a file, not a folder; nothing was run");
  fs::create_directories(path, ec);
  if (ec) throw Error(head + "cannot create the folder (" + ec.message() + "); nothing was run");
  if (::access(path.c_str(), W_OK) != 0)
    throw Error(head + "the folder cannot be written (" + std::string(std::strerror(errno)) + "); nothing was run");
}

}  // namespace haptic::cli
