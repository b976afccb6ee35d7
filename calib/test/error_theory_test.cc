#include "calib/error_theory.h"

#include <gtest/gtest.h>

namespace rigidcal {
namespace {

TEST(ErrorTheoryTest, MatchesTheWorkedCheckOfFactsMd) {
  // facts.md: a 3 x 3 planar grid 40 mm apart, FLE 1 mm: TRE / FLE = 0.333 at the centroid and
  // 0.898 at 100 mm above the plane (Fitzpatrick et al. quote 3 digits).
  Eigen::Matrix3Xd grid(3, 9);
  for (int i = 0; i < 9; ++i) grid.col(i) << 0.04 * (i % 3 - 1), 0.04 * (i / 3 - 1), 0.0;
  EXPECT_NEAR(PredictedTreRms(grid, 1e-3, {0, 0, 0}) / 1e-3, 0.333, 0.0005);
  EXPECT_NEAR(PredictedTreRms(grid, 1e-3, {0, 0, 0.1}) / 1e-3, 0.898, 0.0005);
}

TEST(ErrorTheoryTest, FreFollowsOneMinusTwoOverN) {
  EXPECT_NEAR(PredictedFreRms(8, 1.0), std::sqrt(0.75), 1e-15);
  EXPECT_THROW(PredictedFreRms(2, 1.0), std::invalid_argument);
}

TEST(ErrorTheoryTest, DotOneEqualsFitzpatrickAtTheOriginAndExceedsItInThePlane) {
  const Board board;
  const double fle = 1e-3;
  EXPECT_NEAR(PredictedTreRmsDotOne(board, fle, {0, 0, 0}),
              PredictedTreRms(board.DotsInBoard(), fle, {0, 0, 0}), 1e-15);
  EXPECT_GT(PredictedTreRmsDotOne(board, fle, {0.05, 0, 0}),
            1.2 * PredictedTreRms(board.DotsInBoard(), fle, {0.05, 0, 0}));
}

TEST(ErrorTheoryTest, RejectsBadInput) {
  EXPECT_THROW(PredictedTreRms(Eigen::Matrix3Xd::Zero(3, 2), 1e-3, {0, 0, 0}),
               std::invalid_argument);
  Eigen::Matrix3Xd line(3, 4);
  line << 0, 1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0;
  EXPECT_THROW(PredictedTreRms(line, 1e-3, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(PredictedTreRms(Board{}.DotsInBoard(), -1, {0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal
