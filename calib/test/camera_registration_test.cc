#include "calib/camera_registration.h"

#include <gtest/gtest.h>

#include "calib/test/testing.h"
#include "calib/transform.h"

namespace rigidcal {
namespace {

TEST(CameraRegistrationTest, BoardFrameInCameraIsTheMarkerPoseOnAWellMadeBoard) {
  std::mt19937 rng(2);
  const Board board;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d X_CM = testing::RandomTransform(rng, 0.4);
    const BoardFrameEstimate estimate = EstimateBoardFrameInCamera(X_CM, board);
    ASSERT_TRUE(estimate.summary.usable) << estimate.summary.reason;
    EXPECT_TRUE(testing::CompareTransforms(estimate.X_FW, X_CM, 1e-12, 1e-12));
  }
}

TEST(CameraRegistrationTest, GeneratedPointsAreTheLayoutSeenFromTheCamera) {
  const Board board;
  const Eigen::Isometry3d X_CM = MakeTransform(
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix(), {0, 0, 0.4});
  const BoardPoints points = BoardPointsInCamera(X_CM, board);
  EXPECT_TRUE(
      testing::CompareMatrices(points.p_FD.col(0), X_CM * Eigen::Vector3d(0.05, 0, 0), 1e-15));
  EXPECT_TRUE(testing::CompareMatrices(points.p_FAbove, X_CM * Eigen::Vector3d(0, 0, 0.03), 1e-15));
}

TEST(CameraRegistrationTest, HandEyeFromBoardRecoversTheCameraOnTheEcm) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d X_BkW = testing::RandomTransform(rng, 0.3);
    const Eigen::Isometry3d X_BkK = testing::RandomTransform(rng, 0.3);
    const Eigen::Isometry3d X_KC = testing::RandomTransform(rng, 0.1);
    // The camera sees the board at X_CW = inverse(X_BkK X_KC) X_BkW.
    const Eigen::Isometry3d X_CW = (X_BkK * X_KC).inverse() * X_BkW;
    EXPECT_TRUE(testing::CompareTransforms(HandEyeFromBoard(X_BkW, X_BkK, X_CW), X_KC, 1e-9, 1e-9));
  }
}

TEST(CameraRegistrationTest, AdapterTipIsTheOffsetInTheTipFrame) {
  const Eigen::Isometry3d X_BkK = MakeTransform(
      Eigen::AngleAxisd(0.5 * 3.14159265358979, Eigen::Vector3d::UnitY()).toRotationMatrix(),
      {0.1, 0.2, 0.3});
  const Eigen::Isometry3d X_KA = MakeTransform(Eigen::Matrix3d::Identity(), {0, 0, 0.012});
  EXPECT_TRUE(testing::CompareMatrices(AdapterTipInBase(X_BkK, X_KA),
                                       Eigen::Vector3d(0.112, 0.2, 0.3), 1e-12));
}

}  // namespace
}  // namespace rigidcal
