// `aerie check FILE [--syntax-only]`: validate a scenario without running it.
#include <iostream>
#include <memory>

#include "aerie/core/simulation.hpp"
#include "command.hpp"
#include "scenario_options.hpp"

namespace aerie::app {
namespace {

CommandRun add_check(CLI::App& sub) {
  auto o = std::make_shared<ScenarioOptions>();
  auto syntax_only = std::make_shared<bool>(false);
  auto seed = std::make_shared<std::uint64_t>(1);
  add_scenario_options(sub, *o);
  sub.add_option("--seed", *seed, "Seed for the generators' placement, as for run (default 1)")
      ->type_name("N");
  sub.add_flag("--syntax-only", *syntax_only,
               "Only preprocess and parse (no types or slots are checked); an #include that "
               "cannot be found is a warning. For foreign files such as the MIXR examples");
  sub.footer(
      "Reads FILE, builds the simulation tree and initialises it as run does (generators "
      "expanded and placed, aircraft loaded and trimmed, owners checked), and reports every "
      "problem as file:line:col: error: message (with the include chain). The player count is "
      "after expansion. Exit code 0 when the scenario "
      "is valid, 2 when it is not.");
  return [o, syntax_only, seed]() -> int {
    if (*syntax_only) {
      if (!load_plugins(*o)) return kExitBadInput;
      edl::ReadOptions r = read_options(*o);
      r.missing_includes_are_warnings = true;
      edl::SourceManager sources;
      edl::Diagnostics diags;
      const auto doc = edl::read_file(o->file, r, sources, diags);
      const std::string messages = diags.format(sources);
      if (!messages.empty()) std::cerr << messages;
      if (!doc || diags.has_errors()) {
        std::cerr << o->file << ": " << diags.error_count() << " error(s)\n";
        return kExitBadInput;
      }
      std::cout << o->file << ": syntax OK (" << doc->items.size() << " top-level item(s))\n";
      return kExitOk;
    }
    const auto s = load_scenario_or_report(*o);
    if (!s) return kExitBadInput;
    // The same build step as `run`: generators placed, aircraft loaded and trimmed.
    if (!initialize_or_report(*s, o->file, 0, -1, *seed)) return kExitBadInput;
    std::cout << o->file << ": OK (" << s->sim().players().size() << " players)\n";
    return kExitOk;
  };
}

const CommandRegistration kCheck{"check", "Validate a scenario file", add_check};

}  // namespace
}  // namespace aerie::app
