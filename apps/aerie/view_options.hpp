#pragma once
// `--view [HOST:PORT]` and `--view-root DIR`, shared by `run` and `replay`: the viewer's
// server (src/aerie/view) on http://127.0.0.1:8765/ unless told otherwise. Header-only, as
// scenario_options.hpp.

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "aerie/view/server.hpp"
#include "aerie/view/web_root.hpp"

namespace aerie::app {

struct ViewFlags {
  CLI::Option* option = nullptr;
  std::string address;  // empty: the default
  std::string root;
  double rate_hz = 30.0;
  bool wanted() const { return option != nullptr && option->count() > 0; }
};

inline void add_view_options(CLI::App& sub, ViewFlags& f) {
  f.option = sub.add_option("--view", f.address,
                            "Serve the 3D web viewer on HOST:PORT (default 127.0.0.1:8765; "
                            "port 0 picks a free one) and print its URL; write it after the "
                            "scenario file, or as --view=HOST:PORT")
                 ->expected(0, 1)
                 ->type_name("[HOST:PORT]");
  sub.add_option("--view-root", f.root,
                 "The built viewer app to serve (default: found beside the executable, "
                 "$AERIE_WEB_ROOT, or the source tree's web/dist)")
      ->type_name("DIR");
  sub.add_option("--view-rate", f.rate_hz, "Frames a second streamed to each viewer (default 30)")
      ->check(CLI::Range(1.0, 120.0))
      ->type_name("HZ");
}

// The server options the flags ask for; prints the reason and returns false on a bad address
// or a missing app.
inline bool view_options_or_report(const ViewFlags& f, view::ViewOptions& out) {
  std::string why;
  if (!f.address.empty() && !view::parse_host_port(f.address, out, why)) {
    std::cerr << "aerie: --view " << f.address << ": " << why << '\n';
    return false;
  }
  out.stream_rate_hz = f.rate_hz;
  try {
    out.root = view::find_web_root(f.root);
  } catch (const view::ViewError& e) {
    std::cerr << "aerie: --view: " << e.what() << '\n';
    return false;
  }
  return true;
}

// The line a user looks for, and the warning when the viewer is reachable from elsewhere.
inline void print_view_banner(const view::ViewServer& server) {
  std::cout << "viewer: " << server.url() << '\n' << std::flush;
  if (!server.loopback_only()) {
    std::cerr << "aerie: WARNING: the viewer listens on " << server.options().host << ":"
              << server.port()
              << ", not on a loopback address: anyone who can reach this machine can watch the "
                 "simulation (there is no authentication). Use --view 127.0.0.1:PORT to keep "
                 "it local.\n";
  }
}

}  // namespace aerie::app
