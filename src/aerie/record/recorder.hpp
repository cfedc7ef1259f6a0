#pragma once
// McapRecorder: records a run into an MCAP file (mcap.hpp) from its own handler thread,
// the messages of frame_message.hpp: the players at the start, then every `every`-th
// published frame with its statistics.
//
//   ioHandlers: { ( McapRecorder file: "run.mcap" every: 1 ) }
//   aerie run scenario.epp --record run.mcap [--record-every N]
//
// Chunks hold `chunkDuration` of simulated time (1 s by default) and are written to the file
// (write(2), no fdatasync) as each one ends: a run that is stopped (Ctrl-C) closes the file
// with its summary and footer; one that is killed (kill -9, a crash) leaves every completed
// chunk in the file, i.e. all but at most the last chunkDuration, which McapReader and the
// MCAP stream readers read (docs/views.md). fdatasync is not called: the data is safe from
// the process dying, and only an operating-system crash or power loss could lose what the
// kernel had not yet written back; syncing every second would make the recorder's latency
// depend on the disk.

#include <cstdint>
#include <string>
#include <vector>

#include "aerie/core/io_handler.hpp"
#include "aerie/core/output_file.hpp"
#include "aerie/record/frame_message.hpp"
#include "aerie/record/mcap.hpp"

namespace aerie::record {

class McapRecorder final : public core::FileHandler {
 public:
  static void declare_slots(core::SlotTable<McapRecorder>& t);

  McapRecorder();
  ~McapRecorder() override;

  Delivery delivery() const override { return Delivery::Every; }
  std::uint64_t stride() const override { return static_cast<std::uint64_t>(every_); }
  void open(const core::Simulation& sim) override;
  void on_start(const core::Snapshot& initial) override;
  void on_snapshot(const core::Snapshot& published, const core::FrameRecord& timing) override;
  void on_finish(const core::RunReport& report) override;
  std::string console_report() const override;

  void set_every(int every) { every_ = every; }

  // After the run.
  std::uint64_t frames_recorded() const { return frames_; }
  std::uint64_t bytes_written() const { return bytes_; }

 private:
  class FileSink;
  void write_frame(const core::Snapshot& s, const core::FrameRecord* timing);

  int every_ = 1;
  double chunk_duration_s_ = 1.0;
  int zstd_level_ = 3;

  double frame_period_s_ = 0.02;
  PlayersMessage players_;
  std::map<std::string, std::string> run_metadata_;
  core::OutputFile out_;
  std::unique_ptr<FileSink> sink_;
  std::unique_ptr<McapWriter> writer_;
  std::uint16_t players_channel_ = 0;
  std::uint16_t frame_channel_ = 0;
  std::uint16_t stats_channel_ = 0;
  std::vector<std::uint8_t> buffer_;
  std::uint64_t frames_ = 0;
  std::uint64_t bytes_ = 0;
};

// The nanosecond timestamp of a simulation time (log and publish times of every message).
std::uint64_t sim_time_ns(double time_s);

}  // namespace aerie::record
