#include "aerie/experiment/aggregate.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace aerie::experiment {

double t_quantile_975(std::size_t df) {
  static constexpr std::array<double, 30> kTable{
      12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
      2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
      2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (df == 0) return 0.0;
  if (df <= kTable.size()) return kTable[df - 1];
  const double z = 1.959963984540054;
  const double v = static_cast<double>(df);
  const double z3 = z * z * z;
  const double z5 = z3 * z * z;
  const double z7 = z5 * z * z;
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v * v) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v * v * v);
}

Aggregate aggregate(std::span<const double> values) {
  Aggregate a;
  double sum = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    if (a.n == 0) {
      a.min = a.max = v;
    } else {
      a.min = std::min(a.min, v);
      a.max = std::max(a.max, v);
    }
    sum += v;
    ++a.n;
  }
  if (a.n == 0) return a;
  a.mean = sum / static_cast<double>(a.n);
  a.ci95_low = a.ci95_high = a.mean;
  if (a.n < 2) return a;
  double ss = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) ss += (v - a.mean) * (v - a.mean);
  }
  a.sd = std::sqrt(ss / static_cast<double>(a.n - 1));
  const double half = t_quantile_975(a.n - 1) * a.sd / std::sqrt(static_cast<double>(a.n));
  a.ci95_low = a.mean - half;
  a.ci95_high = a.mean + half;
  return a;
}

}  // namespace aerie::experiment
