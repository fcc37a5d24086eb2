// `zwidth merge` and `map merge`: the slice files of --shard I/N read,
// joined by their kind's merge and written as the unsplit run's JSON.
#include <cstdio>
#include <fstream>
#include <memory>

#include "command.hpp"
#include "haptic/bench/report/report.hpp"
#include "haptic/errors.hpp"

namespace haptic::cli {

CLI::App* add_merge_subcommand(CLI::App& command, SliceMerge merge, const std::string& items_key,
                               const std::string& what) {
  struct Files {
    std::string out;
    std::vector<std::string> inputs;
  };
  auto files = std::make_shared<Files>();
  auto* sub = command.add_subcommand("merge", "Join the JSON files of --shard slices into the unsplit " + what +
                                                  "'s JSON");
  sub->add_option("out", files->out, "Merged JSON to write")->required();
  sub->add_option("inputs", files->inputs, "Slice JSON files")->required();
  const std::string name = command.get_name() + " merge";
  sub->callback([files, merge, items_key, name] {
    prepare_output_file(files->out, name);
    std::vector<nlohmann::json> slices;
    for (const auto& f : files->inputs) slices.push_back(bench::read_json_file(f));
    const nlohmann::json merged = merge(slices, files->inputs);
    std::ofstream out(files->out);
    if (!out) throw Error("cannot write " + files->out);
    out << merged.dump(2) << "\n";
    std::printf("merged %zu %s from %zu slices into %s\n", merged[items_key].size(), items_key.c_str(), slices.size(),
                files->out.c_str());
  });
  return sub;
}

}  // namespace haptic::cli
