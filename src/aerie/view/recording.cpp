#include "aerie/view/recording.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include "aerie/record/mcap.hpp"
#include "aerie/record/replay.hpp"
#include "aerie/view/server.hpp"

namespace aerie::view {

Recording::Recording(const std::string& path) {
  {
    // The players, the recorded rate and the reference point, as aerie replay reads them.
    const record::Replay replay(path);
    hello_.mode = "replay";
    hello_.players = replay.players();
    hello_.frame_rate_hz = replay.recorded_rate_hz();
    hello_.ref_lat_rad = replay.reference_lat_rad();
    hello_.ref_lon_rad = replay.reference_lon_rad();
    frame_period_s_ = 1.0 / replay.recorded_rate_hz();
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ViewError("cannot open " + path);
  record::McapReader reader(in, path);
  record::McapMessage m;
  std::map<std::uint64_t, std::size_t> by_frame;
  std::map<std::uint64_t, std::vector<std::uint8_t>> early_stats;
  while (reader.next(m)) {
    const std::string& topic = reader.channels().at(m.channel_id).topic;
    if (topic == record::kFrameTopic) {
      const record::FrameMessage header = record::decode_frame_header(m.data);
      Stored s;
      s.time_s = header.time_s;
      s.frame = header.frame;
      s.frame_bytes = std::move(m.data);
      if (const auto it = early_stats.find(s.frame); it != early_stats.end()) {
        s.stats_bytes = std::move(it->second);
        early_stats.erase(it);
      }
      by_frame[s.frame] = stored_.size();
      stored_.push_back(std::move(s));
    } else if (topic == record::kStatsTopic) {
      const std::uint64_t frame = record::decode_stats(m.data).frame;
      if (const auto it = by_frame.find(frame); it != by_frame.end()) {
        stored_[it->second].stats_bytes = std::move(m.data);
      } else {
        early_stats[frame] = std::move(m.data);
      }
    }
    m.data.clear();
  }
  truncated_ = reader.truncated();
  if (stored_.empty()) throw ViewError(path + " holds no frame to replay");
  std::stable_sort(stored_.begin(), stored_.end(),
                   [](const Stored& a, const Stored& b) { return a.time_s < b.time_s; });
  frames_.reserve(stored_.size());
  for (const Stored& s : stored_) frames_.push_back({s.time_s, s.frame_bytes, s.stats_bytes});
  hello_.start_s = frames_.front().time_s;
  hello_.end_s = frames_.back().time_s;
}

const RecordedFrame* Recording::frame_at(double time_s) const {
  const auto after =
      std::upper_bound(frames_.begin(), frames_.end(), time_s + 1e-9,
                       [](double t, const RecordedFrame& f) { return t < f.time_s; });
  if (after == frames_.begin()) return &frames_.front();
  return &*(after - 1);
}

}  // namespace aerie::view
