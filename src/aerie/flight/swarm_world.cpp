#include "aerie/flight/swarm_world.hpp"

#include "aerie/core/phase_timer.hpp"
#include "aerie/flight/tags.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace aerie::flight {

namespace {
// Its build in the stats' phases_ms (core/phase_timer.hpp).
const core::PhaseId kNeighbourIndexPhase = core::register_phase("neighbour_index");
}  // namespace

std::shared_ptr<const fdm::AircraftModel> SwarmWorld::model(const std::filesystem::path& path) {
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
  const auto speed_key = std::llround(vtrue_kts * 100.0);
  const auto alt_key = std::llround(alt_msl_ft / kAltitudeBand_ft);
  const auto key = std::make_tuple(&model, speed_key, alt_key);
  auto it = trims_.find(key);
  if (it == trims_.end()) {
    fdm::TrimRequest req;
    req.vtrue_kts = static_cast<double>(speed_key) / 100.0;
    req.alt_msl_ft = static_cast<double>(alt_key) * kAltitudeBand_ft;
    req.lat_deg = lat_deg;
    req.lon_deg = lon_deg;
    req.psi_deg = 0.0;
    fdm::TrimResult r = fdm::trim(model, req);
    if (!r.converged) {
      // Kept, so 10,000 UAVs at one untrimmable state cost one trim and say the same.
      std::array<char, 96> at{};
      std::snprintf(at.data(), at.size(), " for level flight at %.1f kt, %.0f ft: ", req.vtrue_kts,
                    req.alt_msl_ft);
      r.message = "cannot trim " + model.name() + at.data() + r.message;
    }
    it = trims_.emplace(key, std::move(r)).first;
  }
  if (!it->second.converged) throw std::runtime_error(it->second.message);
  return it->second;
}

void SwarmWorld::use_neighbours(double cell_m) {
  neighbours_used_ = true;
  if (cell_m > 0.0 && (cell_m_ <= 0.0 || cell_m < cell_m_)) cell_m_ = cell_m;
}

void SwarmWorld::before_background(const core::Snapshot& snap) {
  if (!neighbours_used_ || built_frame_ == snap.frame()) return;
  core::lap(kNeighbourIndexPhase);  // the scheduler's next lap ends it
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
    uav_.push_back(is_uav(p) ? 1 : 0);
    side_.push_back(static_cast<std::uint8_t>(p.side));
  }
  index_.build({pos_, vel_, uav_, side_}, cell_m_ > 0.0 ? cell_m_ : 1000.0);
  built_frame_ = snap.frame();
}

}  // namespace aerie::flight
