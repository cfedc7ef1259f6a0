#include "aerie/hil/hil_service.hpp"

#include "aerie/core/io_handler.hpp"
#include "aerie/core/station.hpp"
#include "aerie/hil/pixhawk_ap.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

namespace aerie::hil {

namespace {

// Opens the links before the first frame of a run and reports at its end.
class HilLinksHandler final : public core::IoHandler {
 public:
  explicit HilLinksHandler(HilService& service) : service_(service) {}
  Delivery delivery() const override { return Delivery::None; }
  void open(const core::Simulation& /*sim*/) override { service_.start(); }
  void on_snapshot(const core::Snapshot& /*published*/,
                   const core::FrameRecord& /*timing*/) override {}
  std::string console_report() const override { return service_.report(); }

 private:
  HilService& service_;
};

}  // namespace

HilService::HilService() = default;

HilService::~HilService() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (pump_.joinable()) pump_.join();
  print_logs();
  links_.clear();  // closes the transports before the I/O thread stops
  io_.stop();
}

MavlinkLink& HilService::link(const std::string& url, std::uint8_t own_system,
                              std::uint8_t autopilot_system, const std::string& user) {
  const std::lock_guard lock(mutex_);
  auto it = links_.find(url);
  if (it != links_.end()) {
    if (it->second.first != user)
      throw std::invalid_argument("link " + url + " is already used by " + it->second.first);
    return *it->second.second;
  }
  auto link = std::make_unique<MavlinkLink>(url, own_system, autopilot_system, user);
  if (started_) link->open(io_);
  MavlinkLink& ref = *link;
  links_.emplace(url, std::make_pair(user, std::move(link)));
  pumped_.push_back(&ref);
  return ref;
}

void HilService::enroll(const PixhawkAP* ap) {
  if (std::find(enrolled_.begin(), enrolled_.end(), ap) == enrolled_.end()) enrolled_.push_back(ap);
  core::Station* station = ap->station();
  if (!handler_added_ && station != nullptr) {
    station->add_io_handler(std::make_unique<HilLinksHandler>(*this), "hardware in the loop");
    handler_added_ = true;
  }
}

void HilService::start() {
  const std::lock_guard lock(mutex_);
  if (started_) return;
  started_ = true;
  io_.start();
  for (auto& [url, entry] : links_) entry.second->open(io_);
  pump_ = std::thread([this] { pump(); });
}

std::string HilService::summary_json() const {
  nlohmann::json uavs = nlohmann::json::array();
  for (const PixhawkAP* ap : enrolled_) uavs.push_back(ap->summary());
  return uavs.dump();
}

std::vector<core::Service::Metric> HilService::run_metrics() const {
  if (enrolled_.empty()) return {};
  std::uint64_t losses = 0;
  std::uint64_t recoveries = 0;
  std::uint64_t timeouts = 0;
  double latency_max_ms = 0.0;
  for (const PixhawkAP* ap : enrolled_) {
    const HilCounters& c = ap->counters();
    losses += c.link_losses;
    recoveries += c.recoveries;
    timeouts += c.lockstep_timeouts;
    latency_max_ms = std::max(latency_max_ms, c.waypoint_latency_max_ms);
  }
  return {{"hil_uavs", static_cast<double>(enrolled_.size())},
          {"hil_link_losses", static_cast<double>(losses)},
          {"hil_recoveries", static_cast<double>(recoveries)},
          {"hil_lockstep_timeouts", static_cast<double>(timeouts)},
          {"hil_waypoint_latency_max_ms", latency_max_ms}};
}

std::string HilService::report() const {
  std::string out;
  for (const PixhawkAP* ap : enrolled_) out += ap->name() + ": " + ap->report_line() + "\n";
  const LockstepStage::Stats s = lockstep_stage_.stats();
  if (s.rounds > 0) {
    // How much the lockstep waits overlapped: answers awaited together per round.
    std::ostringstream line;
    line.precision(3);
    line << "lockstep: " << lockstep_stage_.size() << " UAVs stepped together, " << s.held_steps
         << " steps waited for their autopilot in " << s.rounds << " rounds ("
         << static_cast<double>(s.held_steps) / static_cast<double>(s.rounds)
         << " answers awaited together)\n";
    out += line.str();
  }
  return out;
}

void HilService::log(std::string line) {
  const std::lock_guard lock(log_mutex_);
  if (log_lines_.size() < 10000) log_lines_.push_back(std::move(line));
}

void HilService::print_logs() {
  std::vector<std::string> lines;
  {
    const std::lock_guard lock(log_mutex_);
    lines.swap(log_lines_);
  }
  if (lines.empty()) return;
  std::string text;
  for (const std::string& l : lines) text.append(l).append("\n");
  std::cerr << text << std::flush;
}

void HilService::kick() {
  {
    const std::lock_guard lock(mutex_);
    kicked_ = true;
  }
  wake_.notify_one();
}

void HilService::pump() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, std::chrono::microseconds(200), [this] { return kicked_ || stop_; });
    kicked_ = false;
    for (MavlinkLink* link : pumped_) link->flush();  // nothing to do costs an atomic a link
    // Printing may block on the console: not while a time-critical thread may want to kick.
    lock.unlock();
    print_logs();
    lock.lock();
  }
}

}  // namespace aerie::hil
