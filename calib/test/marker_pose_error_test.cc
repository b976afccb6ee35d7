#include "calib/marker_pose_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "calib/test/testing.h"
#include "calib/units.h"

// The first-order error of the one-image marker pose. Its agreement with the real estimator
// (IPPE and Levenberg-Marquardt, vision/aruco_detection.h) under Monte Carlo corner noise is
// checked in vision/test/aruco_detection_test.cc; here, what follows from the theory alone.
namespace rigidcal {
namespace {

// A face-on marker on the optical axis at `z_m` (M's z towards the camera).
Eigen::Isometry3d FaceOn(double z_m) {
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
  X_CM.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_CM.translation() = Eigen::Vector3d(0, 0, z_m);
  return X_CM;
}

// Face-on, the range is decoupled from the other five parameters (the corners' symmetry cancels
// every cross term of J^T J with it): its information is sum_k (f r_k / Z^2)^2 = 2 f^2 s^2 / Z^4
// for the four corners at r_k = s / sqrt(2), so sigma_Z = sigma Z^2 / (sqrt(2) f s) (0.066 mm at
// 120 mm for the 15 mm marker, 0.1 px). The centre's error holds it and the lateral errors the
// weakly determined tilt drags along, which are far larger: the tilt's lever arm is what limits
// a monocular camera, so the dots' error exceeds the centre's.
TEST(MarkerPoseErrorTest, FaceOnTheRangeIsTheApparentSizesAndTheTiltDominates) {
  const RectifiedStereo scope = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  constexpr double z_m = 0.12, sigma_px = 0.1;
  const MarkerPosePrediction p =
      PredictMonocularMarkerError(FaceOn(z_m), scope.left, board, sigma_px);
  const double sigma_z =
      sigma_px * z_m * z_m / (std::sqrt(2.0) * scope.left.fx * board.marker_size_m);
  EXPECT_GT(p.centre_m, sigma_z);
  EXPECT_GT(p.dots_m, p.centre_m);
  // The dots at R = 35 mm carry the tilt: at least R times a component of it.
  EXPECT_GT(p.dots_m, board.dot_radius_m * p.rotation_rad / std::sqrt(3.0));
}

TEST(MarkerPoseErrorTest, LinearInTheCornerError) {
  const RectifiedStereo scope = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  const Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
  const MarkerPosePrediction one = PredictMonocularMarkerError(X_CM, scope.left, board, 0.1);
  const MarkerPosePrediction two = PredictMonocularMarkerError(X_CM, scope.left, board, 0.2);
  EXPECT_NEAR(two.centre_m, 2 * one.centre_m, 1e-9 * one.centre_m);
  EXPECT_NEAR(two.rotation_rad, 2 * one.rotation_rad, 1e-9 * one.rotation_rad);
  EXPECT_NEAR(two.dots_m, 2 * one.dots_m, 1e-9 * one.dots_m);
  const MarkerPosePrediction none = PredictMonocularMarkerError(X_CM, scope.left, board, 0);
  EXPECT_EQ(none.dots_m, 0);
}

// Farther away the same corner error is a larger error: the range's grows as Z^2, the tilt's
// too (the perspective that fixes it shrinks as 1 / Z^2 of the square's apparent size).
TEST(MarkerPoseErrorTest, GrowsWithTheDistance) {
  const RectifiedStereo scope = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  const MarkerPosePrediction near =
      PredictMonocularMarkerError(FaceOn(0.1), scope.left, board, 0.1);
  const MarkerPosePrediction far = PredictMonocularMarkerError(FaceOn(0.2), scope.left, board, 0.1);
  EXPECT_GT(far.centre_m, 2 * near.centre_m);
  EXPECT_GT(far.rotation_rad, 2 * near.rotation_rad);
  EXPECT_GT(far.dots_m, 2 * near.dots_m);
}

TEST(MarkerPoseErrorTest, RefusesWhatDoesNotDetermineAPose) {
  const RectifiedStereo scope = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  // 1 km away, the 15 mm square's tilt is not determined (its information 1e-14 of the shift's).
  EXPECT_THROW(PredictMonocularMarkerError(FaceOn(1000), scope.left, board, 0.1),
               std::invalid_argument);
  EXPECT_THROW(PredictMonocularMarkerError(FaceOn(-0.12), scope.left, board, 0.1),
               std::invalid_argument);
  EXPECT_THROW(PredictMonocularMarkerError(FaceOn(0.12), scope.left, board, -0.1),
               std::invalid_argument);
  EXPECT_THROW(PredictMonocularMarkerError(FaceOn(0.12), CameraIntrinsics{}, board, 0.1),
               std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal
