#include "aerie/core/plugin.hpp"

#include <dlfcn.h>

namespace aerie::core {

std::string load_plugin(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return "no such file: " + path.string();
  // A path without a slash would make dlopen search the library path instead.
  const std::filesystem::path full = std::filesystem::absolute(path, ec);
  void* handle = dlopen(full.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    return why != nullptr ? std::string(why) : "cannot load " + path.string();
  }
  return {};  // the handle is kept open for the life of the process on purpose
}

}  // namespace aerie::core
