#include "aerie/core/frame_stats.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

namespace aerie::core {
namespace {

FrameRecord frame(std::uint64_t k, std::int64_t update_ns, std::int64_t lag_ns = 0,
                  bool late = false) {
  return {k, static_cast<double>(k) * 0.02, update_ns, lag_ns, late};
}

TEST(FrameStats, HistogramBinsRoundUpToWholeMilliseconds) {
  EXPECT_EQ(histogram_bin_ms(2'032'400), 3);  // the thesis example: 2.0324 ms -> 3
  EXPECT_EQ(histogram_bin_ms(2'000'000), 2);
  EXPECT_EQ(histogram_bin_ms(2'000'001), 3);
  EXPECT_EQ(histogram_bin_ms(1), 1);
  EXPECT_EQ(histogram_bin_ms(0), 0);
  EXPECT_EQ(histogram_bin_ms(19'999'999), 20);
  EXPECT_EQ(histogram_bin_ms(20'000'001), 21);
}

TEST(FrameStats, ThesisFigure19Example) {
  // 50 frames of a 50 Hz run: 46 within 20 ms (one exactly 20 ms), 4 beyond: P_rt = 92 %.
  FrameStats stats(0.02);
  std::uint64_t k = 0;
  for (int i = 0; i < 45; ++i) stats.record(frame(++k, 14'500'000 + i * 30'000));
  stats.record(frame(++k, 20'000'000));
  for (int i = 0; i < 4; ++i) stats.record(frame(++k, 21'000'000 + i * 1'000'000, 0, true));
  const StatsSummary s = stats.summarize();
  EXPECT_EQ(s.frames, 50U);
  EXPECT_DOUBLE_EQ(s.frame_period_ms, 20.0);
  EXPECT_DOUBLE_EQ(s.p_rt_percent, 92.0);
  EXPECT_EQ(s.late_frames, 4U);
  EXPECT_EQ(s.histogram_ms.at(20), 1U);
  EXPECT_EQ(s.histogram_ms.at(22), 1U);
  EXPECT_EQ(s.histogram_ms.at(24), 1U);
  std::uint64_t total = 0;
  for (const auto& [bin, n] : s.histogram_ms) total += n;
  EXPECT_EQ(total, 50U);
}

TEST(FrameStats, MeanPercentilesMaxAndLagOnKnownInputs) {
  FrameStats stats(0.02);
  // 1..100 ms in shuffled order; lags 0 except one of 7.5 ms.
  for (std::uint64_t i = 0; i < 100; ++i) {
    const auto v = static_cast<std::int64_t>((i * 37) % 100 + 1);
    stats.record(frame(i + 1, v * 1'000'000, i == 42 ? 7'500'000 : 0));
  }
  const StatsSummary s = stats.summarize();
  EXPECT_DOUBLE_EQ(s.mean_ms, 50.5);
  EXPECT_DOUBLE_EQ(s.p50_ms, 50.0);  // nearest rank: 50th smallest
  EXPECT_DOUBLE_EQ(s.p99_ms, 99.0);
  EXPECT_DOUBLE_EQ(s.max_ms, 100.0);
  EXPECT_DOUBLE_EQ(s.max_lag_ms, 7.5);
  EXPECT_DOUBLE_EQ(s.p_rt_percent, 20.0);  // 1..20 ms
  EXPECT_EQ(s.histogram_ms.size(), 100U);
}

TEST(FrameStats, EmptyRunHasZeroes) {
  const StatsSummary s = FrameStats(0.02).summarize();
  EXPECT_EQ(s.frames, 0U);
  EXPECT_EQ(s.p_rt_percent, 0.0);
  EXPECT_TRUE(s.histogram_ms.empty());
}

TEST(FrameStats, JsonHasTheAgreedKeys) {
  FrameStats stats(0.02);
  stats.record(frame(1, 2'032'400));
  stats.record(frame(2, 25'000'000, 1'000'000, true));
  RunInfo info;
  info.players = 4;
  info.tc_threads = 2;
  info.realtime = true;
  info.seed = 9;
  info.sim_duration_s = 0.04;
  const auto j = nlohmann::json::parse(stats_json(stats.summarize(), info));
  EXPECT_EQ(j.at("frames"), 2);
  EXPECT_DOUBLE_EQ(j.at("frame_period_ms").get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(j.at("p_rt_percent").get<double>(), 50.0);
  EXPECT_EQ(j.at("late_frames"), 1);
  EXPECT_DOUBLE_EQ(j.at("max_lag_ms").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j.at("update_ms").at("max").get<double>(), 25.0);
  for (const char* key : {"mean", "p50", "p99", "max"})
    EXPECT_TRUE(j.at("update_ms").contains(key));
  EXPECT_EQ(j.at("histogram_ms").at("3"), 1);
  EXPECT_EQ(j.at("histogram_ms").at("25"), 1);
  EXPECT_EQ(j.at("players"), 4);
  EXPECT_EQ(j.at("threads").at("tc"), 2);
  EXPECT_EQ(j.at("mode"), "realtime");
  EXPECT_EQ(j.at("seed"), 9);
}

TEST(FrameStats, JsonSurvivesAScenarioNameThatIsNotUtf8) {
  // File names are bytes; the JSON text carries U+FFFD where a byte is not UTF-8.
  FrameStats stats(0.02);
  stats.record(frame(1, 1'000'000));
  RunInfo info;
  info.scenario = "swarm\xff\xfe.epp";
  std::string text;
  ASSERT_NO_THROW(text = stats_json(stats.summarize(), info));
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("scenario"), "swarm\xEF\xBF\xBD\xEF\xBF\xBD.epp");
  info.scenario = "caf\xC3\xA9.epp";  // valid UTF-8 is written as it is
  EXPECT_EQ(nlohmann::json::parse(stats_json(stats.summarize(), info)).at("scenario"),
            "caf\xC3\xA9.epp");
}

TEST(FrameStats, CsvHasOneRowPerFrame) {
  std::ostringstream out;
  write_frames_csv(out, {frame(1, 2'500'000), frame(2, 30'000'000, 10'000'000, true)});
  EXPECT_EQ(out.str(),
            "frame,sim_time_s,update_ms,lag_ms,late\n"
            "1,0.020000,2.500000,0.000000,0\n"
            "2,0.040000,30.000000,10.000000,1\n");
}

}  // namespace
}  // namespace aerie::core
