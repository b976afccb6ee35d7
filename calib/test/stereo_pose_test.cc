#include "calib/stereo_pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "calib/test/testing.h"
#include "calib/units.h"

namespace rigidcal {
namespace {

StereoCorners CornersOf(const Eigen::Matrix<double, 16, 1>& u) {
  StereoCorners corners;
  for (int k = 0; k < 4; ++k) {
    corners.left_px[k] = u.segment<2>(2 * k);
    corners.right_px[k] = u.segment<2>(8 + 2 * k);
  }
  return corners;
}

StereoCorners Exact(const Eigen::Isometry3d& X_CM, const RectifiedStereo& stereo,
                    const Board& board) {
  return CornersOf(ProjectMarkerCornersStereo(X_CM, stereo, board.marker_size_m));
}

// The pose turned by `angle_rad` about a fixed skew axis and shifted by `shift_m` along another.
Eigen::Isometry3d Off(const Eigen::Isometry3d& X_CM, double angle_rad, double shift_m) {
  Eigen::Isometry3d out = X_CM;
  out.linear() =
      Eigen::AngleAxisd(angle_rad, Eigen::Vector3d(1, 2, 0.5).normalized()) * X_CM.linear();
  out.translation() += shift_m * Eigen::Vector3d(-1, 0.5, 2).normalized();
  return out;
}

// The projection is the rectified pair's (calib/stereo_marker.h): triangulating each corner's two
// projections gives the corner back, to round-off at 0.12 m.
TEST(StereoPoseTest, ProjectionIsTheRectifiedPairs) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  const Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
  const StereoCorners corners = Exact(X_CM, stereo, board);
  const Eigen::Matrix<double, 3, 4> p_CQ = X_CM * MarkerCornersInMarker(board.marker_size_m);
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(testing::CompareMatrices(
        TriangulateRectified(stereo, corners.left_px[k], corners.right_px[k]), p_CQ.col(k), 1e-15));
  }
  Eigen::Isometry3d behind = X_CM;
  behind.translation().z() = -0.12;
  EXPECT_THROW(ProjectMarkerCornersStereo(behind, stereo, board.marker_size_m),
               std::invalid_argument);
}

// Exact corners give the exact pose, from starts 10 degrees and 10 mm off (farther than either
// one-eye or triangulated start is on real corners): 1e-10 rad and 1e-11 m are round-off's
// (residuals of 1e-12 px at 1000 px per 0.1 m).
TEST(StereoPoseTest, ExactCornersRecoverThePose) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  const Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
  const StereoCorners corners = Exact(X_CM, stereo, board);
  for (const Eigen::Isometry3d& start :
       {X_CM, Off(X_CM, 10 * kRadPerDeg, 0.01), Off(X_CM, -10 * kRadPerDeg, -0.01)}) {
    const StereoPoseFit fit = FitMarkerPoseToStereoCorners(corners, stereo, board, {start});
    ASSERT_TRUE(fit.usable) << fit.reason;
    EXPECT_TRUE(testing::CompareTransforms(fit.X_CM, X_CM, 1e-10, 1e-11));
    EXPECT_LT(fit.reprojection_rms_px, 1e-9);
    EXPECT_LT(fit.iterations, 20);
  }
  // Of two starts, the one that converges to the least residual wins: here a start behind the
  // camera cannot be evaluated at all.
  Eigen::Isometry3d behind = X_CM;
  behind.translation().z() = -0.12;
  const StereoPoseFit fit = FitMarkerPoseToStereoCorners(corners, stereo, board, {behind, X_CM});
  ASSERT_TRUE(fit.usable) << fit.reason;
  EXPECT_EQ(fit.start, 1);
}

// With a baseline of a micrometre the right eye sees what the left does: the joint fit's
// information is twice one eye's, so every predicted error is the one-image pose's
// (calib/marker_pose_error.h, its Jacobian by central differences) over sqrt(2). This checks the
// closed-form Jacobian against the other; 1e-4 relative is the right eye's 1e-6 m / 0.12 m
// difference of view and the differences' truncation.
TEST(StereoPoseTest, AZeroBaselineIsTwoLooksThroughOneEye) {
  RectifiedStereo stereo = testing::XiScope();
  stereo.baseline_m = 1e-6;
  stereo.right_cx_px = stereo.left.cx;
  const Board board = testing::EndoscopeBoard();
  const Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
  const MarkerPosePrediction joint = PredictStereoPoseError(X_CM, stereo, board, 0.1);
  const MarkerPosePrediction one = PredictMonocularMarkerError(X_CM, stereo.left, board, 0.1);
  EXPECT_NEAR(joint.centre_m * std::sqrt(2.0) / one.centre_m, 1, 1e-4);
  EXPECT_NEAR(joint.rotation_rad * std::sqrt(2.0) / one.rotation_rad, 1, 1e-4);
  EXPECT_NEAR(joint.dots_m * std::sqrt(2.0) / one.dots_m, 1, 1e-4);
}

