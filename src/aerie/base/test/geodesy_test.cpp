#include "aerie/base/geodesy.hpp"

#include <gtest/gtest.h>

#include "aerie/base/units.hpp"

namespace aerie::geo {
namespace {

TEST(Geodesy, RoundTripsGeodeticThroughEcef) {
  for (double lat_deg : {-89.0, -45.0, 0.0, 39.0084648, 60.0, 89.9}) {
    for (double alt_m : {-100.0, 0.0, 4267.2, 30000.0}) {
      const Geodetic g{units::deg_to_rad(lat_deg), units::deg_to_rad(-104.8887177), alt_m};
      const Geodetic back = ecef_to_geodetic(geodetic_to_ecef(g));
      EXPECT_NEAR(back.lat_rad, g.lat_rad, 1e-12) << lat_deg;
      EXPECT_NEAR(back.lon_rad, g.lon_rad, 1e-12);
      EXPECT_NEAR(back.alt_m, g.alt_m, 1e-6);
    }
  }
}

TEST(Geodesy, MatchesTheJsbsimReferencePosition) {
  // Reference ECEF of the Rascal runs (shared/reference/jsbsim-rascal/README.md), in feet.
  const Geodetic g{units::deg_to_rad(39.0084648), units::deg_to_rad(-104.8887177),
                   units::ft_to_m(13999.924606334385)};
  const Vec3 r = geodetic_to_ecef(g) / units::kFootToMeter;
  EXPECT_NEAR(r.x, -4186317.9904789925, 1e-3);
  EXPECT_NEAR(r.y, -15745816.741297077, 1e-3);
  EXPECT_NEAR(r.z, 13109360.871199146, 1e-3);
}

TEST(Geodesy, LocalFrameNorthOffsetMovesLatitudeOnly) {
  const LocalFrame frame({units::deg_to_rad(39.0), units::deg_to_rad(-105.0), 0.0});
  const Geodetic g = frame.to_geodetic({1852.0, 0.0, -1000.0});
  EXPECT_GT(g.lat_rad, units::deg_to_rad(39.0));
  EXPECT_NEAR(g.lon_rad, units::deg_to_rad(-105.0), 1e-12);
  EXPECT_NEAR(g.alt_m, 1000.0, 0.5);  // the tangent plane rises above the ellipsoid
  const Vec3 ned = frame.to_ned(g);
  EXPECT_NEAR(ned.x, 1852.0, 1e-6);
  EXPECT_NEAR(ned.y, 0.0, 1e-6);
  EXPECT_NEAR(ned.z, -1000.0, 1e-6);
}

}  // namespace
}  // namespace aerie::geo
