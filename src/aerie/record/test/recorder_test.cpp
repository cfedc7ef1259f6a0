// The recorder on a real run: what it writes is what the simulation published, every Nth
// frame, read back with our own reader.
#include "aerie/record/recorder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "aerie/core/clock.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/edl/reader.hpp"

namespace aerie::record {
namespace {

TEST(McapRecorder, RecordsEveryNthPublishedFrameAsPublished) {
  edl::ReadOptions opt;
  opt.defines = {{"SWARM_SIZE", "4"}, {"AGENT_RATE", "5"}};
  auto l = core::load_scenario(AERIE_SOURCE_DIR "/scenarios/thesis/demo2.epp", opt);
  ASSERT_TRUE(l->ok()) << l->messages();
  core::Simulation& sim = l->sim();
  sim.initialize(2);
  const auto file = std::filesystem::temp_directory_path() /
                    ("aerie_recorder_test_" + std::to_string(::getpid()) + ".mcap");
  McapRecorder rec;
  rec.set_file(file.string());
  rec.set_every(5);
  core::IoHub hub({&rec}, {});
  hub.start(sim);
  sim.attach_io(&hub);
  core::ManualClock clock;
  for (int k = 0; k < 120; ++k) sim.step(clock);
  sim.attach_io(nullptr);
  sim.finish_background();
  std::vector<std::uint8_t> last_published;
  encode_frame(sim.snapshot(), last_published);
  ASSERT_TRUE(hub.finish({}).empty());
  EXPECT_EQ(rec.frames_recorded(), 25U);  // 0, 5, ..., 120

  std::ifstream in(file, std::ios::binary);
  McapReader r(in, file.string());
  McapMessage m;
  std::vector<std::uint64_t> frames;
  std::vector<std::uint8_t> last_frame;
  StatsMessage last_stats;
  PlayersMessage players;
  while (r.next(m)) {
    const std::string& topic = r.channels().at(m.channel_id).topic;
    if (topic == kFrameTopic) {
      frames.push_back(decode_frame(m.data).frame);
      last_frame = m.data;
      EXPECT_EQ(m.log_time_ns, sim_time_ns(0.02 * static_cast<double>(frames.back())));
    } else if (topic == kStatsTopic) {
      last_stats = decode_stats(m.data);
    } else if (topic == kPlayersTopic) {
      players = decode_players(m.data);
    }
  }
  EXPECT_FALSE(r.truncated());
  ASSERT_EQ(frames.size(), 25U);
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(frames[i], 5 * i);
  // The last frame's bytes are those the encoder makes of the simulation's last snapshot.
  EXPECT_EQ(last_frame, last_published);
  EXPECT_EQ(last_stats.frame, 120U);
  EXPECT_EQ(last_stats.frames_on_time, 120U);  // the manual clock: every update takes 0 ns
  ASSERT_EQ(players.players.size(), 7U);
  EXPECT_EQ(players.players[6].callsign, "uav103");
  EXPECT_EQ(r.metadata().at("aerie.run").at("record_every"), "5");
  EXPECT_EQ(r.metadata().at("aerie.run").at("frame_rate_hz"), "50");
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace aerie::record