// The first-order prediction against a seeded Monte Carlo of the fit under Gaussian corner noise,
// 0.1 px on each of the 16 coordinates (facts.md: sub-pixel corners at 0.05-0.1 px), 4000 trials,
// each started from that trial's triangulated pose (calib/stereo_marker.h), as the camera method
// does. The RMS of a 3-D error over 4000 trials has a relative spread of at most
// 1 / sqrt(2 * 4000) = 1.1 % (one dominant component) and the fit's curvature at 0.1 px adds
// about 1 %: 5 % is a bound that a wrong Jacobian (an eye dropped, a sign of the baseline) far
// exceeds.
TEST(StereoPoseTest, PredictedErrorMatchesMonteCarlo) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  const Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
  const StereoCorners exact = Exact(X_CM, stereo, board);
  constexpr double sigma_px = 0.1;
  const MarkerPosePrediction predicted = PredictStereoPoseError(X_CM, stereo, board, sigma_px);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, sigma_px);
  testing::MarkerPoseErrors errors(X_CM, board);
  for (int t = 0; t < 4000; ++t) {
    StereoCorners noisy = exact;
    for (int k = 0; k < 4; ++k) {
      noisy.left_px[k] += Eigen::Vector2d(noise(rng), noise(rng));
      noisy.right_px[k] += Eigen::Vector2d(noise(rng), noise(rng));
    }
    const StereoMarkerEstimate start = EstimateMarkerFromStereo(noisy, stereo, board);
    ASSERT_TRUE(start.usable) << start.reason;
    const StereoPoseFit fit = FitMarkerPoseToStereoCorners(noisy, stereo, board, {start.X_CM});
    ASSERT_TRUE(fit.usable) << fit.reason;
    errors.Add(fit.X_CM);
  }
  const ::testing::AssertionResult match = errors.Match(predicted, 0.05, "joint fit");
  std::printf("%s\n", match.message());
  EXPECT_TRUE(match);
}

// What the joint fit is for: it beats both the triangulation (whose tilt comes from the corners'
// depths, 3.2 mm per pixel of disparity at 120 mm) and one eye (whose tilt comes from the
// square's perspective alone) at every working distance of the endoscope. Adding the right
// eye's 8 rows to J can only add information, so it is never worse than one eye to first order,
// and at 120 mm it is about one eye's over sqrt(2) (the two views nearly alike, the disparity's
// share small): bounds [0.6, 0.75] of one eye's at the dots there. The table it prints (the
// marker of EndoscopeMarkerAt120mm moved along its ray) is README's predicted comparison.
TEST(StereoPoseTest, BeatsTheTriangulationAndOneEyeAtEveryDistance) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  std::printf("predicted RMS error at the dots for 0.1 px corners (mm)\n");
  std::printf("distance   joint  one eye  triangulated\n");
  for (double z_m : {0.06, 0.08, 0.10, 0.12, 0.15, 0.20, 0.25}) {
    Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
    X_CM.translation() *= z_m / X_CM.translation().z();
    const MarkerPosePrediction joint = PredictStereoPoseError(X_CM, stereo, board, 0.1);
    const MarkerPosePrediction one = PredictMonocularMarkerError(X_CM, stereo.left, board, 0.1);
    const MarkerPosePrediction triangulated =
        PredictStereoMarkerError(Exact(X_CM, stereo, board), stereo, board, 0.1);
    std::printf("%5.0f mm  %6.3f  %7.3f  %12.3f\n", z_m * kMmPerM, joint.dots_m * kMmPerM,
                one.dots_m * kMmPerM, triangulated.dots_m * kMmPerM);
    EXPECT_LT(joint.dots_m, triangulated.dots_m) << z_m;
    EXPECT_LT(joint.dots_m, one.dots_m) << z_m;
    EXPECT_LT(joint.rotation_rad, one.rotation_rad) << z_m;
    if (z_m == 0.12) {
      EXPECT_GT(joint.dots_m / one.dots_m, 0.6);
      EXPECT_LT(joint.dots_m / one.dots_m, 0.75);
      EXPECT_LT(joint.rotation_rad, one.rotation_rad / std::sqrt(2.0) * 1.01);
    }
  }
}

TEST(StereoPoseTest, BadCornersAreRefusedWithTheReason) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  const Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
  const StereoCorners corners = Exact(X_CM, stereo, board);
  // A baseline 30 % off: the disparity asks for a range the square's size does not allow.
  RectifiedStereo wrong_baseline = stereo;
  wrong_baseline.baseline_m *= 1.3;
  StereoPoseFit fit = FitMarkerPoseToStereoCorners(corners, wrong_baseline, board, {X_CM});
  EXPECT_FALSE(fit.usable);
  EXPECT_NE(fit.reason.find("wrong baseline"), std::string::npos) << fit.reason;
  // Rows 3 px apart: a pair that is not rectified.
  StereoCorners shifted = corners;
  for (auto& p : shifted.right_px) p.y() += 3;
  fit = FitMarkerPoseToStereoCorners(shifted, stereo, board, {X_CM});
  EXPECT_FALSE(fit.usable);
  EXPECT_NE(fit.reason.find("not rectified"), std::string::npos) << fit.reason;
  Eigen::Isometry3d behind = X_CM;
  behind.translation().z() = -0.12;
  fit = FitMarkerPoseToStereoCorners(corners, stereo, board, {behind});
  EXPECT_FALSE(fit.usable);
  EXPECT_NE(fit.reason.find("in front of the camera"), std::string::npos) << fit.reason;
  EXPECT_THROW(FitMarkerPoseToStereoCorners(corners, stereo, board, {}), std::invalid_argument);
  StereoCorners not_finite = corners;
  not_finite.right_px[1].x() = std::nan("");
  EXPECT_THROW(FitMarkerPoseToStereoCorners(not_finite, stereo, board, {X_CM}),
               std::invalid_argument);
  RectifiedStereo no_baseline = stereo;
  no_baseline.baseline_m = 0;
  EXPECT_THROW(FitMarkerPoseToStereoCorners(corners, no_baseline, board, {X_CM}),
               std::invalid_argument);
  EXPECT_THROW(PredictStereoPoseError(behind, stereo, board, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal
