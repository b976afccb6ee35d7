#include "calib/stereo_target.h"

#include <gtest/gtest.h>

#include <random>

#include "calib/test/testing.h"

namespace rigidcal {
namespace {

// The endoscope board with a 30 mm ChArUco patch of 6 x 6 squares, as the end-to-end test's.
Board PatchBoard() {
  Board board = testing::EndoscopeBoard();
  board.pattern = BoardPattern::kCharuco;
  board.marker_size_m = 0.03;
  board.charuco_squares = 6;
  board.charuco_marker_size_m = 0.00375;
  return board;
}

// The patch's corners at X_CM seen by both eyes, projected exactly.
StereoTargetPoints Project(const RectifiedStereo& stereo, const Board& board,
                           const Eigen::Isometry3d& X_CM) {
  StereoTargetPoints points;
  points.p_MQ = board.X_MT() * board.CharucoPatch().CornersInTarget();
  const int n = points.size();
  points.left_px.resize(2, n);
  points.right_px.resize(2, n);
  const CameraIntrinsics& c = stereo.left;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d p = X_CM * Eigen::Vector3d(points.p_MQ.col(k));
    points.left_px.col(k) << c.fx * p.x() / p.z() + c.cx, c.fy * p.y() / p.z() + c.cy;
    points.right_px.col(k) << c.fx * (p.x() - stereo.baseline_m) / p.z() + stereo.right_cx_px,
        c.fy * p.y() / p.z() + c.cy;
  }
  return points;
}

TEST(StereoTargetTest, ThePatchLiesInTheMarkersPlaneAboutItsCentre) {
  const Board board = PatchBoard();
  ASSERT_EQ(board.WhyInvalid(), "");
  const Eigen::Matrix3Xd p_MQ = board.X_MT() * board.CharucoPatch().CornersInTarget();
  ASSERT_EQ(p_MQ.cols(), 25);
  EXPECT_TRUE(testing::CompareMatrices(p_MQ.rowwise().mean(), Eigen::Vector3d::Zero(), 1e-15));
  // Corner 0 is the interior corner nearest the print's top left: one square right of and below
  // the patch's top-left corner (-15, +15) mm, in M's x (right) and y (up).
  EXPECT_TRUE(testing::CompareMatrices(p_MQ.col(0), Eigen::Vector3d(-0.01, 0.01, 0), 1e-15));
  Board wrong = board;
  wrong.charuco_marker_size_m = 0.006;  // larger than the 5 mm squares
  EXPECT_NE(wrong.WhyInvalid().find("ChArUco patch"), std::string::npos) << wrong.WhyInvalid();
  wrong = board;
  wrong.charuco_squares = 12;  // 72 markers, DICT_4X4_50 has 50
  wrong.charuco_marker_size_m = 0.0015;
  EXPECT_NE(wrong.WhyInvalid().find("72 markers"), std::string::npos) << wrong.WhyInvalid();
}

// Exact points give the exact pose (1e-12: round-off of the triangulation and the SVD at 0.1 m),
// from all 25 corners and from a part of them (a patch partly hidden).
TEST(StereoTargetTest, ExactPointsRecoverThePose) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = PatchBoard();
  const Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
  const StereoTargetPoints all = Project(stereo, board, X_CM);
  const StereoTargetEstimate e = EstimateTargetFromStereo(all, stereo);
  ASSERT_TRUE(e.usable) << e.reason;
  EXPECT_TRUE(testing::CompareTransforms(e.X_CM, X_CM, 1e-12, 1e-12));
  EXPECT_LT(e.fit_rms_m, 1e-12);
  EXPECT_LT(e.epipolar_rms_px, 1e-12);
  StereoTargetPoints part;  // the first 8 corners only: two rows and a bit, off-centre
  part.p_MQ = all.p_MQ.leftCols(8);
  part.left_px = all.left_px.leftCols(8);
  part.right_px = all.right_px.leftCols(8);
  const StereoTargetEstimate p = EstimateTargetFromStereo(part, stereo);
  ASSERT_TRUE(p.usable) << p.reason;
  EXPECT_TRUE(testing::CompareTransforms(p.X_CM, X_CM, 1e-11, 1e-11));
}

