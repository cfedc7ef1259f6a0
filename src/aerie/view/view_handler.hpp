#pragma once
// ViewHandler: `aerie run --view`. An I/O handler (core/io_handler.hpp) that owns a ViewServer
// and hands it, from the handler's own thread, the newest snapshot as a frame message at most
// `stream_rate_hz` times a second, plus the run's frame statistics twice a second. It takes
// the newest snapshot (Delivery::Latest), so a slow viewer or browser never holds up a frame.
//
// open() (main thread, before the first frame) binds the server: a port in use or a bad
// address refuses the run with a BadInput naming it.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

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
  void publish(const core::Snapshot& snapshot, const core::FrameRecord& timing);
  void publish_stats(const core::FrameRecord& timing, bool final_stats);

  std::unique_ptr<ViewServer> server_;
  double period_s_ = 0.02;
  std::chrono::steady_clock::time_point last_frame_{};
  std::chrono::steady_clock::time_point last_stats_{};
  // Frame statistics over the frames this handler saw (a Latest handler may miss some).
  std::uint64_t seen_ = 0;
  std::uint64_t in_time_ = 0;
  std::uint64_t late_ = 0;
  std::int64_t window_max_ns_ = 0;  // the longest update since the last stats message
};

}  // namespace aerie::view
