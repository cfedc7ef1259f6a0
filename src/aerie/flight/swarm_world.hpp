#pragma once
// SwarmWorld: what the UAVs of one simulation share, a service owned by the Simulation
// (core/service.hpp: `sim.service<SwarmWorld>()` in a reset()):
//  - the aircraft model cache: each aircraft type is loaded once and shared, immutable;
//  - the trim cache: a trimmed state per (model, airspeed, altitude band), so a 10,000-UAV
//    scenario does not run 10,000 trims;
//  - the neighbour index of the snapshot the background pass reads, built in the frame's
//    explicit stage (before_background), once per frame in which background work is due and
//    only when some agent uses it; agents then only read it.
// model(), trim() and use_neighbours() are set-up calls (main thread, during initialise).

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "aerie/core/service.hpp"
#include "aerie/core/snapshot.hpp"
#include "aerie/fdm/aircraft.hpp"
#include "aerie/fdm/trim.hpp"
#include "aerie/flight/neighbour_index.hpp"

namespace aerie::flight {

class SwarmWorld final : public core::Service {
 public:
  // The model at `path` (already resolved), loaded on first use. Throws std::runtime_error
  // with the loader's messages when it cannot be loaded.
  std::shared_ptr<const fdm::AircraftModel> model(const std::filesystem::path& path);

  // A level trim at the airspeed, with the altitude rounded to `altitude_band_ft`; the
  // caller places the result at its own position and heading. Throws on non-convergence.
  const fdm::TrimResult& trim(const fdm::AircraftModel& model, double vtrue_kts, double alt_msl_ft,
                              double lat_deg, double lon_deg);

  // An agent announces that it queries neighbours, and the shortest range it queries (the
  // grid's cell size; 0: no preference).
  void use_neighbours(double cell_m);
  double cell_size_m() const { return cell_m_; }

  // The stage: builds the index of `previous` when any agent uses it.
  void before_background(const core::Snapshot& previous) override;

  // The index of the snapshot the background pass of this frame reads. Index slots are the
  // snapshot's alive players, in snapshot order; see slot_of() / snapshot_index().
  const NeighbourIndex& neighbours() const { return index_; }
  std::uint64_t neighbours_frame() const { return built_frame_; }
  std::uint32_t slot_of(std::size_t snapshot_index) const { return slot_of_[snapshot_index]; }
  std::size_t snapshot_index(std::uint32_t slot) const { return snapshot_index_[slot]; }

  static constexpr double kAltitudeBand_ft = 10.0;

 private:
  std::map<std::string, std::shared_ptr<const fdm::AircraftModel>> models_;
  std::map<std::tuple<const fdm::AircraftModel*, long long, long long>, fdm::TrimResult> trims_;

  bool neighbours_used_ = false;
  std::uint64_t built_frame_ = std::numeric_limits<std::uint64_t>::max();
  double cell_m_ = 0.0;
  NeighbourIndex index_;
  std::vector<Vec3> pos_, vel_;
  std::vector<std::uint8_t> uav_, side_;
  std::vector<std::uint32_t> slot_of_;
  std::vector<std::size_t> snapshot_index_;
};

}  // namespace aerie::flight
