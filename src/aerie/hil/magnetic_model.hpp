#pragma once
// The World Magnetic Model: the main geomagnetic field as a degree-12 spherical-harmonic
// expansion with a linear secular variation (NOAA/BGS, "The US/UK World Magnetic Model for
// 2025-2030", technical report). Coefficients come in NOAA's .COF text form; WMM-2025 is
// embedded in the library (data/WMM2025.COF). Evaluation follows the report's equations:
// geodetic -> geocentric spherical coordinates, Schmidt semi-normalised associated Legendre
// functions, the field in the geocentric frame, rotated back to the geodetic north/east/down.

#include <string>
#include <string_view>
#include <vector>

#include "aerie/base/geodesy.hpp"
#include "aerie/base/vec3.hpp"

namespace aerie::hil {

// The field at a point, in nanotesla, geodetic north/east/down (X, Y, Z of the report).
struct MagneticField {
  Vec3 ned_nT;
  double horizontal_nT = 0.0;    // H
  double total_nT = 0.0;         // F
  double declination_rad = 0.0;  // D: east of true north positive
  double inclination_rad = 0.0;  // I: down positive
};

class MagneticModel final {
 public:
  // Parses a .COF text: a header line "epoch name date", then "n m g h g_dot h_dot" lines,
  // ended by a line of 9s or the end of text. Throws std::runtime_error naming `source` and
  // the line on anything else (a missing or repeated term, a degree outside 1..12, junk).
  static MagneticModel parse_cof(std::string_view text, std::string_view source);
  // WMM-2025, embedded at build time; parsed once.
  static const MagneticModel& wmm2025();

  // The field at `at` (geodetic, WGS84; altitude above the ellipsoid) on `decimal_year`
  // (e.g. 2026.5). Dates outside the model's five years are extrapolated linearly, as the
  // report's software does (with a warning there; callers check valid_for()).
  [[nodiscard]] MagneticField field(const geo::Geodetic& at, double decimal_year) const;

  double epoch() const { return epoch_; }
  const std::string& name() const { return name_; }
  int degree() const { return n_max_; }
  bool valid_for(double decimal_year) const {
    return decimal_year >= epoch_ && decimal_year <= epoch_ + 5.0;
  }

 private:
  static constexpr int kMaxDegree = 12;
  static constexpr int index(int n, int m) { return n * (n + 1) / 2 + m; }

  std::string name_;
  double epoch_ = 0.0;
  int n_max_ = 0;
  std::vector<double> g_, h_, g_dot_, h_dot_;  // nT, nT/year; index(n, m)
};

// The decimal year of a calendar date (1-based month and day) at a time of day in seconds,
// as the WMM software counts it: year + (day of year - 1 + seconds / 86400) / days in year.
double decimal_year(int year, int month, int day, double seconds_of_day = 0.0);

}  // namespace aerie::hil