TEST(StereoTargetTest, BadPointsAreRefusedWithTheReason) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = PatchBoard();
  const StereoTargetPoints exact = Project(stereo, board, testing::EndoscopeMarkerAt120mm());
  StereoTargetPoints few;
  few.p_MQ = exact.p_MQ.leftCols(5);
  few.left_px = exact.left_px.leftCols(5);
  few.right_px = exact.right_px.leftCols(5);
  EXPECT_NE(EstimateTargetFromStereo(few, stereo).reason.find("5 points"), std::string::npos);
  StereoTargetPoints swapped = exact;
  std::swap(swapped.left_px, swapped.right_px);
  EXPECT_NE(EstimateTargetFromStereo(swapped, stereo).reason.find("disparity"), std::string::npos);
  StereoTargetPoints rows = exact;
  rows.right_px.row(1).array() += 3;
  EXPECT_NE(EstimateTargetFromStereo(rows, stereo).reason.find("rows differ"), std::string::npos);
  // A patch printed at 80 % (or a baseline 25 % long): the triangulated layout misfits its print
  // by the scale error times its span, 20 % > 10 %.
  StereoTargetPoints small = exact;
  small.p_MQ *= 1.25;
  const StereoTargetEstimate misfit = EstimateTargetFromStereo(small, stereo);
  EXPECT_FALSE(misfit.usable);
  EXPECT_NE(misfit.reason.find("printed layout"), std::string::npos) << misfit.reason;
  StereoTargetPoints uneven = exact;
  uneven.right_px.conservativeResize(2, 24);
  EXPECT_THROW(EstimateTargetFromStereo(uneven, stereo), std::invalid_argument);
}

// The first-order prediction against 4000 trials of independent Gaussian errors of 0.1 px on all
// 100 coordinates. As StereoMarkerTest's: the RMS of a 3-D error over 4000 trials spreads by about
// 0.6 %, the estimator's curvature at 0.1 px adds well under 1 %, so 5 % is a bound a wrong
// Jacobian far exceeds. The patch's worth, printed: 0.445 mm at the dots, where the single 15 mm
// marker at the same pose is predicted 1.073 mm (StereoMarkerTest.PredictedErrorMatchesMonteCarlo).
TEST(StereoTargetTest, PredictedErrorMatchesMonteCarlo) {
  const RectifiedStereo stereo = testing::XiScope();
  const Board board = PatchBoard();
  const Eigen::Isometry3d X_CM = testing::EndoscopeMarkerAt120mm();
  const StereoTargetPoints exact = Project(stereo, board, X_CM);
  constexpr double sigma_px = 0.1;
  const MarkerPosePrediction predicted = PredictStereoTargetError(exact, stereo, board, sigma_px);
  std::mt19937 rng(12);
  std::normal_distribution<double> noise(0.0, sigma_px);
  testing::MarkerPoseErrors errors(X_CM, board);
  constexpr int kTrials = 4000;
  for (int t = 0; t < kTrials; ++t) {
    StereoTargetPoints noisy = exact;
    for (Eigen::Index i = 0; i < noisy.left_px.size(); ++i) {
      noisy.left_px.data()[i] += noise(rng);
      noisy.right_px.data()[i] += noise(rng);
    }
    const StereoTargetEstimate e = EstimateTargetFromStereo(noisy, stereo);
    ASSERT_TRUE(e.usable) << e.reason;
    errors.Add(e.X_CM);
  }
  const ::testing::AssertionResult match = errors.Match(predicted, 0.05, "patch");
  std::printf("%s\n", match.message());
  EXPECT_TRUE(match);
  std::printf("predicted at 120 mm, 0.1 px: centre %.3f mm, rotation %.3f deg, dots %.3f mm\n",
              predicted.centre_m * 1e3, predicted.rotation_rad * 180 / M_PI,
              predicted.dots_m * 1e3);
}

}  // namespace
}  // namespace rigidcal
