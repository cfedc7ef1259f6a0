#pragma once
// Subcommand registry of the `aerie` command line. Each subcommand lives in its own file
// (cmd_<name>.cpp) and registers itself with one statement, so modules add commands without
// touching main.cpp:
//
//   static const aerie::app::CommandRegistration reg{"fly", "Fly a control sequence", add_fly};
//
// The add function declares the subcommand's options on the CLI11 subcommand and returns the
// function to run when it is chosen. Exit codes: 0 ok, 2 bad input, 1 internal error.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace aerie::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;

using CommandRun = std::function<int()>;
using CommandSetup = CommandRun (*)(CLI::App& sub);

struct Command {
  std::string name;
  std::string summary;
  CommandSetup setup;
};

std::vector<Command>& command_registry();

struct CommandRegistration {
  CommandRegistration(std::string name, std::string summary, CommandSetup setup) {
    command_registry().push_back({std::move(name), std::move(summary), setup});
  }
};

}  // namespace aerie::app
