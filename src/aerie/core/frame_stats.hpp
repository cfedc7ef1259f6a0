#pragma once
// Frame statistics as the thesis defines them (section 3.4.3, eq. 1).
//
// The update duration of a frame is all of its time-critical work: every player's update
// (with its systems) and publishing the snapshot. P_rt = n_rt / n_total, where n_rt counts the
// frames whose update duration is at most the frame period. The histogram counts durations in
// whole milliseconds rounded UP (2.03 ms -> bin 3; exactly 2 ms -> bin 2). Percentiles use the
// nearest-rank method: p-th percentile = the ceil(p/100 * n)-th smallest duration.
// A frame is late when it ended after its scheduled end (real time), or, in fast mode, when
// its update took longer than the period. The lag of a frame is how far its start was behind
// the schedule.

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace aerie::core {

struct FrameRecord {
  std::uint64_t frame = 0;
  double sim_time_s = 0.0;
  std::int64_t update_ns = 0;
  std::int64_t lag_ns = 0;
  bool late = false;
  // Frames 1..frame whose update took at most the period: P_rt so far is
  // frames_on_time / frame, known to a handler that sees only some frames.
  std::uint64_t frames_on_time = 0;
};

struct StatsSummary {
  std::uint64_t frames = 0;
  double frame_period_ms = 0.0;
  double p_rt_percent = 0.0;  // 0 when there are no frames
  std::uint64_t late_frames = 0;
  double max_lag_ms = 0.0;
  double mean_ms = 0.0;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
  std::map<std::int64_t, std::uint64_t> histogram_ms;  // bin (ms, rounded up) -> frames
};

// Facts about the run that go into the JSON beside the statistics.
struct RunInfo {
  std::string scenario;
  std::size_t players = 0;
  unsigned tc_threads = 1;
  unsigned bg_threads = 0;
  bool realtime = false;
  std::uint64_t seed = 0;
  double sim_duration_s = 0.0;
  double wall_duration_s = 0.0;
  bool interrupted = false;
};

class FrameStats final {
 public:
  explicit FrameStats(double frame_period_s) : period_s_(frame_period_s) {}

  void reserve(std::size_t frames) { records_.reserve(frames); }
  void record(const FrameRecord& r) { records_.push_back(r); }
  const std::vector<FrameRecord>& records() const { return records_; }
  double frame_period_s() const { return period_s_; }

  StatsSummary summarize() const;

 private:
  double period_s_;
  std::vector<FrameRecord> records_;
};

// The histogram bin of a duration: whole milliseconds, rounded up.
std::int64_t histogram_bin_ms(std::int64_t update_ns);

// The stats JSON: frames, frame_period_ms, p_rt_percent, late_frames, max_lag_ms,
// update_ms {mean, p50, p99, max}, histogram_ms {"bin": count}, and the run info.
std::string stats_json(const StatsSummary& s, const RunInfo& info);
// One row per frame: frame,sim_time_s,update_ms,lag_ms,late
// The frames CSV, a row at a time (the FrameLogWriter) or whole.
std::string frames_csv_header();
std::string frames_csv_row(const FrameRecord& r);
void write_frames_csv(std::ostream& out, const std::vector<FrameRecord>& records);
// The short end-of-run report `aerie run` prints.
std::string stats_report(const StatsSummary& s);

}  // namespace aerie::core
