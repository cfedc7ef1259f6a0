#pragma once
// Waypoint: one point of a Navigation route, given as north/east offsets from the
// simulation's reference point or as latitude/longitude, with an altitude above mean sea
// level (the scenario's `( Waypoint north: ( NauticalMiles 1.7 ) east: .. altitude: .. )`).

#include "aerie/base/geodesy.hpp"
#include "aerie/core/component.hpp"
#include "aerie/core/slot.hpp"

namespace aerie::flight {

class Waypoint final : public core::Component {
 public:
  static void declare_slots(core::SlotTable<Waypoint>& t);

  // Geodetic position, resolving north/east through the reference frame.
  geo::Geodetic resolve(const geo::LocalFrame& reference) const;
  double altitude_m() const { return altitude_m_; }

  void validate(edl::Diagnostics& diags) const override;

 private:
  double north_m_ = 0.0;
  double east_m_ = 0.0;
  double lat_rad_ = 0.0;
  double lon_rad_ = 0.0;
  double altitude_m_ = 0.0;
};

}  // namespace aerie::flight
