#include "aerie/core/plugin.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <sstream>

#include "aerie/core/factory.hpp"

namespace aerie::core {

std::filesystem::path find_plugin(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (name.find('/') != std::string::npos || fs::exists(name, ec)) return name;
  const char* path = std::getenv("AERIE_PLUGIN_PATH");
  if (path == nullptr) return {};
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    for (const std::string& file : {name, "lib" + name + ".so", name + ".so"}) {
      fs::path candidate = fs::path(dir) / file;
      if (fs::is_regular_file(candidate, ec)) return candidate;
    }
  }
  return {};
}

std::string load_plugin(const std::string& name_or_path) {
  const std::filesystem::path path = find_plugin(name_or_path);
  std::error_code ec;
  if (path.empty()) {
    const char* dirs = std::getenv("AERIE_PLUGIN_PATH");
    return "no such file, and not found in AERIE_PLUGIN_PATH (" +
           std::string(dirs != nullptr ? dirs : "unset") + ")";
  }
  if (!std::filesystem::exists(path, ec)) return "no such file: " + path.string();
  // A path without a slash would make dlopen search the library path instead.
  const std::filesystem::path full = std::filesystem::absolute(path, ec);
  Factory& factory = Factory::instance();
  factory.begin_plugin(full.string());
  void* handle = dlopen(full.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    factory.discard_plugin();
    const char* why = dlerror();
    return why != nullptr ? std::string(why) : "cannot load " + path.string();
  }
  // The handle stays open for the life of the process on purpose: its code may run.
  using VersionFn = int (*)();
  auto* version =
      reinterpret_cast<VersionFn>(  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
          dlsym(handle, "aerie_plugin_api_version"));
  if (version == nullptr) {
    factory.discard_plugin();
    return "not an aerie plugin: it declares no plugin API version (build it with CMake's "
           "aerie_add_plugin, or write AERIE_DECLARE_PLUGIN() in one of its files)";
  }
  if (version() != kPluginApiVersion) {
    factory.discard_plugin();
    return "built for aerie plugin API " + std::to_string(version()) + ", this aerie has " +
           std::to_string(kPluginApiVersion) + ": rebuild it against this aerie";
  }
  return factory.commit_plugin();
}

}  // namespace aerie::core
