#pragma once
// A recording held in memory for the viewer's playback (aerie replay FILE --view), so the
// browser can seek anywhere: every /aerie/frame message as recorded (the bytes the viewer is
// sent), each with its /aerie/stats message, in time order. It takes about the recording's
// uncompressed size (152 bytes a player a frame: 1 GB for 10 minutes of 1,000 UAVs at 10 Hz).

#include <cstdint>
#include <string>
#include <vector>

#include "aerie/view/messages.hpp"
#include "aerie/view/replay_view.hpp"

namespace aerie::view {

class Recording final {
 public:
  // Reads the whole file (a cut file up to its last complete chunk). Throws
  // record::FormatError naming the file and offset, or ViewError when it holds no frame.
  explicit Recording(const std::string& path);

  // The hello of a replay: players, rate, reference point and time span.
  const HelloInfo& hello() const { return hello_; }
  double frame_period_s() const { return frame_period_s_; }
  std::size_t size() const { return frames_.size(); }
  bool truncated() const { return truncated_; }
  // The newest frame at or before `time_s` (the first one before it).
  const RecordedFrame* frame_at(double time_s) const;

 private:
  struct Stored {
    double time_s = 0.0;
    std::uint64_t frame = 0;
    std::vector<std::uint8_t> frame_bytes;
    std::vector<std::uint8_t> stats_bytes;
  };
  HelloInfo hello_;
  double frame_period_s_ = 0.02;
  bool truncated_ = false;
  std::vector<Stored> stored_;
  std::vector<RecordedFrame> frames_;  // views of stored_
};

}  // namespace aerie::view
