#include "aerie/hil/magnetic_model.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "aerie/base/units.hpp"

namespace aerie::hil {

// Generated at build time from data/WMM2025.COF (cmake/embed_cof.cmake).
extern const char* const kWmm2025Cof;

namespace {

constexpr double kReferenceRadius_m = 6371200.0;  // the model's geomagnetic reference radius

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

template <typename T>
bool parse_number(std::string_view word, T& out) {
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, out);
  return ec == std::errc() && ptr == end && (!std::is_floating_point_v<T> || std::isfinite(out));
}

[[noreturn]] void fail(std::string_view source, int line, const std::string& what) {
  throw std::runtime_error(std::string(source) + ":" + std::to_string(line) + ": " + what);
}

bool is_leap(int year) {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

}  // namespace

MagneticModel MagneticModel::parse_cof(std::string_view text, std::string_view source) {
  MagneticModel model;
  constexpr int kTerms = index(kMaxDegree, kMaxDegree) + 1;
  model.g_.assign(kTerms, 0.0);
  model.h_.assign(kTerms, 0.0);
  model.g_dot_.assign(kTerms, 0.0);
  model.h_dot_.assign(kTerms, 0.0);
  std::vector<bool> seen(kTerms, false);
  int line_no = 0;
  bool header = false;
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    const std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view() : text.substr(eol + 1);
    ++line_no;
    const auto words = split_words(line);
    if (words.empty()) continue;
    if (!header) {
      if (words.size() < 2 || !parse_number(words[0], model.epoch_))
        fail(source, line_no, "expected a header 'epoch name [date]'");
      model.name_ = std::string(words[1]);
      header = true;
      continue;
    }
    if (words[0].find_first_not_of('9') == std::string_view::npos && words[0].size() > 6) break;
    int n = 0;
    int m = 0;
    std::array<double, 4> c{};
    if (words.size() != 6 || !parse_number(words[0], n) || !parse_number(words[1], m) ||
        !parse_number(words[2], c[0]) || !parse_number(words[3], c[1]) ||
        !parse_number(words[4], c[2]) || !parse_number(words[5], c[3]))
      fail(source, line_no, "expected 'n m g h g_dot h_dot', got '" + std::string(line) + "'");
    if (n < 1 || n > kMaxDegree || m < 0 || m > n)
      fail(source, line_no,
           "degree " + std::to_string(n) + " order " + std::to_string(m) +
               " outside 1 <= n <= 12, 0 <= m <= n");
    const int i = index(n, m);
    if (seen[i])
      fail(source, line_no,
           "term n=" + std::to_string(n) + " m=" + std::to_string(m) + " given twice");
    seen[i] = true;
    model.g_[i] = c[0];
    model.h_[i] = c[1];
    model.g_dot_[i] = c[2];
    model.h_dot_[i] = c[3];
    model.n_max_ = std::max(model.n_max_, n);
  }
  if (!header) fail(source, line_no, "no header line");
  for (int n = 1; n <= model.n_max_; ++n)
    for (int m = 0; m <= n; ++m)
      if (!seen[index(n, m)])
        fail(source, line_no,
             "term n=" + std::to_string(n) + " m=" + std::to_string(m) + " missing");
  if (model.n_max_ == 0) fail(source, line_no, "no coefficients");
  return model;
}

const MagneticModel& MagneticModel::wmm2025() {
  static const MagneticModel model = parse_cof(kWmm2025Cof, "WMM2025.COF");
  return model;
}

MagneticField MagneticModel::field(const geo::Geodetic& at, double decimal_year) const {
  // Geodetic -> geocentric spherical (radius, geocentric latitude) through the meridian plane.
  const double sin_lat = std::sin(at.lat_rad);
  const double cos_lat = std::cos(at.lat_rad);
  const double rc = geo::kWgs84SemiMajor_m / std::sqrt(1.0 - geo::kWgs84Ecc2 * sin_lat * sin_lat);
  const double p = (rc + at.alt_m) * cos_lat;
  const double z = (rc * (1.0 - geo::kWgs84Ecc2) + at.alt_m) * sin_lat;
  const double r = std::hypot(p, z);
  const double lat_c = std::asin(z / r);

  // Schmidt semi-normalised P_n^m(cos colatitude) and its derivative by colatitude theta.
  // cos theta = sin(lat_c), sin theta = cos(lat_c).
  const double ct = std::sin(lat_c);
  const double st = std::cos(lat_c);
  constexpr int kTerms = index(kMaxDegree, kMaxDegree) + 1;
  std::array<double, kTerms> pnm{};
  std::array<double, kTerms> dpnm{};
  pnm[0] = 1.0;
  dpnm[0] = 0.0;
  for (int n = 1; n <= n_max_; ++n) {
    // The sectoral term from the previous one; the factor normalises (Schmidt).
    const double k = n == 1 ? 1.0 : std::sqrt((2.0 * n - 1.0) / (2.0 * n));
    const int prev = index(n - 1, n - 1);
    pnm[index(n, n)] = k * st * pnm[prev];
    dpnm[index(n, n)] = k * (ct * pnm[prev] + st * dpnm[prev]);
    for (int m = 0; m < n; ++m) {
      const double a = (2.0 * n - 1.0) / std::sqrt(double(n * n - m * m));
      const double b = n - 1 > m ? std::sqrt(double((n - 1) * (n - 1) - m * m)) /
                                       std::sqrt(double(n * n - m * m))
                                 : 0.0;
      const int i1 = index(n - 1, m);
      const double p2 = n - 1 > m ? pnm[index(n - 2, m)] : 0.0;
      const double dp2 = n - 1 > m ? dpnm[index(n - 2, m)] : 0.0;
      pnm[index(n, m)] = a * ct * pnm[i1] - b * p2;
      dpnm[index(n, m)] = a * (ct * dpnm[i1] - st * pnm[i1]) - b * dp2;
    }
  }

  // Sum the expansion: north (X'), east (Y'), down (Z') in the geocentric frame.
  const double dt = decimal_year - epoch_;
  const double ratio = kReferenceRadius_m / r;
  const bool at_pole = st < 1e-10;
  double x = 0.0;
  double y = 0.0;
  double zd = 0.0;
  double ratio_n = ratio * ratio;  // (a/r)^(n+2) for n = 0
  for (int n = 1; n <= n_max_; ++n) {
    ratio_n *= ratio;
    for (int m = 0; m <= n; ++m) {
      const int i = index(n, m);
      const double g = g_[i] + dt * g_dot_[i];
      const double h = h_[i] + dt * h_dot_[i];
      const double cm = std::cos(m * at.lon_rad);
      const double sm = std::sin(m * at.lon_rad);
      x += ratio_n * (g * cm + h * sm) * dpnm[i];
      zd -= ratio_n * (n + 1) * (g * cm + h * sm) * pnm[i];
      if (m == 0) continue;
      if (!at_pole) {
        y += ratio_n * m * (g * sm - h * cm) * pnm[i] / st;
      } else if (m == 1) {
        // P_n^1 / sin(theta) tends to sqrt(n (n + 1) / 2), times (-1)^(n+1) at the south pole;
        // the higher orders vanish there.
        const double sign = ct > 0.0 || n % 2 == 1 ? 1.0 : -1.0;
        y += ratio_n * (g * sm - h * cm) * sign * std::sqrt(n * (n + 1) / 2.0);
      }
    }
  }

  // Geocentric -> geodetic: rotate about east by the difference of the latitudes.
  const double psi = lat_c - at.lat_rad;
  MagneticField f;
  f.ned_nT = {x * std::cos(psi) - zd * std::sin(psi), y, x * std::sin(psi) + zd * std::cos(psi)};
  f.horizontal_nT = std::hypot(f.ned_nT.x, f.ned_nT.y);
  f.total_nT = std::hypot(f.horizontal_nT, f.ned_nT.z);
  f.declination_rad = std::atan2(f.ned_nT.y, f.ned_nT.x);
  f.inclination_rad = std::atan2(f.ned_nT.z, f.horizontal_nT);
  return f;
}

double decimal_year(int year, int month, int day, double seconds_of_day) {
  static constexpr std::array<int, 12> kDaysBefore = {0,   31,  59,  90,  120, 151,
                                                      181, 212, 243, 273, 304, 334};
  const int m = std::clamp(month, 1, 12) - 1;
  const int day_of_year = kDaysBefore[m] + day + (m >= 2 && is_leap(year) ? 1 : 0);
  const double days_in_year = is_leap(year) ? 366.0 : 365.0;
  return year + (day_of_year - 1 + seconds_of_day / 86400.0) / days_in_year;
}

}  // namespace aerie::hil
