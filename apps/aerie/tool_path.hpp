#pragma once
// Where the Python plot tools are: beside the source tree the executable was built in
// (build/bin/aerie -> tools/), or installed (bin/aerie -> share/aerie/tools/). Header-only,
// as the other helpers of the command line.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace aerie::app {

// tools/<script>, or empty when it cannot be found. `env`, when set in the environment, wins.
inline std::filesystem::path find_tool(const std::string& script, const char* env) {
  namespace fs = std::filesystem;
  if (const char* given = std::getenv(env)) return given;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path();
       dir = dir.parent_path()) {
    for (const fs::path& c : {dir / "tools" / script, dir / "share/aerie/tools" / script}) {
      if (fs::exists(c, ec)) return c;
    }
  }
  return {};
}

// The command that starts a tool: the script itself when it is executable, so that its
// #!/usr/bin/python3 (Debian's, with python3-matplotlib) runs it rather than whatever python3
// is first on PATH.
inline std::string tool_command(const std::filesystem::path& tool, const std::string& quoted) {
  return access(tool.c_str(), X_OK) == 0 ? quoted : "python3 " + quoted;
}

}  // namespace aerie::app
