#pragma once
// Plugins: shared libraries whose static initialisers register more component types with
// the Factory (one Registration statement per type, as in the core). The `aerie` executable
// exports its symbols, so a plugin resolves the registry from it.
//
// A plugin declares the plugin API it was built for with AERIE_DECLARE_PLUGIN() in one of
// its files (CMake's aerie_add_plugin adds it for you). Loading checks it before any of the
// plugin's types become usable, and refuses a type name that is already registered (by
// aerie or another plugin), naming both libraries, as MuJoCo's plugin registry does.

#include <filesystem>
#include <string>

namespace aerie::core {

// Bumped whenever a header a plugin uses changes incompatibly (class layouts, virtuals).
inline constexpr int kPluginApiVersion = 2;

// Loads a plugin: a path, or a bare name searched in $AERIE_PLUGIN_PATH (colon-separated
// folders; NAME, libNAME.so and NAME.so are tried). dlopen with RTLD_NOW | RTLD_GLOBAL, never
// unloaded. Returns an empty string on success, else why it failed.
std::string load_plugin(const std::string& name_or_path);

// Where load_plugin finds a bare name (empty when nowhere); a path is returned as it is.
std::filesystem::path find_plugin(const std::string& name_or_path);

}  // namespace aerie::core

// The symbol load_plugin checks. Expand once in a plugin (aerie_add_plugin does it).
#define AERIE_DECLARE_PLUGIN()                                                       \
  extern "C" __attribute__((visibility("default"))) int aerie_plugin_api_version() { \
    return ::aerie::core::kPluginApiVersion;                                         \
  }
