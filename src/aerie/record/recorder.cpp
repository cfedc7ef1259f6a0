#include "aerie/record/recorder.hpp"

#include <cmath>
#include <sstream>

#include "aerie/core/factory.hpp"
#include "aerie/core/simulation.hpp"

namespace aerie::record {

namespace {
const core::Registration<McapRecorder, core::FileHandler> kMcapRecorderType{
    "McapRecorder",
    "Records every `every`-th frame (players, states, autopilot modes, waypoints, Reynolds "
    "vectors, frame statistics) into an MCAP file with zstd chunks; docs/views.md."};
}  // namespace

std::uint64_t sim_time_ns(double time_s) {
  return time_s <= 0.0 ? 0 : static_cast<std::uint64_t>(std::llround(time_s * 1e9));
}

// The writer's bytes into the OutputFile; each completed chunk is handed to the kernel.
class McapRecorder::FileSink final : public ByteSink {
 public:
  explicit FileSink(core::OutputFile& out) : out_(out) {}
  void write(std::span<const std::uint8_t> bytes) override {
    out_.write(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }
  void chunk_done() override { out_.flush(); }

 private:
  core::OutputFile& out_;
};

void McapRecorder::declare_slots(core::SlotTable<McapRecorder>& t) {
  t.integer("every", &McapRecorder::every_, "Record every Nth frame (1: all of them)")
      .range(1, 1000000);
  t.time("chunkDuration", &McapRecorder::chunk_duration_s_,
         "Simulated time per chunk: what a killed run may lose at most")
      .range(0.01, 3600);
  t.integer("compressionLevel", &McapRecorder::zstd_level_, "zstd level of the chunks")
      .range(1, 19);
}

McapRecorder::McapRecorder() = default;
McapRecorder::~McapRecorder() = default;

void McapRecorder::open(const core::Simulation& sim) {
  frame_period_s_ = sim.frame_period_s();
  players_ = players_message(sim);
  // Numbers as text with every digit a double holds.
  const auto text = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  };
  run_metadata_ = {{"frame_rate_hz", text(sim.frame_rate_hz())},
                   {"record_every", std::to_string(every_)},
                   {"seed", std::to_string(sim.seed())},
                   {"players", std::to_string(sim.players().size())},
                   {"reference_lat_rad", text(sim.ref_latitude_rad())},
                   {"reference_lon_rad", text(sim.ref_longitude_rad())}};
  frames_ = 0;
  bytes_ = 0;
  out_.open(file_);  // throws BadInput("cannot write FILE: reason"): the run does not start
}

void McapRecorder::on_start(const core::Snapshot& initial) {
  sink_ = std::make_unique<FileSink>(out_);
  McapWriter::Options opt;
  opt.zstd_level = zstd_level_;
  writer_ = std::make_unique<McapWriter>(*sink_, opt);
  const auto schema = [&](const MessageSchema& s) {
    return writer_->add_schema(s.name, kSchemaEncoding, s.text);
  };
  players_channel_ =
      writer_->add_channel(schema(players_schema()), kPlayersTopic, kMessageEncoding);
  frame_channel_ = writer_->add_channel(schema(frame_schema()), kFrameTopic, kMessageEncoding);
  stats_channel_ = writer_->add_channel(schema(stats_schema()), kStatsTopic, kMessageEncoding);
  writer_->add_metadata("aerie.run", run_metadata_);
  players_.frame = initial.frame();
  encode_players(players_, buffer_);
  const std::uint64_t t = sim_time_ns(initial.time_s());
  writer_->write_message(players_channel_, t, t, buffer_);
  write_frame(initial, nullptr);
}

void McapRecorder::on_snapshot(const core::Snapshot& published, const core::FrameRecord& timing) {
  if (!writer_) return;
  write_frame(published, &timing);
}

void McapRecorder::write_frame(const core::Snapshot& s, const core::FrameRecord* timing) {
  const std::uint64_t t = sim_time_ns(s.time_s());
  // A chunk ends before the message that would make it span more than chunkDuration.
  if (!writer_->chunk_empty() && t - writer_->chunk_start_ns() >= sim_time_ns(chunk_duration_s_)) {
    writer_->end_chunk();
    if (!out_.error().empty()) {
      // The file is lost (a full disk): say why once, at the end of the run, and stop here.
      fail(out_.error());
      writer_.reset();
      return;
    }
  }
  encode_frame(s, buffer_);
  writer_->write_message(frame_channel_, t, t, buffer_);
  if (timing != nullptr) {
    encode_stats(stats_message(*timing, frame_period_s_), buffer_);
    writer_->write_message(stats_channel_, t, t, buffer_);
  }
  ++frames_;
}

void McapRecorder::on_finish(const core::RunReport& /*report*/) {
  if (writer_) {
    writer_->finish();
    bytes_ = writer_->bytes_written();
  }
  const std::string e = out_.close();
  if (!e.empty()) fail(e);
}

std::string McapRecorder::console_report() const {
  if (frames_ == 0 || !error().empty()) return {};
  std::ostringstream s;
  s.precision(3);
  s << "recorded " << frames_ << " frames to " << file_ << " (" << static_cast<double>(bytes_) / 1e6
    << " MB)\n";
  return s.str();
}

}  // namespace aerie::record
