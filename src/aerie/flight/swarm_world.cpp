#include "aerie/flight/swarm_world.hpp"

#include <cmath>
#include <stdexcept>

namespace aerie::flight {

std::shared_ptr<const fdm::AircraftModel> SwarmWorld::model(const std::filesystem::path& path) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const std::string key = path.lexically_normal().string();
  if (auto it = models_.find(key); it != models_.end()) return it->second;
  fdm::LoadReport report;
  auto m = fdm::AircraftModel::load(path, report);
  if (!m) {
    std::string what = "cannot load aircraft " + key;
    what += "\n" + report.format();
    throw std::runtime_error(what);
  }
  models_.emplace(key, m);
  return m;
}

const fdm::TrimResult& SwarmWorld::trim(const fdm::AircraftModel& model, double vtrue_kts,
                                        double alt_msl_ft, double lat_deg, double lon_deg) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto speed_key = std::llround(vtrue_kts * 100.0);
  const auto alt_key = std::llround(alt_msl_ft / kAltitudeBand_ft);
  const auto key = std::make_tuple(&model, speed_key, alt_key);
  if (auto it = trims_.find(key); it != trims_.end()) return it->second;
  fdm::TrimRequest req;
  req.vtrue_kts = static_cast<double>(speed_key) / 100.0;
  req.alt_msl_ft = static_cast<double>(alt_key) * kAltitudeBand_ft;
  req.lat_deg = lat_deg;
  req.lon_deg = lon_deg;
  req.psi_deg = 0.0;
  fdm::TrimResult r = fdm::trim(model, req);
  if (!r.converged) {
    throw std::runtime_error("trim of " + model.name() + " at " + std::to_string(req.vtrue_kts) +
                             " kt, " + std::to_string(req.alt_msl_ft) +
                             " ft did not converge: " + r.message);
  }
  return trims_.emplace(key, std::move(r)).first->second;
}

void SwarmWorld::request_cell_size(double cell_m) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (cell_m > 0.0 && (cell_m_ <= 0.0 || cell_m < cell_m_)) cell_m_ = cell_m;
}

const NeighbourIndex& SwarmWorld::neighbours(const core::Snapshot& snap) {
  if (built_frame_.load(std::memory_order_acquire) == snap.frame()) return index_;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (built_frame_.load(std::memory_order_relaxed) == snap.frame()) return index_;
  const std::size_t n = snap.size();
  pos_.clear();
  vel_.clear();
  uav_.clear();
  side_.clear();
  snapshot_index_.clear();
  slot_of_.assign(n, kNoNeighbour);
  for (std::size_t i = 0; i < n; ++i) {
    const core::PlayerState& p = snap[i];
    if (!p.alive()) continue;
    slot_of_[i] = static_cast<std::uint32_t>(pos_.size());
    snapshot_index_.push_back(i);
    pos_.push_back(p.pos_ned_m);
    vel_.push_back(p.vel_ned_mps);
    uav_.push_back(p.is_uav() ? 1 : 0);
    side_.push_back(static_cast<std::uint8_t>(p.side));
  }
  index_.build({pos_, vel_, uav_, side_}, cell_m_ > 0.0 ? cell_m_ : 1000.0);
  built_frame_.store(snap.frame(), std::memory_order_release);
  return index_;
}

}  // namespace aerie::flight
