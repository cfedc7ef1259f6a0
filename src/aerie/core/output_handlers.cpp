#include "aerie/core/output_handlers.hpp"

#include "aerie/core/factory.hpp"
#include "aerie/core/phase_timer.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/core/simulation.hpp"

namespace aerie::core {

namespace {
const Registration<FrameLogWriter, FileHandler> kFrameLogWriterType{
    "FrameLogWriter",
    "Writes one CSV row per frame (frame,sim_time_s,update_ms,lag_ms,late) as the run goes."};
const Registration<StatsWriter, FileHandler> kStatsWriterType{
    "StatsWriter",
    "Writes the frame statistics (P_rt, update-duration percentiles and histogram) and the "
    "run's description as JSON when the run ends."};
}  // namespace

void FrameLogWriter::declare_slots(SlotTable<FrameLogWriter>& /*t*/) {}

void FrameLogWriter::open(const Simulation& /*sim*/) {
  out_.open(file_);
  out_.write(frames_csv_header());
}

void FrameLogWriter::on_snapshot(const Snapshot& /*published*/, const FrameRecord& timing) {
  out_.write(frames_csv_row(timing));
}

void FrameLogWriter::on_finish(const RunReport& /*report*/) {
  const std::string e = out_.close();
  if (!e.empty()) fail(e);
}

void StatsWriter::declare_slots(SlotTable<StatsWriter>& /*t*/) {}

void StatsWriter::open(const Simulation& sim) {
  scheduler_ = sim.initialized() ? &sim.scheduler() : nullptr;
  out_.open(file_);
}

void StatsWriter::on_finish(const RunReport& report) {
  // The run has ended (on_finish follows the last frame), so the samples are complete.
  out_.write(scheduler_ != nullptr
                 ? stats_json(report.stats, report.info, scheduler_->phase_summary())
                 : stats_json(report.stats, report.info));
  const std::string e = out_.close();
  if (!e.empty()) fail(e);
}

}  // namespace aerie::core
