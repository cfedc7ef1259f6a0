#pragma once
// Options shared by every subcommand that reads a scenario: the file, -D NAME[=VALUE],
// -I DIR and --plugin LIB.so, and the steps they all take: load plugins, read, build, and
// print every problem. Header-only because the aerie target compiles only main.cpp and the
// cmd_*.cpp files.
//
// -D, -I and --plugin take one value per use, so they may come before or after the file
// (`aerie run -I DIR my.epp`): CLI11 lets a vector option take every following word
// unless told otherwise, and it took the file.

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "aerie/core/plugin.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/edl/reader.hpp"
#include "command.hpp"

namespace aerie::app {

struct ScenarioOptions {
  std::string file;
  std::vector<std::string> defines;
  std::vector<std::string> include_dirs;
  std::vector<std::string> plugins;
};

inline void add_plugin_option(CLI::App& sub, ScenarioOptions& o) {
  sub.add_option("--plugin", o.plugins,
                 "Load a shared library that registers more component types (repeatable); "
                 "plugins are loaded before the scenario is read")
      ->allow_extra_args(false)
      ->type_name("LIB.so");
}

inline void add_scenario_options(CLI::App& sub, ScenarioOptions& o) {
  sub.add_option("file", o.file, "Scenario file (.edl or .epp)")->required()->type_name("FILE");
  sub.add_option("-D,--define", o.defines,
                 "Define a preprocessor macro, as for cpp: NAME (as 1), NAME=VALUE, or NAME= "
                 "(as empty) (repeatable)")
      ->allow_extra_args(false)
      ->type_name("NAME[=VALUE]");
  sub.add_option("-I,--include-dir", o.include_dirs,
                 "Search DIR for #include files after the including file's folder (repeatable)")
      ->allow_extra_args(false)
      ->type_name("DIR");
  add_plugin_option(sub, o);
}

// Loads the plugins; prints the reason and returns false on the first that fails.
inline bool load_plugins(const ScenarioOptions& o) {
  for (const auto& p : o.plugins) {
    const std::string error = core::load_plugin(p);
    if (!error.empty()) {
      std::cerr << "aerie: cannot load plugin " << p << ": " << error << '\n';
      return false;
    }
  }
  return true;
}

// As cpp: `-D NAME` defines NAME as 1, `-D NAME=VALUE` as VALUE, `-D NAME=` as empty.
inline edl::ReadOptions read_options(const ScenarioOptions& o) {
  edl::ReadOptions r;
  for (const auto& d : o.include_dirs) r.include_dirs.emplace_back(d);
  for (const auto& d : o.defines) {
    const auto eq = d.find('=');
    if (eq == std::string::npos) {
      r.defines.emplace_back(d, "1");
    } else {
      r.defines.emplace_back(d.substr(0, eq), d.substr(eq + 1));
    }
  }
  return r;
}

// Loads plugins, reads and builds the scenario, and prints all problems to stderr. Returns
// null (exit code 2 for the caller) when anything was wrong.
inline std::unique_ptr<core::LoadedScenario> load_scenario_or_report(const ScenarioOptions& o) {
  if (!load_plugins(o)) return nullptr;
  auto s = core::load_scenario(o.file, read_options(o));
  const std::string messages = s->messages();
  if (!messages.empty()) std::cerr << messages;
  if (!s->ok()) {
    std::cerr << o.file << ": " << s->diags.error_count() << " error(s)\n";
    return nullptr;
  }
  return s;
}

// Applies the --threads / --bg-threads overrides (0 and -1 keep the scenario's numTcThreads,
// or the automatic choice when it gives none, and numBgThreads) and initialises the simulation with
// `seed`: the build step that `check` and `run` share (generators expanded, aircraft found, loaded
// and trimmed, owners checked). Prints the refusals as file:line:col: error: ... and returns false
// (bad input) on any.
inline bool initialize_or_report(core::LoadedScenario& s, const std::string& file, unsigned threads,
                                 int bg_threads, std::uint64_t seed) {
  core::Simulation& sim = s.sim();
  const unsigned bg = bg_threads >= 0 ? static_cast<unsigned>(bg_threads) : sim.bg_threads();
  sim.set_threads(threads, bg);
  edl::Diagnostics diags;
  const bool ok = sim.initialize(seed, diags);
  const std::string messages = diags.format(s.sources);
  if (!messages.empty()) std::cerr << messages;
  if (!ok) std::cerr << file << ": " << diags.error_count() << " error(s)\n";
  return ok;
}

// What a run's statistics file records about the run itself.
inline core::RunInfo run_info(const std::string& scenario, const core::Simulation& sim,
                              const core::RunOptions& opt, std::uint64_t seed,
                              const core::RunResult& res) {
  core::RunInfo info;
  info.scenario = scenario;
  info.players = sim.players().size();
  info.tc_threads = sim.tc_threads();
  info.bg_threads = sim.bg_threads();
  info.realtime = opt.realtime;
  info.seed = seed;
  info.sim_duration_s = sim.time_s();
  info.wall_duration_s = res.wall_s;
  info.interrupted = res.interrupted;
  return info;
}

}  // namespace aerie::app
