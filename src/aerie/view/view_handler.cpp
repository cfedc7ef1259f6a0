#include "aerie/view/view_handler.hpp"

#include <algorithm>
#include <utility>

#include "aerie/core/errors.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/record/frame_message.hpp"
#include "aerie/view/messages.hpp"

namespace aerie::view {

ViewHandler::ViewHandler(ViewOptions options)
    : server_(std::make_unique<ViewServer>(std::move(options))) {}

ViewHandler::~ViewHandler() = default;

void ViewHandler::open(const core::Simulation& sim) {
  period_s_ = sim.frame_period_s();
  server_->set_hello(hello_json(live_hello(sim)));
  try {
    server_->start();
  } catch (const ViewError& e) {
    throw core::BadInput(std::string("--view: ") + e.what());
  }
}

void ViewHandler::on_start(const core::Snapshot& initial) {
  publish(initial, core::FrameRecord{});
}

void ViewHandler::on_snapshot(const core::Snapshot& published, const core::FrameRecord& timing) {
  window_max_ns_ = std::max(window_max_ns_, timing.update_ns);
  const Clock::time_point now = Clock::now();
  const auto interval = std::chrono::duration<double>(1.0 / server_->options().stream_rate_hz);
  if (now - last_sent_ >= interval) {
    last_sent_ = now;
    publish(published, timing);
  }
}

void ViewHandler::on_finish(const core::RunReport& /*report*/) {
  // A moment for the clients to get the last state before the connections close.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  server_->stop();
}

void ViewHandler::publish(const core::Snapshot& snapshot, const core::FrameRecord& timing) {
  // Stats first: a client gets the texts that changed before the frame they describe.
  const record::StatsMessage stats = record::stats_message(timing, period_s_);
  server_->publish_text("stats", stats_json(stats, static_cast<double>(window_max_ns_) * 1e-6));
  window_max_ns_ = 0;
  auto bytes = std::make_shared<ViewServer::Bytes>();
  record::encode_frame(snapshot, *bytes);
  server_->publish_frame(std::move(bytes));
}

}  // namespace aerie::view
