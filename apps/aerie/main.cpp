// The `aerie` command line: every subcommand registers itself (see command.hpp).
#include <algorithm>
#include <exception>
#include <iostream>
#include <map>

#include "command.hpp"

namespace aerie::app {
std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace aerie::app

int main(int argc, char** argv) {
  using namespace aerie::app;
  CLI::App app{"aerie: swarms of fixed-wing UAVs with real autopilots in the loop", "aerie"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "aerie 0.1.0");

  auto& commands = command_registry();
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  std::map<CLI::App*, CommandRun> runs;
  for (const auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    runs[sub] = c.setup(*sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }
  try {
    for (auto& [sub, run] : runs) {
      if (sub->parsed()) return run();
    }
  } catch (const std::exception& e) {
    std::cerr << "aerie: internal error: " << e.what() << '\n';
    return kExitInternal;
  }
  return kExitInternal;
}
