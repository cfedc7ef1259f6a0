#pragma once
// Where the Python plot tools are: beside the source tree the executable was built in
// (build/bin/aerie -> tools/), or installed (bin/aerie -> share/aerie/tools/); failing both
// (an executable copied elsewhere), in the data folders the aircraft are looked up in:
// $AERIE_DATA_DIR, the install prefix's share/aerie, the source tree it was built from.
// Header-only, as the other helpers of the command line.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#ifndef AERIE_APP_INSTALL_DATA_DIR
#define AERIE_APP_INSTALL_DATA_DIR ""
#endif
#ifndef AERIE_APP_SOURCE_DIR
#define AERIE_APP_SOURCE_DIR ""
#endif

namespace aerie::app {

// tools/<script>, or empty when it cannot be found. `env`, when set in the environment, wins.
inline std::filesystem::path find_tool(const std::string& script, const char* env) {
  namespace fs = std::filesystem;
  if (const char* given = std::getenv(env)) return given;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path();
         dir = dir.parent_path()) {
      for (const fs::path& c : {dir / "tools" / script, dir / "share/aerie/tools" / script}) {
        if (fs::exists(c, ec)) return c;
      }
    }
  }
  const char* data_env = std::getenv("AERIE_DATA_DIR");
  for (const char* dir : {data_env, AERIE_APP_INSTALL_DATA_DIR, AERIE_APP_SOURCE_DIR}) {
    if (dir == nullptr || *dir == '\0') continue;
    fs::path c = fs::path(dir) / "tools" / script;
    if (fs::exists(c, ec)) return c;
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
