// Replay and export of a real recording: a replay re-recorded gives back the recorded frames
// byte for byte (so DIS and the viewer see the run as it was), a cut recording replays to its
// last complete chunk, and the CSV has a row per player per frame.
#include "aerie/record/replay.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "aerie/core/clock.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/edl/reader.hpp"
#include "aerie/record/export_csv.hpp"
#include "aerie/record/recorder.hpp"

namespace aerie::record {
namespace {

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("aerie_replay_test_" + std::to_string(::getpid()) + "_" + name);
}

// Records `frames` frames of demo 2 with 4 swarming UAVs into `file`, every `every`th.
void record_demo2(const std::filesystem::path& file, int frames, int every) {
  edl::ReadOptions opt;
  opt.defines = {{"SWARM_SIZE", "4"}, {"AGENT_RATE", "5"}};
  auto l = core::load_scenario(AERIE_SOURCE_DIR "/scenarios/thesis/demo2.epp", opt);
  ASSERT_TRUE(l->ok()) << l->messages();
  l->sim().initialize(4);
  auto h = std::make_unique<McapRecorder>();
  h->set_file(file.string());
  h->set_every(every);
  l->station->add_io_handler(std::move(h), "--record");
  l->station->start_io({});
  core::ManualClock clock;
  for (int k = 0; k < frames; ++k) l->sim().step(clock);
  l->sim().finish_background();
  ASSERT_TRUE(l->station->finish_io({}).empty());
}

// The payloads of one topic, in order.
std::vector<std::vector<std::uint8_t>> payloads(const std::filesystem::path& file,
                                                std::string_view topic) {
  std::ifstream in(file, std::ios::binary);
  McapReader r(in, file.string());
  std::vector<std::vector<std::uint8_t>> out;
  McapMessage m;
  while (r.next(m)) {
    if (r.channels().at(m.channel_id).topic == topic) out.push_back(m.data);
  }
  return out;
}

// Replays `file` as fast as possible into a new recording.
void replay_into(const std::filesystem::path& file, const std::filesystem::path& again,
                 std::uint64_t* frames_read = nullptr, bool* truncated = nullptr) {
  Replay replay(file.string());
  auto s = replay.build();
  auto h = std::make_unique<McapRecorder>();
  h->set_file(again.string());
  s->station->add_io_handler(std::move(h), "--record");
  s->station->start_io({file});
  core::ManualClock clock;
  while (replay.next()) s->sim().step(clock);
  ASSERT_TRUE(s->station->finish_io({}).empty());
  if (frames_read != nullptr) *frames_read = replay.frames_read();
  if (truncated != nullptr) *truncated = replay.truncated();
}

TEST(Replay, ReRecordingAReplayGivesTheRecordedFramesByteForByte) {
  const auto a = temp("a.mcap");
  const auto b = temp("b.mcap");
  record_demo2(a, 150, 1);
  replay_into(a, b);
  const auto fa = payloads(a, kFrameTopic);
  const auto fb = payloads(b, kFrameTopic);
  ASSERT_EQ(fa.size(), 151U);
  ASSERT_EQ(fb.size(), fa.size());
  for (std::size_t i = 0; i < fa.size(); ++i) ASSERT_EQ(fa[i], fb[i]) << "frame " << i;
  // The same players: ids, sides, callsigns, types, roles, UAV flags.
  EXPECT_EQ(payloads(a, kPlayersTopic), payloads(b, kPlayersTopic));
  // The swarming UAVs' vectors came through (not all zero).
  const FrameMessage last = decode_frame(fb.back());
  EXPECT_TRUE(last.players[5].vectors_valid);
  EXPECT_NE(last.players[5].cohesion_m.x, 0.0);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(Replay, EveryNthFramePlaysAtTheRecordedRate) {
  const auto a = temp("every.mcap");
  const auto b = temp("every_b.mcap");
  record_demo2(a, 100, 10);
  Replay replay(a.string());
  EXPECT_DOUBLE_EQ(replay.recorded_rate_hz(), 5.0);
  replay_into(a, b);
  const auto fb = payloads(b, kFrameTopic);
  ASSERT_EQ(fb.size(), 11U);
  // Snapshot k of the replay is recorded frame 10k, at its recorded time.
  const FrameMessage f = decode_frame(fb[3]);
  EXPECT_EQ(f.frame, 3U);
  EXPECT_NEAR(f.time_s, 0.6, 1e-12);
  EXPECT_EQ(decode_frame(fb[3]).players[4].pos_ned_m.x,
            decode_frame(payloads(a, kFrameTopic)[3]).players[4].pos_ned_m.x);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(Replay, ACutRecordingPlaysToItsLastCompleteChunk) {
  const auto a = temp("cut_full.mcap");
  const auto cut = temp("cut.mcap");
  const auto b = temp("cut_b.mcap");
  record_demo2(a, 200, 1);  // chunks of 1 s: frames 0-49, 50-99, 100-149, 150-200
  {
    std::ifstream in(a, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream out(cut, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 7 / 10));
  }
  std::uint64_t frames = 0;
  bool truncated = false;
  replay_into(cut, b, &frames, &truncated);
  EXPECT_TRUE(truncated);
  EXPECT_EQ(frames % 50, 0U);  // whole chunks only
  EXPECT_GE(frames, 100U);
  EXPECT_EQ(payloads(b, kFrameTopic).size(), frames);
  for (const auto& p : {a, cut, b}) std::filesystem::remove(p);
}

TEST(Replay, ExportWritesARowPerPlayerPerFrame) {
  const auto a = temp("export.mcap");
  const auto csv = temp("export.csv");
  record_demo2(a, 60, 2);
  const ExportResult r = export_csv(a.string(), csv.string());
  EXPECT_EQ(r.frames, 31U);
  EXPECT_EQ(r.rows, 31U * 7U);
  EXPECT_FALSE(r.truncated);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header + "\n", export_csv_header());
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), r.rows);
  // The last frame's navigator n1 (first) and a swarming UAV (last): their columns.
  const auto cells = [](const std::string& line) {
    std::vector<std::string> c;
    std::string cur;
    for (const char ch : line) {
      if (ch == ',') {
        c.push_back(cur);
        cur.clear();
      } else {
        cur += ch;
      }
    }
    c.push_back(cur);
    return c;
  };
  const auto n1 = cells(lines[lines.size() - 7]);
  const auto uav = cells(lines.back());
  ASSERT_EQ(n1.size(), 35U);
  EXPECT_EQ(n1[0], "1.200");
  EXPECT_EQ(n1[1], "60");
  EXPECT_EQ(n1[3], "n1");
  EXPECT_EQ(n1[18], "route");
  EXPECT_EQ(n1[22], "");  // no neighbours: a navigator has no vectors
  EXPECT_EQ(uav[3], "uav103");
  EXPECT_EQ(uav[18], "waypoint");
  EXPECT_NE(uav[22], "");
  EXPECT_NE(uav[29], "");  // cohesion
  EXPECT_THROW(export_csv(temp("none.mcap").string(), csv.string()), core::BadInput);
  std::filesystem::remove(a);
  std::filesystem::remove(csv);
}

}  // namespace
}  // namespace aerie::record
