// `aerie dump FILE`: print the resolved simulation tree.
#include <iostream>
#include <memory>

#include "aerie/core/describe.hpp"
#include "command.hpp"
#include "scenario_options.hpp"

namespace aerie::app {
namespace {

CommandRun add_dump(CLI::App& sub) {
  auto o = std::make_shared<ScenarioOptions>();
  auto seed = std::make_shared<std::uint64_t>(1);
  add_scenario_options(sub, *o);
  sub.add_option("--seed", *seed, "Seed for the generators' placement, as for run (default 1)")
      ->type_name("N");
  sub.footer(
      "Prints every component of the tree: its label, type and origin (file:line:col with "
      "the include chain), every slot with its value in SI units (m, rad, s, m/s, Hz; slots "
      "the file did not give are marked '(default)'), then its children. Exit code 2 when "
      "the scenario has errors. The tree is shown after the build step that run takes "
      "(generators such as RandomSwarm placed with --seed), so each generated UAV shows where "
      "it starts (initXPos, initYPos, initAlt, initHeading).");
  return [o, seed]() -> int {
    const auto s = load_scenario_or_report(*o);
    if (!s) return kExitBadInput;
    if (!initialize_or_report(*s, o->file, 0, -1, *seed)) return kExitBadInput;
    std::cout << core::dump_tree(*s->station, core::Factory::instance());
    return kExitOk;
  };
}

const CommandRegistration kDump{"dump", "Print the resolved simulation tree in SI units", add_dump};

}  // namespace
}  // namespace aerie::app
