// `aerie doc types`: the reference of every registered type and slot, as markdown.
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>

#include "aerie/core/describe.hpp"
#include "command.hpp"
#include "scenario_options.hpp"

namespace aerie::app {
namespace {

struct DocOptions {
  std::string topic;
  std::string output;
  std::string check;
  ScenarioOptions plugins;
};

CommandRun add_doc(CLI::App& sub) {
  auto o = std::make_shared<DocOptions>();
  sub.add_option("topic", o->topic, "What to document: 'types' (every component type and slot)")
      ->required()
      ->check(CLI::IsMember({"types"}));
  sub.add_option("-o,--output", o->output, "Write to FILE instead of standard output")
      ->type_name("FILE");
  sub.add_option("--check", o->check,
                 "Compare with FILE instead of printing; exit 1 (and say how to regenerate) "
                 "when it differs. Used by the tests for docs/reference/types.md")
      ->type_name("FILE");
  add_plugin_option(sub, o->plugins);
  sub.footer(
      "The markdown lists, for every type registered with the factory (the built-in ones and "
      "those of any --plugin), its base type, description and slots with kind, SI unit, "
      "default, range and description.");
  return [o]() -> int {
    if (!load_plugins(o->plugins)) return kExitBadInput;
    const std::string md = core::types_markdown(core::Factory::instance());
    if (!o->check.empty()) {
      std::ifstream in(o->check);
      const std::string current((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
      if (current == md) return kExitOk;
      std::cerr << o->check << " is out of date with the registered types.\n"
                << "Regenerate it with: build/bin/aerie doc types -o " << o->check << '\n';
      return kExitInternal;
    }
    if (!o->output.empty()) {
      std::ofstream out(o->output);
      out << md;
      if (!out) {
        std::cerr << "aerie: cannot write " << o->output << '\n';
        return kExitBadInput;
      }
      return kExitOk;
    }
    std::cout << md;
    return kExitOk;
  };
}

const CommandRegistration kDoc{"doc", "Print reference documentation (doc types)", add_doc};

}  // namespace
}  // namespace aerie::app
