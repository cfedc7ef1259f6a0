#pragma once
// RandomSwarm: a generator in a simulation's `players` list that stands for `count` UAVs
// built from one template form and placed at random, as the thesis's demo 2 places its
// swarm:
//
//   swarm: ( RandomSwarm id: 100 count: SWARM_SIZE radius: ( NauticalMiles 2 )
//            minAltitude: ( Feet 13700 ) maxAltitude: ( Feet 14300 )
//            minSeparation: ( Meters 100 )
//            template: ( UAV type: "Rascal110" dynamicsModel: ( FlightModel ) pilot: ( SimAP )
//                            oca: ( ReynoldsAgent ) ) )
//
// The template is built `count` times when the scenario is built (ids id, id+1, ...; a
// problem in it is reported once); placement happens when the simulation is initialised,
// from the run's seed (stream `stream` of aerie::Random), so --seed changes the placement and
// the thread count never does. Positions are uniform over the disc of `radius` around
// (centerNorth, centerEast) from the reference point, altitudes uniform in [minAltitude,
// maxAltitude], no two closer than minSeparation (3-D). Headings are uniform over
// `headingSpread` centred on `heading` (the default spread, 360 degrees, is every heading, as
// the thesis's demo 2; 0 starts them all on `heading`, so thousands of UAVs 100 m apart do not
// start in head-on encounters); the spread never moves the positions. The UAVs fly at the
// template's initVelocity (0: the flight model's cruise speed), trimmed.

#include <cstdint>
#include <memory>
#include <vector>

#include "aerie/base/units.hpp"
#include "aerie/core/player.hpp"

namespace aerie::flight {

class RandomSwarm final : public core::Player {
 public:
  static void declare_slots(core::SlotTable<RandomSwarm>& t);

  bool build_slot(const edl::Node& form, const edl::Slot& slot, core::Builder& builder) override;
  std::vector<core::Player*> expand(core::Simulation& sim, std::uint64_t seed) override;
  void validate(edl::Diagnostics& diags) const override;

  const std::vector<core::Player*>& members() const { return members_; }

 private:
  // The heading of a member drawn u (uniform in [0, 1)), in [0, 2 pi).
  double initial_heading(double u) const;

  std::int64_t count_ = 0;
  double radius_m_ = 3704.0;
  double center_north_m_ = 0.0;
  double center_east_m_ = 0.0;
  double min_alt_m_ = 4175.76;  // 13,700 ft
  double max_alt_m_ = 4358.64;  // 14,300 ft
  double min_separation_m_ = 100.0;
  double heading_rad_ = 0.0;
  double heading_spread_rad_ = 2 * units::kPi;  // any heading
  std::int64_t stream_ = 0;
  core::Player* template_ = nullptr;  // the slot's declared binding (documentation only)
  std::vector<core::Player*> members_;
  bool template_given_ = false;
};

}  // namespace aerie::flight
