#pragma once
// ViewHandler: `aerie run --view`. An I/O handler (core/io_handler.hpp) that owns a ViewServer
// and hands it, from the handler's own thread, the newest snapshot as a frame message
// (record/frame_message.hpp: the bytes a recording holds) with its frame statistics, at most
// `stream_rate_hz` times a second. It takes the newest snapshot (Delivery::Latest), so a slow
// viewer or browser never holds up a frame; P_rt stays exact (FrameRecord::frames_on_time).
//
// open() (main thread, before the first frame) binds the server: a port in use or a bad
// address refuses the run with a BadInput naming it.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "aerie/core/io_handler.hpp"
#include "aerie/view/server.hpp"

namespace aerie::view {

class ViewHandler final : public core::IoHandler {
 public:
  explicit ViewHandler(ViewOptions options);
  ~ViewHandler() override;

  Delivery delivery() const override { return Delivery::Latest; }
  void open(const core::Simulation& sim) override;
  void on_start(const core::Snapshot& initial) override;
  void on_snapshot(const core::Snapshot& published, const core::FrameRecord& timing) override;
  void on_finish(const core::RunReport& report) override;

  // After open().
  std::string url() const { return server_->url(); }
  bool loopback_only() const { return server_->loopback_only(); }
  const ViewServer& server() const { return *server_; }

 private:
  using Clock = std::chrono::steady_clock;
  void publish(const core::Snapshot& snapshot, const core::FrameRecord& timing);

  std::unique_ptr<ViewServer> server_;
  double period_s_ = 0.02;
  Clock::time_point last_sent_{};
  std::int64_t window_max_ns_ = 0;  // the longest update since the last frame sent
};

}  // namespace aerie::view
