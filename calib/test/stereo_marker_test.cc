#include "calib/stereo_marker.h"

#include <gtest/gtest.h>

#include <random>

#include "calib/camera_registration.h"
#include "calib/test/testing.h"

namespace rigidcal {
namespace {

// The marker at X_CM seen by both eyes: the corners projected exactly.
StereoCorners Project(const RectifiedStereo& stereo, const Board& board,
                      const Eigen::Isometry3d& X_CM) {
  const double s = board.marker_size_m / 2;
  const Eigen::Vector3d in_marker[4] = {{-s, s, 0}, {s, s, 0}, {s, -s, 0}, {-s, -s, 0}};
  StereoCorners corners;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d p = X_CM * in_marker[k];
    const CameraIntrinsics& c = stereo.left;
    corners.left_px[k] = {c.fx * p.x() / p.z() + c.cx, c.fy * p.y() / p.z() + c.cy};
    corners.right_px[k] = {c.fx * (p.x() - stereo.baseline_m) / p.z() + stereo.right_cx_px,
                           c.fy * p.y() / p.z() + c.cy};
  }
  return corners;
}

TEST(StereoMarkerTest, DepthSigmaMatchesFactsFigures) {
  // facts.md: sigma_d = 1 px, f = 1035 px, B = 4.3 mm: Z^2 / 4.4505 m px -> 0.56 mm at 50 mm,
  // 2.25 mm at 100 mm, 5.06 mm at 150 mm (facts.md rounds them to about 0.6, 2.3 and 5.2).
  EXPECT_NEAR(StereoDepthSigma(0.05, 1035, 0.0043, 1.0), 0.05 * 0.05 / 4.4505, 1e-15);
  EXPECT_NEAR(StereoDepthSigma(0.10, 1035, 0.0043, 1.0), 2.2469e-3, 1e-7);
  EXPECT_NEAR(StereoDepthSigma(0.15, 1035, 0.0043, 1.0), 5.0556e-3, 1e-7);
}

TEST(StereoMarkerTest, TriangulationInvertsProjection) {
  const RectifiedStereo stereo = testing::XiScope();
  const Eigen::Vector3d p_CQ(0.021, -0.017, 0.135);
  const CameraIntrinsics& c = stereo.left;
  const Eigen::Vector2d left(c.fx * p_CQ.x() / p_CQ.z() + c.cx, c.fy * p_CQ.y() / p_CQ.z() + c.cy);
  const Eigen::Vector2d right(c.fx * (p_CQ.x() - stereo.baseline_m) / p_CQ.z() + stereo.right_cx_px,
                              left.y());
  EXPECT_TRUE(testing::CompareMatrices(TriangulateRectified(stereo, left, right), p_CQ, 1e-15));
  EXPECT_THROW(TriangulateRectified(stereo, right, left), std::invalid_argument);
  RectifiedStereo no_baseline = stereo;
  no_baseline.baseline_m = 0;
  EXPECT_THROW(TriangulateRectified(no_baseline, left, right), std::invalid_argument);
}

// Exact corners give the exact pose (1e-12: round-off of the triangulation and the plane's SVD at
// 0.1 m).
TEST(StereoMarkerTest, ExactCornersRecoverThePose) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  const Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
  const StereoMarkerEstimate e =
      EstimateMarkerFromStereo(Project(stereo, board, X_CM), stereo, board);
  ASSERT_TRUE(e.usable) << e.reason;
  EXPECT_TRUE(testing::CompareTransforms(e.X_CM, X_CM, 1e-12, 1e-12));
  EXPECT_NEAR(e.epipolar_rms_px, 0, 1e-12);
  EXPECT_NEAR(e.side_rms_m, 0, 1e-12);
  // And Step 1 on the generated dots gives the board frame itself (the paper's construction).
  EXPECT_TRUE(testing::CompareTransforms(EstimateBoardFrameInCamera(e.X_CM, board).X_FW, X_CM,
                                         1e-12, 1e-12));
}

TEST(StereoMarkerTest, BadCornersAreRefusedWithTheReason) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  StereoCorners corners = Project(stereo, board, testing::EndoscopeMarkerAt120mm());
  StereoCorners swapped{corners.right_px, corners.left_px};
  EXPECT_NE(EstimateMarkerFromStereo(swapped, stereo, board).reason.find("swapped"),
            std::string::npos);
  StereoCorners shifted = corners;
  for (auto& p : shifted.right_px) p.y() += 3;
  EXPECT_NE(EstimateMarkerFromStereo(shifted, stereo, board).reason.find("not rectified"),
            std::string::npos);
  RectifiedStereo wrong_baseline = stereo;
  wrong_baseline.baseline_m *= 1.3;
  EXPECT_NE(EstimateMarkerFromStereo(corners, wrong_baseline, board).reason.find("wrong baseline"),
            std::string::npos);
  corners.left_px[2].x() = std::nan("");
  EXPECT_THROW(EstimateMarkerFromStereo(corners, stereo, board), std::invalid_argument);
}

// The first-order prediction against a seeded Monte Carlo of Gaussian corner noise: 0.1 px on
// every coordinate (facts.md: sub-pixel corners at 0.05-0.1 px), 4000 trials. The RMS of a
// 3-D error over 4000 trials has a relative spread of about 1 / sqrt(2 * 3 * 4000) = 0.6 %, and
// the estimator's curvature at 0.1 px adds well under 1 %: 5 % is a bound that a wrong Jacobian
// (a missing eye, a factor of 2 in the disparity) far exceeds.
TEST(StereoMarkerTest, PredictedErrorMatchesMonteCarlo) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = testing::EndoscopeBoard();
  const Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
  const StereoCorners exact = Project(stereo, board, X_CM);
  constexpr double sigma_px = 0.1;
  const MarkerPosePrediction predicted = PredictStereoMarkerError(exact, stereo, board, sigma_px);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, sigma_px);
  testing::MarkerPoseErrors errors(X_CM, board);
  constexpr int kTrials = 4000;
  for (int t = 0; t < kTrials; ++t) {
    StereoCorners noisy = exact;
    for (int k = 0; k < 4; ++k) {
      noisy.left_px[k] += Eigen::Vector2d(noise(rng), noise(rng));
      noisy.right_px[k] += Eigen::Vector2d(noise(rng), noise(rng));
    }
    const StereoMarkerEstimate e = EstimateMarkerFromStereo(noisy, stereo, board);
    ASSERT_TRUE(e.usable) << e.reason;
    errors.Add(e.X_CM);
  }
  const ::testing::AssertionResult match = errors.Match(predicted, 0.05, "triangulated");
  std::printf("%s\n", match.message());
  EXPECT_TRUE(match);
  // The scale of it (printed for the record): the centre's error is its depth's, the four corners'
  // Z^2 sigma_d / (f B) averaged, sigma_d = sqrt(2) 0.1 px: 3.24 mm/px * 0.141 px / 2 = 0.23 mm.
  std::printf("predicted at 120 mm, 0.1 px: centre %.3f mm, rotation %.3f deg, dots %.3f mm\n",
              predicted.centre_m * 1e3, predicted.rotation_rad * 180 / M_PI,
              predicted.dots_m * 1e3);
  EXPECT_NEAR(predicted.centre_m,
              StereoDepthSigma(0.12, 1035, 0.0043, std::sqrt(2.0) * sigma_px) / 2,
              0.3 * predicted.centre_m);
}

}  // namespace
}  // namespace rigidcal
