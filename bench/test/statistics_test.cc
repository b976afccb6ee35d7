#include "bench/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rigidcal::bench {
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

}  // namespace
}  // namespace rigidcal::bench
