// The ChArUco patch's stereo methods (vision/stereo_charuco.h) on a rectified pair drawn by the
// stand-in renderer (vision/test/synthetic_rgbd.h): the truth from an ideal pair, and the refusals.

#include "vision/stereo_charuco.h"

#include <gtest/gtest.h>

#include "calib/metrics.h"
#include "calib/test/testing.h"
#include "calib/units.h"
#include "vision/aruco_detection.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::vision {
namespace {

using rigidcal::testing::EndoscopeMarkerAt120mm;
using rigidcal::testing::XiScope;

// The endoscope board with the 30 mm patch of 6 x 6 squares (tests/stereo_end_to_end_test.cc's).
Board PatchBoard() {
  Board board = rigidcal::testing::EndoscopeBoard();
  board.pattern = BoardPattern::kCharuco;
  board.marker_size_m = 0.03;
  board.charuco_squares = 6;
  board.charuco_marker_size_m = 0.00375;
  return board;
}

constexpr double kCornerSigmaPx = 0.1;
const double kMaxViewingAngleRad = MarkerDetectionOptions{}.max_viewing_angle_rad;

class StereoPatchImagesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    testing::SyntheticBoardOptions options;
    options.board_size_m = 0.1;
    pair_ = new testing::StereoPairImages(
        testing::RenderStereoBoard(PatchBoard(), XiScope(), EndoscopeMarkerAt120mm(), options));
  }
  static void TearDownTestSuite() { delete pair_; }
  static testing::StereoPairImages* pair_;
};
testing::StereoPairImages* StereoPatchImagesTest::pair_ = nullptr;

// Every corner found in both eyes; the three poses at the truth. The stand-in's saddles are not
// exact (3 x 3 rays a pixel, 0.1 mm texels): measured, the triangulated pose is 0.011 mm and
// 0.30 degrees off (its tilt from the depths, 3.2 mm per pixel of disparity), the joint fit's
// 0.008 mm and 0.022 degrees, the left eye's 0.020 mm and 0.032 degrees: corners a few hundredths
// of a pixel off, a quarter to a tenth of what the predictions assume (0.1 px: 1.0 degree
// triangulated, 0.2 degree joint). The bounds are those with about 20 % margin; a patch turned,
// mirrored or shifted by a square (X_MT, the ids' order) is off by millimetres or degrees.
TEST_F(StereoPatchImagesTest, AnIdealPairGivesTheTruthByEveryMethod) {
  const StereoPatchResult r =
      EstimatePatchFromStereoImages(pair_->left_rgb8, pair_->right_rgb8, XiScope(), PatchBoard(),
                                    kCornerSigmaPx, kMaxViewingAngleRad);
  ASSERT_TRUE(r.usable) << r.reason;
  EXPECT_EQ(r.corners_matched, 25);
  ASSERT_TRUE(r.left_X_CM.has_value()) << r.left.reason;
  ASSERT_TRUE(r.joint.usable) << r.joint.reason;
  const Eigen::Isometry3d truth = EndoscopeMarkerAt120mm();
  struct Bound {
    const char* name;
    Eigen::Isometry3d X_CM;
    double translation_m, rotation_deg;
  };
  for (const Bound& b : {Bound{"triangulated", r.stereo.X_CM, 0.014e-3, 0.36},
                         Bound{"joint", r.joint.X_CM, 0.010e-3, 0.027},
                         Bound{"left eye", *r.left_X_CM, 0.024e-3, 0.039}}) {
    const TransformError e = rigidcal::CompareTransforms(b.X_CM, truth);
    std::printf("%s: %.4f mm, %.4f deg\n", b.name, e.translation_m * 1e3,
                e.rotation_rad * kDegPerRad);
    EXPECT_LT(e.translation_m, b.translation_m) << b.name;
    EXPECT_LT(e.rotation_rad, b.rotation_deg * kRadPerDeg) << b.name;
  }
  EXPECT_GT(r.predicted.dots_m, r.joint_predicted.dots_m);
  EXPECT_GT(r.left_predicted.dots_m, r.joint_predicted.dots_m);
}

TEST_F(StereoPatchImagesTest, AnEyeWithoutThePatchRefusesNamingTheEye) {
  const cv::Mat blank(pair_->right_rgb8.size(), pair_->right_rgb8.type(),
                      cv::Scalar(255, 255, 255));
  const StereoPatchResult r = EstimatePatchFromStereoImages(
      pair_->left_rgb8, blank, XiScope(), PatchBoard(), kCornerSigmaPx, kMaxViewingAngleRad);
  EXPECT_FALSE(r.usable);
  EXPECT_FALSE(r.joint.usable);
  EXPECT_TRUE(r.left_X_CM.has_value()) << "the left eye's own pose needs no right eye";
  EXPECT_EQ(r.reason.rfind("right eye: ", 0), 0u) << r.reason;
}

// A right eye that sees an edge of the patch only (the rest whited out): too few corners for the
// triangulation and for the joint fit, each saying so, where a fit to 1 to 5 points would have
// converged to some pose.
TEST_F(StereoPatchImagesTest, TooFewCornersInBothEyesAreRefused) {
  const StereoPatchResult all =
      EstimatePatchFromStereoImages(pair_->left_rgb8, pair_->right_rgb8, XiScope(), PatchBoard(),
                                    kCornerSigmaPx, kMaxViewingAngleRad);
  ASSERT_TRUE(all.usable) << all.reason;
  // Whiten the right image from 3 px left of corner 1 on (measured: 1 corner is left).
  const double u_second = all.right.corners_px(0, 1);
  cv::Mat right = pair_->right_rgb8.clone();
  const int cut = static_cast<int>(u_second) - 3;
  right(cv::Rect(cut, 0, right.cols - cut, right.rows)).setTo(cv::Scalar(255, 255, 255));
  const StereoPatchResult r = EstimatePatchFromStereoImages(
      pair_->left_rgb8, right, XiScope(), PatchBoard(), kCornerSigmaPx, kMaxViewingAngleRad);
  std::printf("corners matched with the right eye cut: %d\n", r.corners_matched);
  ASSERT_GT(r.corners_matched, 0);
  ASSERT_LT(r.corners_matched, 6);
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.reason.find("points seen by both eyes"), std::string::npos) << r.reason;
  EXPECT_FALSE(r.joint.usable);
  EXPECT_NE(r.joint.reason.find("corners seen by both eyes"), std::string::npos) << r.joint.reason;
}

}  // namespace
}  // namespace rigidcal::vision
