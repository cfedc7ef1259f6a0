// The frame messages: their wire layout (the offsets docs/views.md gives), round trips, the
// decoders' refusals of broken input, and what a real swarm run publishes in them (the UAV
// detail record: mode, waypoint and Reynolds vectors, identical for any thread count).
#include "aerie/record/frame_message.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "aerie/core/clock.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/edl/reader.hpp"
#include "aerie/flight/reynolds_agent.hpp"
#include "aerie/flight/swarm_autopilot.hpp"
#include "aerie/flight/uav.hpp"
#include "aerie/flight/uav_detail.hpp"

namespace aerie::record {
namespace {

const std::string kDemo2 = AERIE_SOURCE_DIR "/scenarios/thesis/demo2.epp";

std::uint32_t u32_at(const std::vector<std::uint8_t>& b, std::size_t off) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t{b.at(off + i)} << (8 * i);
  return v;
}
std::uint64_t u64_at(const std::vector<std::uint8_t>& b, std::size_t off) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t{b.at(off + i)} << (8 * i);
  return v;
}
double f64_at(const std::vector<std::uint8_t>& b, std::size_t off) {
  return std::bit_cast<double>(u64_at(b, off));
}
float f32_at(const std::vector<std::uint8_t>& b, std::size_t off) {
  return std::bit_cast<float>(u32_at(b, off));
}

PlayerFrame sample_player(std::uint32_t id) {
  PlayerFrame p;
  p.id = id;
  p.neighbours = 7;
  p.separation_neighbours = 2;
  p.flags = 3;
  p.mode = Mode::Loiter;
  p.waypoint_valid = true;
  p.vectors_valid = true;
  p.lat_rad = 0.68;
  p.lon_rad = -1.83;
  p.alt_m = 4267.2;
  p.pos_ned_m = {1234.5, -678.25, -4267.0};
  p.vel_ned_mps = {20.5, -3.25, 0.5};
  p.roll_rad = 0.25;
  p.pitch_rad = -0.125;
  p.yaw_rad = 3.0;
  p.airspeed_mps = 23.5;
  p.waypoint_ned_m = {2000.0, 100.0, -4300.0};
  p.separation_m = {1.5, 2.5, 3.5};
  p.alignment_mps = {20.0, 1.0, 0.0};
  p.cohesion_m = {-10.0, 5.0, 0.25};
  p.result_m = {190.75, 16.25, 2.0};
  return p;
}

TEST(FrameMessage, LayoutIsTheDocumentedCdr) {
  FrameMessage m;
  m.frame = 1234567;
  m.time_s = 24691.34;
  m.players = {sample_player(100), sample_player(101)};
  std::vector<std::uint8_t> b;
  encode_frame(m, b);
  // Encapsulation header, then offsets counted from byte 4.
  ASSERT_EQ(b.size(), 4U + 20U + 4U + 2U * 152U);
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x01);
  EXPECT_EQ(b[2], 0x00);
  EXPECT_EQ(b[3], 0x00);
  EXPECT_EQ(u64_at(b, 4 + 0), 1234567U);
  EXPECT_EQ(f64_at(b, 4 + 8), 24691.34);
  EXPECT_EQ(u32_at(b, 4 + 16), 2U);
  // First player at 20: id, neighbours, separation_neighbours, then four bytes, then the
  // float64 block aligned to 8 (at 40), then the float32 block.
  EXPECT_EQ(u32_at(b, 4 + 20), 100U);
  EXPECT_EQ(u32_at(b, 4 + 24), 7U);
  EXPECT_EQ(u32_at(b, 4 + 28), 2U);
  EXPECT_EQ(b[4 + 32], 3);  // flags
  EXPECT_EQ(b[4 + 33], 3);  // mode loiter
  EXPECT_EQ(b[4 + 34], 1);
  EXPECT_EQ(b[4 + 35], 1);
  EXPECT_EQ(f64_at(b, 4 + 40), 0.68);
  EXPECT_EQ(f64_at(b, 4 + 64), 1234.5);    // north
  EXPECT_EQ(f64_at(b, 4 + 80), -4267.0);   // down
  EXPECT_EQ(f32_at(b, 4 + 88), 20.5F);     // vn
  EXPECT_EQ(f32_at(b, 4 + 112), 23.5F);    // airspeed
  EXPECT_EQ(f32_at(b, 4 + 116), 2000.0F);  // waypoint north
  EXPECT_EQ(f32_at(b, 4 + 128), 1.5F);     // S.x
  EXPECT_EQ(f32_at(b, 4 + 164), 190.75F);  // result.x
  EXPECT_EQ(f32_at(b, 4 + 172), 2.0F);     // result.z, the last field
  // The second player follows at 176 (no padding: 152 bytes each after the first).
  EXPECT_EQ(u32_at(b, 4 + 176), 101U);
  EXPECT_EQ(f64_at(b, 4 + 192), 0.68);
}

