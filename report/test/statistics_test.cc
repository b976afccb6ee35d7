#include "report/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace rigidcal::report {
namespace {

TEST(StatsOf, MaxMeanAndSampleStdInMillimetres) {
  const ErrorStats s = StatsOf({0.001, 0.002, 0.003});
  EXPECT_EQ(s.count, 3);
  EXPECT_NEAR(s.max_mm, 3.0, 1e-12);
  EXPECT_NEAR(s.mean_mm, 2.0, 1e-12);
  EXPECT_NEAR(s.std_mm, 1.0, 1e-12);  // sqrt(((1)^2 + 0 + 1^2) / (3 - 1))
}

TEST(StatsOf, SkipsNonFiniteAndIsNanWhenEmpty) {
  const ErrorStats s = StatsOf({NAN, 0.004});
  EXPECT_EQ(s.count, 1);
  EXPECT_NEAR(s.mean_mm, 4.0, 1e-12);
  EXPECT_EQ(s.std_mm, 0.0);
  const ErrorStats none = StatsOf({NAN});
  EXPECT_EQ(none.count, 0);
  EXPECT_TRUE(std::isnan(none.mean_mm));
}

TEST(SampleStatsOf, UnitFreeCountMeanSampleSdAndMaxOfTheFiniteValues) {
  const SampleStats s = SampleStatsOf({1, NAN, 2, 3, INFINITY});
  EXPECT_EQ(s.count, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2);
  EXPECT_DOUBLE_EQ(s.sd, 1);  // sqrt(((1-2)^2 + 0 + (3-2)^2) / (3 - 1))
  EXPECT_DOUBLE_EQ(s.max, 3);
  EXPECT_EQ(SampleStatsOf({5}).sd, 0);
  EXPECT_TRUE(std::isnan(SampleStatsOf({}).mean));
}

TEST(StudentT975, TableAndExpansionMeetAtThirty) {
  EXPECT_NEAR(StudentT975(1), 12.7062, 1e-4);
  EXPECT_NEAR(StudentT975(19), 2.0930, 1e-4);  // 20 seeds
  // Exact values beyond the table (R: qt(0.975, df)): 2.0395 (31), 2.0086 (50), 1.9840 (100).
  EXPECT_NEAR(StudentT975(31), 2.0395, 1e-4);
  EXPECT_NEAR(StudentT975(50), 2.0086, 1e-4);
  EXPECT_NEAR(StudentT975(100), 1.9840, 1e-4);
  EXPECT_TRUE(std::isnan(StudentT975(0)));
}

TEST(MeanInterval95, CoversTheMeanAsOftenAsItSays) {
  // 2000 samples of 20 normal values: the interval holds the true mean in 95 % of them, within
  // the binomial spread (sd sqrt(0.95 * 0.05 / 2000) = 0.49 %; 3 sd allowed).
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(1.5, 0.4);
  int covered = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> values(20);
    for (double& v : values) v = normal(rng);
    const MeanInterval interval = MeanInterval95(values);
    covered += interval.low <= 1.5 && 1.5 <= interval.high;
  }
  EXPECT_NEAR(covered / 2000.0, 0.95, 3 * 0.0049);
  const MeanInterval one = MeanInterval95({2.0, NAN});
  EXPECT_EQ(one.count, 1);
  EXPECT_EQ(one.mean, 2.0);
  EXPECT_TRUE(std::isnan(one.low));
}

}  // namespace
}  // namespace rigidcal::report
