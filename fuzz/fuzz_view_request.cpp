// The viewer server's parsers of what a browser sends: request targets (which file, if any),
// control messages, and the --view address. A target that resolves must name a file inside
// the app's folder; nothing may crash or throw.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "aerie/view/protocol.hpp"
#include "aerie/view/server.hpp"
#include "aerie/view/static_files.hpp"

namespace {

const std::filesystem::path& app_root() {
  static const std::filesystem::path root = [] {
    const auto base = std::filesystem::temp_directory_path() / "aerie_fuzz_view";
    std::filesystem::create_directories(base / "dist" / "assets");
    std::ofstream(base / "dist" / "index.html") << "x";
    std::ofstream(base / "dist" / "assets" / "a.js") << "x";
    std::ofstream(base / "secret.txt") << "x";
    return std::filesystem::canonical(base / "dist");
  }();
  return root;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 3) {
    case 0: {
      const aerie::view::ResolvedPath r = aerie::view::resolve_target(app_root(), text);
      if (r.status == aerie::view::ResolvedPath::Status::Ok) {
        const std::string file = r.file.string();
        if (file.rfind(app_root().string() + "/", 0) != 0) std::abort();
      }
      break;
    }
    case 1: {
      aerie::view::Control c;
      std::string why;
      if (aerie::view::parse_control(text, c, why)) {
        if (c.kind == aerie::view::Control::Kind::Speed &&
            (c.speed < aerie::view::kMinSpeed || c.speed > aerie::view::kMaxSpeed)) {
          std::abort();
        }
      } else if (why.empty() || why.size() > 123) {
        std::abort();  // a close frame's reason holds 123 bytes
      }
      break;
    }
    default: {
      aerie::view::ViewOptions o;
      std::string why;
      if (!aerie::view::parse_host_port(text, o, why) && why.empty()) std::abort();
      break;
    }
  }
  return 0;
}