TEST(FrameMessage, RoundTripsWithinFloat32Precision) {
  FrameMessage m;
  m.frame = 9;
  m.time_s = 0.18;
  m.players = {sample_player(5)};
  m.players[0].vel_ned_mps.x = 1.0 / 3.0;
  std::vector<std::uint8_t> b;
  encode_frame(m, b);
  const FrameMessage d = decode_frame(b);
  ASSERT_EQ(d.players.size(), 1U);
  const PlayerFrame& p = d.players[0];
  EXPECT_EQ(d.frame, 9U);
  EXPECT_EQ(d.time_s, 0.18);
  EXPECT_EQ(p.id, 5U);
  EXPECT_EQ(p.mode, Mode::Loiter);
  EXPECT_EQ(p.lat_rad, 0.68);  // float64 fields exact
  EXPECT_EQ(p.pos_ned_m.y, -678.25);
  EXPECT_EQ(p.vel_ned_mps.x, static_cast<double>(1.0F / 3.0F));
  EXPECT_NE(p.vel_ned_mps.x, 1.0 / 3.0);
  EXPECT_EQ(p.result_m.x, 190.75);
  EXPECT_EQ(decode_frame_header(b).frame, 9U);
  // Encoding again gives the same bytes (a decoded frame forwards unchanged).
  std::vector<std::uint8_t> again;
  encode_frame(d, again);
  EXPECT_EQ(again, b);
}

TEST(FrameMessage, PlayersAndStatsRoundTrip) {
  PlayersMessage m;
  m.frame = 0;
  m.players = {{1, core::Side::Red, true, "n1", "Rascal110", "navigator"},
               {100, core::Side::Blue, true, "uav100", "", "swarm"}};
  std::vector<std::uint8_t> b;
  encode_players(m, b);
  // id, side, uav, then the strings with their lengths (NUL counted).
  EXPECT_EQ(u32_at(b, 4 + 8), 2U);
  EXPECT_EQ(u32_at(b, 4 + 12), 1U);
  EXPECT_EQ(b[4 + 16], 1);  // red
  EXPECT_EQ(u32_at(b, 4 + 20), 3U);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(&b[4 + 24])), "n1");
  const PlayersMessage d = decode_players(b);
  ASSERT_EQ(d.players.size(), 2U);
  EXPECT_EQ(d.players[1].callsign, "uav100");
  EXPECT_EQ(d.players[1].type, "");
  EXPECT_EQ(d.players[1].role, "swarm");
  EXPECT_EQ(d.players[0].side, core::Side::Red);

  core::FrameRecord r;
  r.frame = 200;
  r.sim_time_s = 4.0;
  r.update_ns = 1'500'000;
  r.lag_ns = 250'000;
  r.late = true;
  r.frames_on_time = 150;
  const StatsMessage s = stats_message(r, 0.02);
  EXPECT_DOUBLE_EQ(s.p_rt_percent, 75.0);
  encode_stats(s, b);
  const StatsMessage sd = decode_stats(b);
  EXPECT_EQ(sd.frame, 200U);
  EXPECT_DOUBLE_EQ(sd.update_ms, 1.5);
  EXPECT_DOUBLE_EQ(sd.lag_ms, 0.25);
  EXPECT_TRUE(sd.late);
  EXPECT_EQ(sd.frames_on_time, 150U);
  EXPECT_DOUBLE_EQ(sd.frame_period_ms, 20.0);
}

TEST(FrameMessage, DecodersRefuseEveryTruncationWithThePlace) {
  FrameMessage m;
  m.players = {sample_player(1), sample_player(2)};
  std::vector<std::uint8_t> b;
  encode_frame(m, b);
  for (std::size_t n = 0; n < b.size(); ++n) {
    const std::span<const std::uint8_t> cut(b.data(), n);
    EXPECT_THROW(decode_frame(cut), FormatError) << n;
  }
  try {
    decode_frame(std::span<const std::uint8_t>(b.data(), 30));
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("frame message: players at byte 24"), std::string::npos)
        << e.what();
  }
  // A count no message could hold is refused before anything is allocated.
  std::vector<std::uint8_t> huge = b;
  huge[4 + 16] = 0xFF;
  huge[4 + 17] = 0xFF;
  huge[4 + 18] = 0xFF;
  huge[4 + 19] = 0xFF;
  EXPECT_THROW(decode_frame(huge), FormatError);
  std::vector<std::uint8_t> big_endian = b;
  big_endian[1] = 0x00;
  EXPECT_THROW(decode_frame(big_endian), FormatError);
  std::vector<std::uint8_t> bad_mode = b;
  bad_mode[4 + 33] = 9;
  EXPECT_THROW(decode_frame(bad_mode), FormatError);

  PlayersMessage pm;
  pm.players = {{1, core::Side::Red, true, "n1", "t", "r"}};
  encode_players(pm, b);
  for (std::size_t n = 0; n < b.size(); ++n) {
    EXPECT_THROW(decode_players(std::span<const std::uint8_t>(b.data(), n)), FormatError) << n;
  }
  std::vector<std::uint8_t> no_nul = b;
  no_nul[4 + 24 + 2] = 'x';  // "n1\0" -> "n1x"
  EXPECT_THROW(decode_players(no_nul), FormatError);
}

// ---- a real run -------------------------------------------------------------------------------

