#include "calib/error_theory.h"

#include <gtest/gtest.h>

#include <cmath>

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

// The camera terms in closed form where the geometry makes them exact (their statistics against
// the sensor model are checked in sim/test/camera_error_test.cc, CameraErrorTheoryTest).
class CameraPlaneErrorTest : public ::testing::Test {
 protected:
  CameraIntrinsics camera_ = [] {
    CameraIntrinsics c;
    c.width = 1280;
    c.height = 720;
    c.fx = c.fy = 920;
    c.cx = 640;
    c.cy = 360;
    return c;
  }();
  // The board 0.37 m ahead, facing the camera squarely (z towards it).
  Eigen::Isometry3d X_CW_ = [] {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
    X.translation() = Eigen::Vector3d(0, 0, 0.37);
    return X;
  }();
};

TEST_F(CameraPlaneErrorTest, WithoutErrorsItIsZeroAndABiasMovesTheCentreByBiasTimesRange) {
  EXPECT_EQ(PredictedDepthPlaneCameraError(Board{}, camera_, X_CW_, 0.055, {}).rms_m, 0.0);
  CameraErrorLevels levels;
  levels.depth_scale_bias = -0.01;
  EXPECT_NEAR(PredictedDepthPlaneCameraError(Board{}, camera_, X_CW_, 0.055, levels).rms_m,
              0.01 * 0.37, 1e-12);
}

TEST_F(CameraPlaneErrorTest, OnTheAxisTheDriftAndThePrincipalPointAreRigidShifts) {
  // Square on: a depth offset d moves the whole plane by d (no tilt), and a principal point off
  // by dc moves the scene by z dc / f across the ray in each of two axes.
  CameraErrorLevels levels;
  levels.depth_drift_m = 0.3e-3;
  levels.principal_px = 3;
  const CameraPlaneErrorPrediction p =
      PredictedDepthPlaneCameraError(Board{}, camera_, X_CW_, 0.055, levels);
  EXPECT_NEAR(p.drift_m2, 0.3e-3 * 0.3e-3, 1e-14);
  EXPECT_NEAR(p.intrinsics_m2, 2 * std::pow(0.37 * 3 / 920, 2), 1e-3 * p.intrinsics_m2);
  // The extrinsic's translation moves it by the component along the normal alone.
  levels = {};
  levels.extrinsic_m = 0.5e-3;
  EXPECT_NEAR(PredictedDepthPlaneCameraError(Board{}, camera_, X_CW_, 0.055, levels).rms_m, 0.5e-3,
              1e-12);
}

TEST_F(CameraPlaneErrorTest, RejectsBadInput) {
  CameraErrorLevels levels;
  levels.depth_drift_m = -1;
  EXPECT_THROW(PredictedDepthPlaneCameraError(Board{}, camera_, X_CW_, 0.055, levels),
               std::invalid_argument);
  EXPECT_THROW(PredictedDepthPlaneCameraError(Board{}, camera_, X_CW_, 0, {}),
               std::invalid_argument);
  Eigen::Isometry3d behind = X_CW_;
  behind.translation().z() = -0.37;
  EXPECT_THROW(PredictedDepthPlaneCameraError(Board{}, camera_, behind, 0.055, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal
