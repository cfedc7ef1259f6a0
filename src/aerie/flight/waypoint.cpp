#include "aerie/flight/waypoint.hpp"

#include "aerie/base/units.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/edl/source.hpp"

namespace aerie::flight {

namespace {
const core::Registration<Waypoint, core::Component> kWaypointType{
    "Waypoint",
    "A point of a route: north/east offsets from the reference point, or latitude/longitude, and "
    "an altitude above mean sea level."};
}  // namespace

void Waypoint::declare_slots(core::SlotTable<Waypoint>& t) {
  t.distance("north", &Waypoint::north_m_, "North offset from the simulation's reference point")
      .range(-1e7, 1e7);
  t.distance("east", &Waypoint::east_m_, "East offset from the simulation's reference point")
      .range(-1e7, 1e7);
  t.angle("latitude", &Waypoint::lat_rad_, "Latitude (instead of north/east); bare: degrees")
      .range(-units::kPi / 2, units::kPi / 2)
      .bare("Degrees", units::kDegToRad);
  t.angle("longitude", &Waypoint::lon_rad_, "Longitude (with latitude); bare: degrees")
      .range(-units::kPi, units::kPi)
      .bare("Degrees", units::kDegToRad);
  t.distance("altitude", &Waypoint::altitude_m_, "Altitude above mean sea level")
      .range(-1e3, 1e5)
      .required();
}

geo::Geodetic Waypoint::resolve(const geo::LocalFrame& reference) const {
  if (slot_given("latitude")) return {lat_rad_, lon_rad_, altitude_m_};
  geo::Geodetic g = reference.to_geodetic({north_m_, east_m_, 0.0});
  g.alt_m = altitude_m_;
  return g;
}

void Waypoint::validate(edl::Diagnostics& diags) const {
  const bool ne = slot_given("north") || slot_given("east");
  const bool ll = slot_given("latitude") || slot_given("longitude");
  if (ne && ll)
    diags.error(location(), "Waypoint: give north/east or latitude/longitude, not both");
  if (slot_given("latitude") != slot_given("longitude")) {
    diags.error(location(), "Waypoint: latitude and longitude go together");
  }
}

}  // namespace aerie::flight
