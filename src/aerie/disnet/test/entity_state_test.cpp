#include "aerie/disnet/entity_state.hpp"

#include <gtest/gtest.h>

#include <array>

#include "aerie/base/geodesy.hpp"
#include "aerie/base/units.hpp"
#include "aerie/dis/orientation.hpp"

namespace aerie::disnet {
namespace {

using units::kDegToRad;

TEST(ForceId, FromTheSide) {
  EXPECT_EQ(force_id(core::Side::Blue), 1);
  EXPECT_EQ(force_id(core::Side::Red), 2);
  EXPECT_EQ(force_id(core::Side::White), 3);
  EXPECT_EQ(force_id(core::Side::Yellow), 0);
  EXPECT_EQ(force_id(core::Side::Cyan), 0);
  EXPECT_EQ(force_id(core::Side::Gray), 0);
}

TEST(Marking, LabelElseTypeAndIdKeepingTheIdWhole) {
  EXPECT_EQ(marking_text("north1", "Rascal110", 1), "north1");
  EXPECT_EQ(marking_text("averyveryverylonglabel", "", 1), "averyveryve");
  EXPECT_EQ(marking_text("", "Rascal110", 101), "Rascal1-101");
  EXPECT_EQ(marking_text("", "Rascal110", 65535), "Rasca-65535");
  EXPECT_EQ(marking_text("", "", 12), "player-12");
  EXPECT_EQ(marking_text("caf\xc3\xa9", "", 1), "caf??");
}

TEST(Appearance, DestroyedWhenNotAlive) {
  core::PlayerState s;
  EXPECT_EQ(appearance(s), kAppearancePowerPlantOn);
  s.flags = 0;
  EXPECT_EQ(appearance(s), kAppearanceDestroyed);
  EXPECT_EQ((appearance(s) >> 3U) & 3U, 3U);
}

TEST(Timestamp, RelativeUnitsPastTheHour) {
  EXPECT_EQ(dis_timestamp(0.0), 0U);
  EXPECT_EQ(dis_timestamp(1800.0), 0x80000000U);  // half an hour: 2^30 units, shifted
  EXPECT_EQ(dis_timestamp(3600.0 + 1800.0), 0x80000000U);
  EXPECT_EQ(dis_timestamp(1.0) & 1U, 0U);        // relative
  EXPECT_EQ(dis_timestamp(1.0) >> 1U, 596523U);  // floor(2^31 / 3600)
}

TEST(EntityStatePdu, CarriesThePlayersState) {
  core::PlayerState s;
  s.id = 42;
  s.side = core::Side::Red;
  s.time_s = 12.5;
  s.lat_rad = 39 * kDegToRad;
  s.lon_rad = -105 * kDegToRad;
  s.alt_m = 4300;
  s.vel_ned_mps = {20, 5, -1};
  s.phi_rad = 30 * kDegToRad;
  s.theta_rad = 2 * kDegToRad;
  s.psi_rad = 80 * kDegToRad;
  EntitySettings settings;
  settings.protocol_version = 6;
  settings.exercise_id = 3;
  settings.site_id = 11;
  settings.application_id = 22;
  settings.entity_type = {1, 2, 225, 50, 0, 0, 0};
  Kinematics k = kinematics_of(s);
  k.acceleration_mps2 = {0.5, 0, 0};
  const dis::EntityStatePdu p = entity_state_pdu(settings, s, k, "red42");
  EXPECT_EQ(p.header.protocol_version, 6);
  EXPECT_EQ(p.header.exercise_id, 3);
  EXPECT_EQ(p.header.timestamp, dis_timestamp(12.5));
  EXPECT_EQ(p.entity_id, (dis::EntityId{11, 22, 42}));
  EXPECT_EQ(p.force_id, 2);
  EXPECT_EQ(p.entity_type, settings.entity_type);
  EXPECT_EQ(dis::marking_text(p.marking), "red42");
  EXPECT_EQ(p.dead_reckoning.algorithm, 5);  // DRM_FVW
  EXPECT_EQ(p.dead_reckoning.linear_acceleration_mps2.x, 0.5);
  const Vec3 ecef = geo::geodetic_to_ecef({s.lat_rad, s.lon_rad, s.alt_m});
  EXPECT_EQ(p.location_ecef_m, ecef);
  const Vec3 v = dis::ecef_to_ned_velocity(p.linear_velocity_ecef_mps, s.lat_rad, s.lon_rad);
  EXPECT_NEAR(v.x, 20, 1e-9);
  EXPECT_NEAR(v.y, 5, 1e-9);
  EXPECT_NEAR(v.z, -1, 1e-9);
  const dis::NedAttitude a = dis::ned_attitude_from_dis(p.orientation, s.lat_rad, s.lon_rad);
  EXPECT_NEAR(a.roll_rad, s.phi_rad, 1e-9);
  EXPECT_NEAR(a.pitch_rad, s.theta_rad, 1e-9);
  EXPECT_NEAR(a.heading_rad, s.psi_rad, 1e-9);

  // The receiver's view differs from the sender's only by float32 rounding.
  const Kinematics r = as_received(p, s.time_s);
  EXPECT_EQ(r.location_m, k.location_m);
  EXPECT_NEAR(norm(r.velocity_mps - k.velocity_mps), 0, 1e-5);
  EXPECT_LT(orientation_error_rad(r.body_to_ecef, k.body_to_ecef), 1e-6);

  std::array<std::uint8_t, dis::kEntityStateSize> bytes{};
  ASSERT_EQ(dis::encode(p, bytes), dis::kEntityStateSize);
}

TEST(RemoveEntityPdu, FromTheApplicationToTheEntity) {
  EntitySettings settings;
  settings.site_id = 4;
  settings.application_id = 5;
  const dis::RemoveEntityPdu p = remove_entity_pdu(settings, 9, 77, 1.0);
  EXPECT_EQ(p.originating_id, (dis::EntityId{4, 5, 0}));
  EXPECT_EQ(p.receiving_id, (dis::EntityId{4, 5, 9}));
  EXPECT_EQ(p.request_id, 77U);
  EXPECT_EQ(p.header.protocol_version, 7);
}

}  // namespace
}  // namespace aerie::disnet
