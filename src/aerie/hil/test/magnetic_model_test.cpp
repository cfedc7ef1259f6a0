#include "aerie/hil/magnetic_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "aerie/base/units.hpp"

namespace aerie::hil {
namespace {

struct TestValue {
  double year, alt_km, lat_deg, lon_deg, x, y, z, h, f, incl_deg, decl_deg;
};

std::vector<TestValue> load_noaa_values() {
  std::ifstream in(AERIE_SOURCE_DIR "/src/aerie/hil/test/data/wmm2025_test_values.csv");
  std::vector<TestValue> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    TestValue v{};
    s >> v.year >> v.alt_km >> v.lat_deg >> v.lon_deg >> v.x >> v.y >> v.z >> v.h >> v.f >>
        v.incl_deg >> v.decl_deg;
    if (s) rows.push_back(v);
  }
  return rows;
}

// NOAA's WMM-2025 test values: every row to 1 nT and 0.01 degree.
TEST(MagneticModel, MeetsEveryNoaaTestValue) {
  const auto rows = load_noaa_values();
  ASSERT_EQ(rows.size(), 100U);
  const MagneticModel& wmm = MagneticModel::wmm2025();
  for (const TestValue& v : rows) {
    SCOPED_TRACE(testing::Message()
                 << v.year << " " << v.alt_km << " km " << v.lat_deg << " " << v.lon_deg);
    const geo::Geodetic at{units::deg_to_rad(v.lat_deg), units::deg_to_rad(v.lon_deg),
                           v.alt_km * 1000.0};
    const MagneticField f = wmm.field(at, v.year);
    EXPECT_NEAR(f.ned_nT.x, v.x, 1.0);
    EXPECT_NEAR(f.ned_nT.y, v.y, 1.0);
    EXPECT_NEAR(f.ned_nT.z, v.z, 1.0);
    EXPECT_NEAR(f.horizontal_nT, v.h, 1.0);
    EXPECT_NEAR(f.total_nT, v.f, 1.0);
    EXPECT_NEAR(units::rad_to_deg(f.inclination_rad), v.incl_deg, 0.01);
    EXPECT_NEAR(units::rad_to_deg(f.declination_rad), v.decl_deg, 0.01);
  }
}

TEST(MagneticModel, EmbeddedModelIsWmm2025) {
  const MagneticModel& wmm = MagneticModel::wmm2025();
  EXPECT_EQ(wmm.name(), "WMM-2025");
  EXPECT_EQ(wmm.epoch(), 2025.0);
  EXPECT_EQ(wmm.degree(), 12);
  EXPECT_TRUE(wmm.valid_for(2026.5));
  EXPECT_FALSE(wmm.valid_for(2031.0));
}

// At the geographic poles the east component has a limit of its own; it must join the
// values a hair away, seen along the same meridian.
TEST(MagneticModel, PolesAreContinuous) {
  const MagneticModel& wmm = MagneticModel::wmm2025();
  for (const double lat : {90.0, -90.0}) {
    const double lon = units::deg_to_rad(30.0);
    const MagneticField at_pole = wmm.field({units::deg_to_rad(lat), lon, 0.0}, 2026.0);
    const double near = lat > 0 ? lat - 1e-6 : lat + 1e-6;
    const MagneticField close = wmm.field({units::deg_to_rad(near), lon, 0.0}, 2026.0);
    EXPECT_NEAR(at_pole.ned_nT.x, close.ned_nT.x, 0.1) << lat;
    EXPECT_NEAR(at_pole.ned_nT.y, close.ned_nT.y, 0.1) << lat;
    EXPECT_NEAR(at_pole.ned_nT.z, close.ned_nT.z, 0.1) << lat;
  }
}

// A pure axial dipole has a closed form: at the equator (where geodetic and geocentric
// agree) X = -g10 (a/r)^3, Y = Z = 0; at the north pole Z = -2 g10 (a/r)^3 on the polar radius.
TEST(MagneticModel, AxialDipoleHasItsClosedForm) {
  const MagneticModel dipole = MagneticModel::parse_cof(
      "2025.0 DIPOLE 01/01/2025\n 1 0 -30000.0 0.0 10.0 0.0\n 1 1 0 0 0 0\n", "dipole");
  const double ratio_eq = 6371200.0 / geo::kWgs84SemiMajor_m;
  const MagneticField eq = dipole.field({0.0, 1.0, 0.0}, 2025.0);
  EXPECT_NEAR(eq.ned_nT.x, 30000.0 * std::pow(ratio_eq, 3), 1e-6);
  EXPECT_NEAR(eq.ned_nT.y, 0.0, 1e-9);
  EXPECT_NEAR(eq.ned_nT.z, 0.0, 1e-6);
  // Secular variation: g10 = -30000 + 10 t.
  const MagneticField later = dipole.field({0.0, 1.0, 0.0}, 2027.0);
  EXPECT_NEAR(later.ned_nT.x, 29980.0 * std::pow(ratio_eq, 3), 1e-6);
  const double ratio_pole = 6371200.0 / geo::kWgs84SemiMinor_m;
  const MagneticField pole = dipole.field({units::kPi / 2.0, 0.0, 0.0}, 2025.0);
  EXPECT_NEAR(pole.ned_nT.z, 60000.0 * std::pow(ratio_pole, 3), 1e-6);
  EXPECT_NEAR(units::rad_to_deg(pole.inclination_rad), 90.0, 1e-9);
}

TEST(MagneticModel, RefusesBrokenCoefficientFiles) {
  const auto error_of = [](const char* text) {
    try {
      (void)MagneticModel::parse_cof(text, "bad.COF");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(""), "bad.COF:0: no header line");
  EXPECT_EQ(error_of("x WMM\n"), "bad.COF:1: expected a header 'epoch name [date]'");
  EXPECT_EQ(error_of("2025 W\n 1 0 1 2 3\n"),
            "bad.COF:2: expected 'n m g h g_dot h_dot', got ' 1 0 1 2 3'");
  EXPECT_EQ(error_of("2025 W\n 13 0 1 2 3 4\n"),
            "bad.COF:2: degree 13 order 0 outside 1 <= n <= 12, 0 <= m <= n");
  EXPECT_EQ(error_of("2025 W\n 1 2 1 2 3 4\n"),
            "bad.COF:2: degree 1 order 2 outside 1 <= n <= 12, 0 <= m <= n");
  EXPECT_EQ(error_of("2025 W\n 1 0 1 0 0 0\n 1 0 1 0 0 0\n"),
            "bad.COF:3: term n=1 m=0 given twice");
  EXPECT_EQ(error_of("2025 W\n 1 0 1 0 0 0\n"), "bad.COF:2: term n=1 m=1 missing");
  EXPECT_EQ(error_of("2025 W\n 1 0 nan 0 0 0\n 1 1 0 0 0 0\n"),
            "bad.COF:2: expected 'n m g h g_dot h_dot', got ' 1 0 nan 0 0 0'");
  EXPECT_EQ(error_of("2025 W\n999999999999999999\n"), "bad.COF:2: no coefficients");
}

TEST(MagneticModel, DecimalYearCountsDaysAsTheWmmSoftwareDoes) {
  EXPECT_DOUBLE_EQ(decimal_year(2026, 1, 1), 2026.0);
  EXPECT_DOUBLE_EQ(decimal_year(2026, 7, 2, 43200.0), 2026.0 + 182.5 / 365.0);
  EXPECT_DOUBLE_EQ(decimal_year(2028, 3, 1), 2028.0 + 60.0 / 366.0);  // a leap year
}

}  // namespace
}  // namespace aerie::hil
