// disnet_synthetic_sender PORT: sends, through a DisNetIO, the Entity State PDUs of four UAVs
// whose attitude the test chooses (no flight model flies a 30 degree bank on demand), then
// their Remove Entity PDUs, to 127.0.0.1:PORT. open_dis_check.cjs decodes them with open-dis.
//
//   id 1 "north"    39 N 105 W, 3000 m, level, heading 0, 25 m/s north
//   id 2 "east"     39 N 105 W, 3000 m, level, heading 90, 25 m/s east
//   id 3 "bank30"   39 N 105 W, 3000 m, heading 0, banked 30 degrees right, 25 m/s north
//   id 4 "equator"  0 N 0 E, 1000 m, level, heading 0 (the DIS theta = -90 degree case)
#include <cstdlib>
#include <iostream>
#include <string>

#include "aerie/base/units.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/disnet/dis_net_io.hpp"

int main(int argc, char** argv) {
  using aerie::units::kDegToRad;
  if (argc != 2) {
    std::cerr << "usage: disnet_synthetic_sender PORT\n";
    return 2;
  }
  const std::string port = argv[1];
  const auto l = aerie::core::load_scenario_text(
      "( Simulation latitude: 39 longitude: -105 players: {\n"
      "  north: ( Player id: 1 ) east: ( Player id: 2 side: red )\n"
      "  bank30: ( Player id: 3 side: white ) equator: ( Player id: 4 side: gray ) } )\n",
      "synthetic.edl");
  if (!l->ok()) {
    std::cerr << l->messages();
    return 2;
  }
  l->sim().initialize(1);
  aerie::disnet::DisNetIO dis;
  dis.set_output("udp://127.0.0.1:" + port);
  try {
    dis.open(l->sim());
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
  aerie::core::Snapshot snapshot;
  snapshot.reset(4, nullptr);
  snapshot.stamp(0, 0.0);
  const aerie::core::Side sides[] = {aerie::core::Side::Blue, aerie::core::Side::Red,
                                     aerie::core::Side::White, aerie::core::Side::Gray};
  for (int i = 0; i < 4; ++i) {
    aerie::core::PlayerState& s = snapshot.data()[i];
    s.id = static_cast<std::uint32_t>(i + 1);
    s.side = sides[i];
    s.lat_rad = 39 * kDegToRad;
    s.lon_rad = -105 * kDegToRad;
    s.alt_m = 3000;
    s.vel_ned_mps = {25, 0, 0};
  }
  snapshot.data()[1].psi_rad = 90 * kDegToRad;
  snapshot.data()[1].vel_ned_mps = {0, 25, 0};
  snapshot.data()[2].phi_rad = 30 * kDegToRad;
  snapshot.data()[3].lat_rad = 0;
  snapshot.data()[3].lon_rad = 0;
  snapshot.data()[3].alt_m = 1000;
  dis.on_start(snapshot);
  dis.on_finish({});
  std::cout << dis.console_report();
  return dis.error().empty() ? 0 : 1;
}
