#include "bench/statistics.h"

#include <algorithm>
#include <cmath>

namespace rigidcal::bench {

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

}  // namespace rigidcal::bench
