#include "calib/board.h"

#include <gtest/gtest.h>

#include <numbers>

#include "calib/test/testing.h"

namespace rigidcal {
namespace {

TEST(BoardTest, DefaultIsEightDotsOnA50mmCircle) {
  const Board board;
  EXPECT_EQ(board.WhyInvalid(), "");
  ASSERT_EQ(board.dot_count(), 8);
  const Eigen::Matrix3Xd p_WD = board.DotsInBoard();
  EXPECT_TRUE(testing::CompareMatrices(p_WD.col(0), Eigen::Vector3d(0.05, 0, 0), 1e-15));
  EXPECT_TRUE(testing::CompareMatrices(p_WD.col(2), Eigen::Vector3d(0, 0.05, 0), 1e-15));
  EXPECT_TRUE(testing::CompareMatrices(p_WD.rowwise().mean(), Eigen::Vector3d::Zero(), 1e-15));
}

TEST(BoardTest, RejectsBoardsTheMethodCannotUse) {
  Board board;
  board.dot_angles_rad = {0, 1};
  EXPECT_NE(board.WhyInvalid().find("at least 3"), std::string::npos);
  board.dot_angles_rad = {0, 0.5, 1.0};  // not symmetric about the centre
  EXPECT_NE(board.WhyInvalid().find("symmetric"), std::string::npos);
  board = Board{};
  board.dot_radius_m = -0.05;
  EXPECT_NE(board.WhyInvalid().find("dot_radius_m"), std::string::npos);
}

TEST(BoardTest, AcceptsAnglesWrittenToSixDecimals) {
  Board board;
  board.dot_angles_rad = {0, 0.785398, 1.570796, 2.356194, 3.141593, 3.926991, 4.712389, 5.497787};
  EXPECT_EQ(board.WhyInvalid(), "");
  board.dot_angles_rad = {0, 2 * std::numbers::pi / 3, 4 * std::numbers::pi / 3};
  EXPECT_EQ(board.WhyInvalid(), "");
}

}  // namespace
}  // namespace rigidcal
