#pragma once
// The core's file outputs, as I/O handlers (io_handler.hpp), so a scenario can list them in
// its Station's `ioHandlers` and the command line's --frames-csv / --stats add the same:
//
//   ioHandlers: { ( FrameLogWriter file: "frames.csv" ) ( StatsWriter file: "stats.json" ) }
//
//  - FrameLogWriter: one CSV row per frame (frame,sim_time_s,update_ms,lag_ms,late), written
//    on its own thread as the run goes (an interrupted run keeps every frame so far).
//  - StatsWriter: the frame statistics (thesis eq. 1), the phases of the timed frames
//    (phases_ms, phase_timer.hpp) and the run's description as JSON, written when the run ends.

#include "aerie/core/io_handler.hpp"
#include "aerie/core/output_file.hpp"

namespace aerie::core {

class FrameScheduler;

class FrameLogWriter final : public FileHandler {
 public:
  static void declare_slots(SlotTable<FrameLogWriter>& t);  // file (from FileHandler)
  // Every frame's timing, in order, without copying its players (it writes none).
  Delivery delivery() const override { return Delivery::Timing; }
  void open(const Simulation& sim) override;
  void on_snapshot(const Snapshot& published, const FrameRecord& timing) override;
  void on_finish(const RunReport& report) override;

 private:
  OutputFile out_;
};

class StatsWriter final : public FileHandler {
 public:
  static void declare_slots(SlotTable<StatsWriter>& t);  // file (from FileHandler)
  Delivery delivery() const override { return Delivery::None; }
  void open(const Simulation& sim) override;
  void on_snapshot(const Snapshot& /*published*/, const FrameRecord& /*timing*/) override {}
  void on_finish(const RunReport& report) override;

 private:
  OutputFile out_;
  const FrameScheduler* scheduler_ = nullptr;  // its phase samples, read after the run
};

}  // namespace aerie::core
