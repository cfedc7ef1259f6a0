#pragma once
// Aggregates of one metric over the seeds of one grid point: mean, sample standard deviation,
// min, max and the 95 % confidence interval of the mean, mean +- t(0.975, n-1) * sd / sqrt(n)
// (Student's t: the runs of a point are a small sample). Values that are not finite (a metric
// with no value in that run, such as the time to converge of a swarm that never did) are left
// out, and `n` says how many counted.

#include <cstddef>
#include <span>

namespace aerie::experiment {

struct Aggregate {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;  // 0 for n < 2
  double min = 0.0;
  double max = 0.0;
  double ci95_low = 0.0;  // = mean for n < 2: no interval from one run
  double ci95_high = 0.0;
};

Aggregate aggregate(std::span<const double> values);

// The 0.975 quantile of Student's t with `df` degrees of freedom (df >= 1): tabulated to 30,
// a Cornish-Fisher expansion beyond (error below 1e-4).
double t_quantile_975(std::size_t df);

}  // namespace aerie::experiment
