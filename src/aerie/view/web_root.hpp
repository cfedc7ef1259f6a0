#pragma once
// Where the built viewer app (web/dist, made by `make`) is: the first of
//   `explicit_root` (--view-root), $AERIE_WEB_ROOT,
//   <executable>/../share/aerie/web (installed), <executable>/../../web/dist (build tree),
//   the source tree's web/dist (AERIE_WEB_DIST_DIR, set when aerie was built)
// that holds an index.html. Throws ViewError naming every place looked at when none does.

#include <filesystem>
#include <string>

namespace aerie::view {

std::filesystem::path find_web_root(const std::string& explicit_root = {});

}  // namespace aerie::view
