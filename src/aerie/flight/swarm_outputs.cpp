#include "aerie/flight/swarm_outputs.hpp"

#include <cstdio>
#include <stdexcept>

#include "aerie/base/json_text.hpp"
#include "aerie/base/units.hpp"
#include "aerie/core/player.hpp"
#include "aerie/flight/uav.hpp"

namespace aerie::flight {

SummaryObserver::SummaryObserver(const core::Simulation& sim, SummarySettings settings)
    : summary_(settings) {
  for (const core::Player* p : sim.players()) {
    const auto* uav = dynamic_cast<const UAV*>(p);
    swarming_.push_back(uav != nullptr && uav->agent() != nullptr ? 1 : 0);
  }
}

void SummaryObserver::on_frame(const core::Snapshot& snap, const core::FrameRecord& /*timing*/) {
  frame_.time_s = snap.time_s();
  std::size_t n = 0;
  for (std::size_t i = 0; i < snap.size(); ++i) n += snap[i].is_uav() ? 1 : 0;
  frame_.resize(n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const core::PlayerState& p = snap[i];
    if (!p.is_uav()) continue;
    frame_.ids[k] = p.id;
    frame_.positions_ned_m[k] = p.pos_ned_m;
    frame_.velocities_ned_mps[k] = p.vel_ned_mps;
    frame_.altitude_agl_m[k] = p.alt_m;  // terrain at 0 m MSL, as the flight model has it
    frame_.swarming[k] = i < swarming_.size() ? swarming_[i] : 0;
    frame_.failed[k] = p.alive() ? 0 : 1;
    ++k;
  }
  summary_.observe(frame_);
}

TrajectoryWriter::TrajectoryWriter(const std::string& path, double rate_hz)
    : out_(path), period_s_(rate_hz > 0.0 ? 1.0 / rate_hz : 0.0) {
  if (!out_) throw std::runtime_error("cannot write " + path);
  out_ << "time_s,id,lat_deg,lon_deg,alt_m,north_m,east_m,down_m,phi_deg,theta_deg,psi_deg,"
          "tas_mps\n";
  thread_ = std::thread([this] { run(); });
}

TrajectoryWriter::~TrajectoryWriter() {
  finish();
}

void TrajectoryWriter::on_frame(const core::Snapshot& snap, const core::FrameRecord& /*t*/) {
  if (snap.time_s() + 1e-9 < next_s_) return;
  next_s_ += period_s_;
  if (next_s_ <= snap.time_s()) next_s_ = snap.time_s() + period_s_;
  std::vector<Row> rows;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!free_.empty()) {
      rows = std::move(free_.back());
      free_.pop_back();
    }
  }
  rows.clear();
  using units::rad_to_deg;
  for (const core::PlayerState& p : snap.players()) {
    if (!p.is_uav()) continue;
    rows.push_back({snap.time_s(), p.id, rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad), p.alt_m,
                    p.pos_ned_m.x, p.pos_ned_m.y, p.pos_ned_m.z, rad_to_deg(p.phi_rad),
                    rad_to_deg(p.theta_rad), rad_to_deg(p.psi_rad), p.tas_mps});
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(rows));
  }
  cv_.notify_one();
}

void TrajectoryWriter::run() {
  char line[320];
  for (;;) {
    std::vector<Row> rows;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return done_ || !queue_.empty(); });
      if (queue_.empty()) return;
      rows = std::move(queue_.front());
      queue_.pop_front();
    }
    for (const Row& r : rows) {
      const int len = std::snprintf(
          line, sizeof line, "%.3f,%u,%.9f,%.9f,%.3f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%.3f\n",
          r.time_s, r.id, r.lat_deg, r.lon_deg, r.alt_m, r.north_m, r.east_m, r.down_m, r.phi_deg,
          r.theta_deg, r.psi_deg, r.tas_mps);
      out_.write(line, len);
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    rows_ += rows.size();
    free_.push_back(std::move(rows));
  }
}

void TrajectoryWriter::finish() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
  out_.flush();
  out_.close();
}

std::uint64_t TrajectoryWriter::rows_written() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return rows_;
}

SwarmOutputs::SwarmOutputs(core::Simulation& sim, const SwarmOutputOptions& options)
    : options_(options) {
  for (const core::Player* p : sim.players()) any_uav_ = any_uav_ || p->is_uav();
  if (any_uav_ && (options.print_summary || !options.summary_json.empty())) {
    summary_ = std::make_unique<SummaryObserver>(sim, options.summary);
    sim.add_observer(*summary_);
  }
  if (!options.trajectories_csv.empty()) {
    trajectories_ =
        std::make_unique<TrajectoryWriter>(options.trajectories_csv, options.trajectory_rate_hz);
    sim.add_observer(*trajectories_);
  }
}

std::string SwarmOutputs::finish() {
  if (trajectories_) trajectories_->finish();
  if (!summary_) return {};
  if (!options_.summary_json.empty()) {
    std::ofstream out(options_.summary_json);
    if (!out) throw std::runtime_error("cannot write " + options_.summary_json);
    out << json_text(summary_->summary().to_json()) << '\n';
  }
  return options_.print_summary ? summary_->summary().to_text() : std::string();
}

}  // namespace aerie::flight
