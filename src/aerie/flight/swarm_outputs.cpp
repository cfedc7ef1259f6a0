#include "aerie/flight/swarm_outputs.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "aerie/base/json_text.hpp"
#include "aerie/base/units.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/tags.hpp"
#include "aerie/flight/uav.hpp"

namespace aerie::flight {

namespace {
const core::Registration<SummaryWriter, core::IoHandler> kSummaryWriterType{
    "SummaryWriter",
    "The swarm summary (minimum separation, near misses, radius, groups, losses) from every "
    "frame: printed at the end and written as JSON to `file`."};
const core::Registration<TrajectoryWriter, core::FileHandler> kTrajectoryWriterType{
    "TrajectoryWriter",
    "Writes every UAV's position and attitude as CSV every 1/rate seconds of simulated time."};
}  // namespace

// ---- SummaryWriter -----------------------------------------------------------------------------

void SummaryWriter::declare_slots(core::SlotTable<SummaryWriter>& t) {
  t.string("file", &SummaryWriter::file_, "JSON file for the summary (none: printed only)");
  t.boolean("print", &SummaryWriter::print_, "Print the summary at the end of the run");
  t.distance("nearMiss", &SummaryWriter::near_miss_m_,
             "Separation below which two UAVs count as a near miss")
      .range(0.1, 1e4);
}

std::vector<std::filesystem::path> SummaryWriter::output_paths() const {
  if (file_.empty()) return {};
  return {std::filesystem::path(file_)};
}

void SummaryWriter::open(const core::Simulation& sim) {
  settings_.near_miss_m = near_miss_m_;
  summary_ = SwarmSummary(settings_);
  swarming_.clear();
  any_uav_ = false;
  for (const core::Player* p : sim.players()) {
    const auto* uav = dynamic_cast<const UAV*>(p);
    any_uav_ = any_uav_ || uav != nullptr;
    swarming_.push_back(uav != nullptr && uav->agent() != nullptr ? 1 : 0);
  }
  services_ = sim.services();
  if (!file_.empty()) out_.open(file_);
}

void SummaryWriter::on_snapshot(const core::Snapshot& snap, const core::FrameRecord& /*t*/) {
  if (!any_uav_) return;
  frame_.time_s = snap.time_s();
  std::size_t n = 0;
  for (const core::PlayerState& p : snap.players()) n += is_uav(p) ? 1 : 0;
  frame_.resize(n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const core::PlayerState& p = snap[i];
    if (!is_uav(p)) continue;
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

void SummaryWriter::on_finish(const core::RunReport& /*report*/) {
  if (!out_.is_open()) return;
  nlohmann::json json = summary_.to_json();
  for (const core::Service* service : services_) {
    const std::string key = service->summary_key();
    if (!key.empty()) json[key] = nlohmann::json::parse(service->summary_json(), nullptr, false);
  }
  out_.write(json_text(json) + "\n");
  const std::string e = out_.close();
  if (!e.empty()) fail(e);
}

std::string SummaryWriter::console_report() const {
  return print_ && any_uav_ ? summary_.to_text() : std::string();
}

// ---- TrajectoryWriter --------------------------------------------------------------------------

void TrajectoryWriter::declare_slots(core::SlotTable<TrajectoryWriter>& t) {
  t.frequency("rate", &TrajectoryWriter::rate_hz_, "Rows per UAV per simulated second")
      .range(1e-3, 1e4);
}

void TrajectoryWriter::open(const core::Simulation& sim) {
  // Every stride-th frame: at 50 Hz and 1 Hz, frames 0, 50, 100... (t = 0, 1, 2 s).
  stride_ = static_cast<std::uint64_t>(
      std::max(1.0, std::round(sim.frame_rate_hz() / std::max(rate_hz_, 1e-9))));
  rows_ = 0;
  out_.open(file_);
  out_.write(
      "time_s,id,lat_deg,lon_deg,alt_m,north_m,east_m,down_m,phi_deg,theta_deg,psi_deg,"
      "tas_mps\n");
}

void TrajectoryWriter::on_snapshot(const core::Snapshot& snap, const core::FrameRecord& /*t*/) {
  using units::rad_to_deg;
  std::array<char, 320> line{};
  for (const core::PlayerState& p : snap.players()) {
    if (!is_uav(p)) continue;
    const int len = std::snprintf(
        line.data(), line.size(), "%.3f,%u,%.9f,%.9f,%.3f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%.3f\n",
        snap.time_s(), p.id, rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad), p.alt_m, p.pos_ned_m.x,
        p.pos_ned_m.y, p.pos_ned_m.z, rad_to_deg(p.phi_rad), rad_to_deg(p.theta_rad),
        rad_to_deg(p.psi_rad), p.tas_mps);
    out_.write(std::string_view(line.data(), static_cast<std::size_t>(len)));
    ++rows_;
  }
}

void TrajectoryWriter::on_finish(const core::RunReport& /*report*/) {
  const std::string e = out_.close();
  if (!e.empty()) fail(e);
}

}  // namespace aerie::flight
