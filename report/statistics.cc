#include "report/statistics.h"

#include <algorithm>
#include <cmath>

namespace rigidcal::report {

SampleStats SampleStatsOf(const std::vector<double>& values) {
  SampleStats stats;
  double sum = 0, max = -std::numeric_limits<double>::infinity();
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    ++stats.count;
    sum += v;
    max = std::max(max, v);
  }
  if (stats.count == 0) return stats;
  stats.mean = sum / stats.count;
  double squares = 0;
  for (double v : values) {
    if (std::isfinite(v)) squares += (v - stats.mean) * (v - stats.mean);
  }
  stats.sd = stats.count > 1 ? std::sqrt(squares / (stats.count - 1)) : 0.0;
  stats.max = max;
  return stats;
}

ErrorStats StatsOf(const std::vector<double>& errors_m) {
  const SampleStats s = SampleStatsOf(errors_m);
  ErrorStats stats;
  stats.count = s.count;
  if (s.count == 0) return stats;
  stats.max_mm = s.max * 1e3;
  stats.mean_mm = s.mean * 1e3;
  stats.std_mm = s.sd * 1e3;
  return stats;
}

double StudentT975(int dof) {
  // t(0.975, dof) for dof = 1..30 (any statistics table, e.g. NIST/SEMATECH e-Handbook 1.3.6.7.2).
  static const double kTable[30] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060,
                                    2.2622,  2.2281, 2.2010, 2.1788, 2.1604, 2.1448, 2.1314, 2.1199,
                                    2.1098,  2.1009, 2.0930, 2.0860, 2.0796, 2.0739, 2.0687, 2.0639,
                                    2.0595,  2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (dof < 1) return std::numeric_limits<double>::quiet_NaN();
  if (dof <= 30) return kTable[dof - 1];
  // Cornish-Fisher expansion about the normal quantile z = 1.959964 (Abramowitz & Stegun 26.7.5).
  const double z = 1.959963984540054, n = dof;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

MeanInterval MeanInterval95(const std::vector<double>& values) {
  const SampleStats s = SampleStatsOf(values);
  MeanInterval interval;
  interval.count = s.count;
  interval.mean = s.mean;
  if (s.count >= 2) {
    const double half = StudentT975(s.count - 1) * s.sd / std::sqrt(static_cast<double>(s.count));
    interval.low = s.mean - half;
    interval.high = s.mean + half;
  }
  return interval;
}

}  // namespace rigidcal::report
