#include "bench/figures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rigidcal::bench {
namespace {

TEST(LambertCylindrical, LongitudeAndSineOfLatitude) {
  auto [longitude, s] = LambertCylindrical(1, 0, 0);
  EXPECT_NEAR(longitude, 0, 1e-12);
  EXPECT_NEAR(s, 0, 1e-12);
  std::tie(longitude, s) = LambertCylindrical(0, 2, 2);
  EXPECT_NEAR(longitude, 90, 1e-12);
  EXPECT_NEAR(s, std::sqrt(0.5), 1e-12);
  std::tie(longitude, s) = LambertCylindrical(-1, 0, -1e9);
  EXPECT_NEAR(longitude, 180, 1e-12);
  EXPECT_NEAR(s, -1, 1e-12);
}

}  // namespace
}  // namespace rigidcal::bench