std::unique_ptr<core::LoadedScenario> load_demo2(int swarm) {
  edl::ReadOptions opt;
  opt.defines = {{"SWARM_SIZE", std::to_string(swarm)}, {"AGENT_RATE", "5"}};
  auto l = core::load_scenario(kDemo2, opt);
  EXPECT_TRUE(l->station) << l->diags.format(l->sources);
  return l;
}

TEST(FrameMessage, ASwarmRunPublishesModeWaypointAndVectors) {
  auto l = load_demo2(6);
  core::Simulation& sim = l->sim();
  sim.initialize(3);
  ASSERT_EQ(sim.snapshot().detail_size(), sizeof(flight::UavDetail));
  core::ManualClock clock;
  for (int k = 0; k < 60; ++k) sim.step(clock);
  sim.finish_background();
  const core::Snapshot& s = sim.snapshot();

  // A navigator: route mode, its waypoint, no vectors.
  const auto* nav = dynamic_cast<const flight::UAV*>(sim.players()[0]);
  ASSERT_NE(nav, nullptr);
  const PlayerFrame n = player_frame(s[0], s.detail(0));
  EXPECT_EQ(n.mode, Mode::Route);
  EXPECT_TRUE(n.waypoint_valid);
  EXPECT_EQ(n.waypoint_ned_m.x, nav->pilot()->waypoint().ned_m.x);
  EXPECT_FALSE(n.vectors_valid);

  // A swarming UAV: the vectors its agent published with the waypoint the autopilot flies.
  const auto* uav = dynamic_cast<const flight::UAV*>(sim.players()[5]);
  ASSERT_NE(uav, nullptr);
  const auto* agent = dynamic_cast<const flight::ReynoldsAgent*>(uav->agent());
  ASSERT_NE(agent, nullptr);
  ASSERT_TRUE(agent->has_vectors());
  const PlayerFrame p = player_frame(s[5], s.detail(5));
  EXPECT_EQ(p.mode, Mode::Waypoint);
  EXPECT_TRUE(p.waypoint_valid);
  EXPECT_TRUE(p.vectors_valid);
  EXPECT_EQ(p.waypoint_ned_m.x, uav->pilot()->waypoint().ned_m.x);
  EXPECT_EQ(p.waypoint_ned_m.x, agent->vectors().waypoint_ned_m.x);
  EXPECT_EQ(p.separation_m.y, agent->vectors().separation_m.y);
  EXPECT_EQ(p.cohesion_m.z, agent->vectors().cohesion_m.z);
  EXPECT_EQ(p.neighbours, agent->vectors().neighbours);
  EXPECT_GT(p.neighbours, 0U);
  // The result vector is the weighted sum of S, A and C.
  const auto& v = agent->vectors();
  const auto& w = agent->params();
  const Vec3 sum = v.separation_m * w.separation_weight + v.alignment_mps * w.alignment_weight +
                   v.cohesion_m * w.cohesion_weight;
  EXPECT_NEAR(p.result_m.x, sum.x, 1e-6);
  EXPECT_NEAR(p.result_m.y, sum.y, 1e-6);

  // The players message names them.
  const PlayersMessage pm = players_message(sim);
  ASSERT_EQ(pm.players.size(), 9U);
  EXPECT_EQ(pm.players[0].role, "navigator");
  EXPECT_EQ(pm.players[5].role, "swarm");
  EXPECT_EQ(pm.players[5].callsign, "uav102");
  EXPECT_TRUE(pm.players[5].uav);
  EXPECT_EQ(pm.players[5].type, "Rascal110");

  // The whole snapshot encodes and decodes to the same per-player values.
  std::vector<std::uint8_t> b;
  encode_frame(s, b);
  const FrameMessage d = decode_frame(b);
  EXPECT_EQ(d.frame, 60U);
  ASSERT_EQ(d.players.size(), s.size());
  EXPECT_EQ(d.players[5].pos_ned_m.x, s[5].pos_ned_m.x);
  EXPECT_EQ(d.players[5].id, s[5].id);
}

TEST(FrameMessage, DetailsAreIdenticalAcrossThreadCounts) {
  std::vector<std::byte> reference;
  for (const auto& [tc, bg] :
       std::vector<std::pair<unsigned, unsigned>>{{1, 0}, {2, 0}, {2, 2}, {3, 1}}) {
    auto l = load_demo2(20);
    l->sim().set_threads(tc, bg);
    l->sim().initialize(3);
    core::ManualClock clock;
    std::vector<std::byte> details;
    for (int k = 0; k < 150; ++k) {
      l->sim().step(clock);
      const core::Snapshot& s = l->sim().snapshot();
      for (std::size_t i = 0; i < s.size(); ++i) {
        const auto d = s.detail(i);
        details.insert(details.end(), d.begin(), d.end());
      }
    }
    if (reference.empty()) {
      reference = details;
      continue;
    }
    ASSERT_EQ(details.size(), reference.size());
    EXPECT_EQ(std::memcmp(details.data(), reference.data(), details.size()), 0)
        << tc << " TC + " << bg << " BG threads differ from 1 + 0";
  }
}

}  // namespace
}  // namespace aerie::record
