#pragma once
// Plugins: shared libraries whose static initialisers register more component types with
// the Factory (one Registration statement per type, as in the core). The `aerie` executable
// exports its symbols, so a plugin resolves the registry from it.

#include <filesystem>
#include <string>

namespace aerie::core {

// Loads a plugin (dlopen, RTLD_NOW | RTLD_GLOBAL; never unloaded, since its types stay
// registered). Returns an empty string on success, else the reason it failed.
std::string load_plugin(const std::filesystem::path& path);

}  // namespace aerie::core
