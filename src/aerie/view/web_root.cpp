#include "aerie/view/web_root.hpp"

#include <cstdlib>
#include <system_error>
#include <vector>

#include "aerie/view/server.hpp"

namespace aerie::view {

std::filesystem::path find_web_root(const std::string& explicit_root) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (!explicit_root.empty()) {
    candidates.emplace_back(explicit_root);
  } else {
    if (const char* env = std::getenv("AERIE_WEB_ROOT"); env != nullptr && *env != '\0') {
      candidates.emplace_back(env);
    }
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      candidates.push_back(exe.parent_path().parent_path() / "share" / "aerie" / "web");
      candidates.push_back(exe.parent_path().parent_path().parent_path() / "web" / "dist");
    }
#ifdef AERIE_WEB_DIST_DIR
    candidates.emplace_back(AERIE_WEB_DIST_DIR);
#endif
  }
  std::string looked;
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c / "index.html", ec)) return c;
    looked += (looked.empty() ? "" : ", ") + c.string();
  }
  throw ViewError(
      "the viewer's app is not built (run make, or npm ci && npm run build in web/); "
      "no index.html in " +
      looked);
}

}  // namespace aerie::view
