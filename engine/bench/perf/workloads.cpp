#include "haptic/bench/perf/workloads.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "haptic/errors.hpp"

extern char** environ;

namespace haptic::bench {

std::vector<Workload> read_workloads(const nlohmann::json& document, const std::string& file) {
  if (!document.is_object() || !document.contains("workloads") || !document["workloads"].is_array() ||
      document["workloads"].empty())
    throw Error(file + ": expected {\"workloads\": [{\"name\", \"description\", \"args\": [...]}, ...]}");
  std::vector<Workload> out;
  for (std::size_t i = 0; i < document["workloads"].size(); ++i) {
    const auto& w = document["workloads"][i];
    const std::string where = file + ": workloads." + std::to_string(i);
    if (!w.is_object() || !w.contains("name") || !w["name"].is_string() || w["name"].get<std::string>().empty())
      throw Error(where + ".name: a workload needs a name (a string)");
    if (!w.contains("args") || !w["args"].is_array() || w["args"].empty())
      throw Error(where + ".args: the command's arguments after `haptic`, as a list of strings");
    Workload workload;
    workload.name = w["name"].get<std::string>();
    workload.description = w.value("description", "");
    for (const auto& a : w["args"]) {
      if (!a.is_string()) throw Error(where + ".args: every argument is a string, found " + a.dump());
      workload.args.push_back(a.get<std::string>());
    }
    out.push_back(std::move(workload));
  }
  return out;
}

namespace {
double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }
}  // namespace

WorkloadRun run_workload(const std::string& binary, const Workload& workload) {
  const std::string what = "workload " + workload.name + " (" + binary + ")";
  if (!std::filesystem::is_regular_file(binary)) throw Error(what + ": no such binary");
  std::string output_file = (std::filesystem::temp_directory_path() / "haptic-workload-XXXXXX").string();
  const int output_fd = mkstemp(output_file.data());
  if (output_fd < 0) throw Error(what + ": cannot create a file for its output: " + std::strerror(errno));
  close(output_fd);

  std::vector<std::string> args{binary};
  args.insert(args.end(), workload.args.begin(), workload.args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "HAPTIC_PLUGIN_PATH=", 19) != 0) envp.push_back(*e);
  envp.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, output_file.c_str(), O_WRONLY | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  const int spawned = posix_spawn(&pid, binary.c_str(), &files, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) {
    std::filesystem::remove(output_file);
    throw Error(what + ": cannot start it: " + std::strerror(spawned));
  }
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  WorkloadRun run;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.cpu_s = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  run.max_rss_MiB = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  {
    std::ifstream in(output_file);
    std::ostringstream text;
    text << in.rdbuf();
    run.output = text.str();
  }
  std::filesystem::remove(output_file);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string args_text;
    for (const auto& a : workload.args) args_text += " " + a;
    throw Error(what + ": `haptic" + args_text + "` " +
                (WIFEXITED(status) ? "exited with " + std::to_string(WEXITSTATUS(status))
                                   : "was killed by signal " + std::to_string(WTERMSIG(status))) +
                " (run it by hand to see why)");
  }
  return run;
}

std::string results_of(const std::string& output) {
  std::istringstream in(output);
  std::string out, line;
  while (std::getline(in, line))
    if (line.find(" s wall") == std::string::npos) out += line + "\n";
  return out;
}

}  // namespace haptic::bench
