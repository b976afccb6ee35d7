#include "bench/statistics.h"

#include <algorithm>
#include <cmath>

namespace rigidcal::bench {

ErrorStats StatsOf(const std::vector<double>& errors_m) {
  ErrorStats stats;
  double sum = 0, max = -std::numeric_limits<double>::infinity();
  std::vector<double> finite;
  for (double e : errors_m) {
    if (!std::isfinite(e)) continue;
    finite.push_back(e);
    sum += e;
    max = std::max(max, e);
  }
  stats.count = static_cast<int>(finite.size());
  if (finite.empty()) return stats;
  const double mean = sum / static_cast<double>(finite.size());
  double squares = 0;
  for (double e : finite) squares += (e - mean) * (e - mean);
  const double variance =
      finite.size() > 1 ? squares / static_cast<double>(finite.size() - 1) : 0.0;
  stats.max_mm = max * 1e3;
  stats.mean_mm = mean * 1e3;
  stats.std_mm = std::sqrt(variance) * 1e3;
  return stats;
}

}  // namespace rigidcal::bench
