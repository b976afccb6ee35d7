#pragma once
// Summary statistics of a benchmark's errors, as the published tables give them: max, mean and the
// sample standard deviation, in millimetres (the report's unit; the errors are computed in metres
// and converted once, here).

#include <limits>
#include <vector>

namespace rigidcal::report {

struct ErrorStats {
  int count = 0;  ///< Errors summarised (finite ones only).
  double max_mm = std::numeric_limits<double>::quiet_NaN();
  double mean_mm = std::numeric_limits<double>::quiet_NaN();
  /// Sample standard deviation (n - 1 in the denominator); 0 for a single error.
  double std_mm = std::numeric_limits<double>::quiet_NaN();
};

/// Count, mean, sample standard deviation (n - 1; 0 for one value) and max of the finite values,
/// in their own unit (non-finite ones are skipped; NaN when there is none).
struct SampleStats {
  int count = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};
SampleStats SampleStatsOf(const std::vector<double>& values);

/// The 95 % two-sided quantile of Student's t distribution with `dof` >= 1 degrees of freedom
/// (exact table to 30, the Cornish-Fisher expansion beyond: within 1e-4 of the exact value).
double StudentT975(int dof);

/// The mean of the finite `values` and its 95 % confidence interval, mean +- t(0.975, n - 1) s /
/// sqrt(n) (the interval of a mean over independent seeds); NaN bounds for fewer than 2 values.
struct MeanInterval {
  int count = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
};
MeanInterval MeanInterval95(const std::vector<double>& values);

/// The statistics of `errors_m` (metres; non-finite entries are skipped). All NaN, count 0, when
/// there is none.
ErrorStats StatsOf(const std::vector<double>& errors_m);

}  // namespace rigidcal::report
