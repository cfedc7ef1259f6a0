// FlightModel's publication (fdm::AircraftModel::vehicle_data) against the one it replaced, kept
// here as the reference: the full data(), the atmosphere sampled again at its h-sl and the
// same conversions. The vehicle state and the player's state must be the same bits, frame after
// frame, for UAVs under SimAP in level flight, near the ground, with spread steps, over the
// north pole and across the antimeridian.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "aerie/base/units.hpp"
#include "aerie/core/clock.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/flight_model.hpp"
#include "aerie/flight/uav.hpp"

namespace aerie::flight {
namespace {

// FlightModel::publish before vehicle_data(), on the engine's full data().
VehicleState publication_from_data(const FlightModel& fm, const geo::LocalFrame& reference) {
  constexpr double kFtToM = units::kFootToMeter;
  constexpr double kPsfToPa = 47.880258980335840;
  constexpr double kSlugFt3ToKgM3 = 515.378818393197;
  const fdm::AircraftModel& m = fm.model();
  const fdm::FlightData d = m.data(fm.aircraft_state());
  VehicleState v;
  v.time_s = d.time_s;
  v.position = {units::deg_to_rad(d.lat_deg), units::deg_to_rad(d.lon_deg), d.alt_geod_ft * kFtToM};
  v.altitude_msl_m = d.alt_msl_ft * kFtToM;
  v.position_ned_m = reference.to_ned(v.position);
  v.velocity_ned_mps = d.vned_fps * kFtToM;
  v.phi_rad = units::deg_to_rad(d.phi_deg);
  v.theta_rad = units::deg_to_rad(d.theta_deg);
  v.psi_rad = units::deg_to_rad(d.psi_deg);
  v.body_rates_rad_s = d.pqr_rad_s;
  v.specific_force_body_mps2 = d.force_body_lbf * (kFtToM / m.mass_slug());
  v.true_airspeed_mps = units::kt_to_mps(d.vtrue_kts);
  v.alpha_rad = units::deg_to_rad(d.alpha_deg);
  v.beta_rad = units::deg_to_rad(d.beta_deg);
  v.dynamic_pressure_pa = d.qbar_psf * kPsfToPa;
  const fdm::AtmosphereSample air = m.atmosphere().at(d.alt_msl_ft);
  v.static_pressure_pa = air.pressure_psf * kPsfToPa;
  v.air_temperature_k = air.temperature_R / 1.8;
  v.air_density_kg_m3 = air.density_slug_ft3 * kSlugFt3ToKgM3;
  v.equivalent_airspeed_mps = std::sqrt(2.0 * v.dynamic_pressure_pa /
                                        (m.atmosphere().sea_level_density() * kSlugFt3ToKgM3));
  return v;
}

// The names of the doubles that differ in their bits ("" when none).
class BitDiff {
 public:
  void check(const char* name, double expected, double actual) {
    if (std::bit_cast<std::uint64_t>(expected) == std::bit_cast<std::uint64_t>(actual)) return;
    out_.precision(17);
    out_ << name << " " << expected << " != " << actual << "; ";
  }
  void check(const std::string& name, const Vec3& expected, const Vec3& actual) {
    check((name + ".x").c_str(), expected.x, actual.x);
    check((name + ".y").c_str(), expected.y, actual.y);
    check((name + ".z").c_str(), expected.z, actual.z);
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

std::string differences(const VehicleState& e, const VehicleState& a, const core::PlayerState& s) {
  BitDiff d;
  d.check("time_s", e.time_s, a.time_s);
  d.check("lat", e.position.lat_rad, a.position.lat_rad);
  d.check("lon", e.position.lon_rad, a.position.lon_rad);
  d.check("alt", e.position.alt_m, a.position.alt_m);
  d.check("altitude_msl", e.altitude_msl_m, a.altitude_msl_m);
  d.check("position_ned", e.position_ned_m, a.position_ned_m);
  d.check("velocity_ned", e.velocity_ned_mps, a.velocity_ned_mps);
  d.check("phi", e.phi_rad, a.phi_rad);
  d.check("theta", e.theta_rad, a.theta_rad);
  d.check("psi", e.psi_rad, a.psi_rad);
  d.check("body_rates", e.body_rates_rad_s, a.body_rates_rad_s);
  d.check("specific_force", e.specific_force_body_mps2, a.specific_force_body_mps2);
  d.check("tas", e.true_airspeed_mps, a.true_airspeed_mps);
  d.check("eas", e.equivalent_airspeed_mps, a.equivalent_airspeed_mps);
  d.check("alpha", e.alpha_rad, a.alpha_rad);
  d.check("beta", e.beta_rad, a.beta_rad);
  d.check("qbar", e.dynamic_pressure_pa, a.dynamic_pressure_pa);
  d.check("static_pressure", e.static_pressure_pa, a.static_pressure_pa);
  d.check("temperature", e.air_temperature_k, a.air_temperature_k);
  d.check("density", e.air_density_kg_m3, a.air_density_kg_m3);
  // The player's state is the vehicle state's fields.
  d.check("player lat", e.position.lat_rad, s.lat_rad);
  d.check("player lon", e.position.lon_rad, s.lon_rad);
  d.check("player alt", e.position.alt_m, s.alt_m);
  d.check("player pos_ned", e.position_ned_m, s.pos_ned_m);
  d.check("player vel_ned", e.velocity_ned_mps, s.vel_ned_mps);
  d.check("player phi", e.phi_rad, s.phi_rad);
  d.check("player theta", e.theta_rad, s.theta_rad);
  d.check("player psi", e.psi_rad, s.psi_rad);
  d.check("player tas", e.true_airspeed_mps, s.tas_mps);
  return d.str();
}

TEST(Publication, SameBitsAsTheFullDataPath) {
  // u1 level at 14,000 ft; u2 near the ground (the step works out the local frame itself),
  // its steps spread; u3 over the north pole; u4 east across 180 degrees of longitude.
  auto l = core::load_scenario_text(
      "( Simulation latitude: 39.0084648 longitude: -104.8887177 players: {\n"
      "  u1: ( UAV id: 1 initAlt: ( Feet 14000 ) initHeading: ( Degrees 90 )\n"
      "        dynamicsModel: ( FlightModel ) pilot: ( SimAP ) )\n"
      "  u2: ( UAV id: 2 initAlt: ( Feet 600 ) initHeading: ( Degrees 200 ) initXPos: 800\n"
      "        dynamicsModel: ( FlightModel stepPhase: spread ) pilot: ( SimAP ) )\n"
      "  u3: ( UAV id: 3 initLatitude: 89.9997 initLongitude: 20 initAlt: ( Feet 8000 )\n"
      "        initHeading: 0 dynamicsModel: ( FlightModel ) pilot: ( SimAP ) )\n"
      "  u4: ( UAV id: 4 initLatitude: 0.1 initLongitude: 179.9998 initAlt: ( Feet 8000 )\n"
      "        initHeading: ( Degrees 90 ) dynamicsModel: ( FlightModel ) pilot: ( SimAP ) ) } )",
      "publication.edl");
  ASSERT_TRUE(l->ok()) << l->messages();
  core::Simulation& sim = l->sim();
  sim.initialize(1);
  std::vector<const FlightModel*> engines;
  for (core::Player* p : sim.players()) {
    auto* uav = dynamic_cast<UAV*>(p);
    ASSERT_NE(uav, nullptr);
    engines.push_back(dynamic_cast<const FlightModel*>(uav->dynamics()));
    ASSERT_NE(engines.back(), nullptr);
  }
  core::ManualClock clock;
  const int kFrames = 150;  // 3 s at 50 Hz
  for (int frame = 0; frame <= kFrames; ++frame) {
    if (frame > 0) sim.step(clock);
    for (std::size_t i = 0; i < engines.size(); ++i) {
      const FlightModel& fm = *engines[i];
      ASSERT_FALSE(fm.vehicle_state().failed) << "UAV " << i + 1 << " at frame " << frame;
      const VehicleState expected = publication_from_data(fm, sim.reference());
      EXPECT_EQ(differences(expected, fm.vehicle_state(), sim.players()[i]->state()), "")
          << "UAV " << i + 1 << " at frame " << frame;
    }
  }
  // The flights went where they were meant to (else the comparison proves less).
  EXPECT_LT(engines[1]->vehicle_state().altitude_msl_m, 304.8);  // under 1,000 ft
  // Past the pole, near the opposite meridian (the track passes some metres beside the pole).
  EXPECT_NEAR(units::rad_to_deg(engines[2]->vehicle_state().position.lon_rad), 20.0 - 180.0, 10.0);
  EXPECT_LT(units::rad_to_deg(engines[3]->vehicle_state().position.lon_rad), -179.99);
}

}  // namespace
}  // namespace aerie::flight
