// haptic claims: the paper's claims as the benchmark reads them.
//   haptic claims definitions     the definition of every kind of claim (docs/claims.md)
#include <cstdio>

#include "command.hpp"
#include "haptic/bench/verdicts/claim_definitions.hpp"

namespace haptic::cli {
namespace {

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("claims", "The seed paper's claims: their definitions, and where they hold");
  cmd->require_subcommand(1);
  auto* definitions = cmd->add_subcommand(
      "definitions", "Print every kind of claim: the seed's words, the measure that reads them, why (markdown)");
  definitions->callback([] { std::fputs(bench::claim_definitions_markdown().c_str(), stdout); });
}

const CommandRegistration registration{&setup};

}  // namespace
}  // namespace haptic::cli
