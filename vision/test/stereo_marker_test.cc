// The stereo marker methods on a rectified pair drawn by the stand-in renderer
// (vision/test/synthetic_rgbd.h): which checks gate the triangulation and the joint fit.

#include "vision/stereo_marker.h"

#include <gtest/gtest.h>

#include "calib/test/testing.h"
#include "calib/units.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::vision {
namespace {

using rigidcal::testing::CompareTransforms;
using rigidcal::testing::EndoscopeBoard;
using rigidcal::testing::EndoscopeMarkerAt120mm;
using rigidcal::testing::XiScope;

using Pair = testing::StereoPairImages;

// The endoscope board seen by the Xi's rectified scope at X_CM (M = the stand-in's W).
Pair RenderPair(const Eigen::Isometry3d& X_CM) {
  testing::SyntheticBoardOptions options;
  options.board_size_m = 0.1;
  return testing::RenderStereoBoard(EndoscopeBoard(), XiScope(), X_CM, options);
}

constexpr double kCornerSigmaPx = 0.1;

class StereoMarkerImagesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { pair_ = new Pair(RenderPair(EndoscopeMarkerAt120mm())); }
  static void TearDownTestSuite() { delete pair_; }

  static StereoMarkerResult Estimate(const MarkerDetectionOptions& options) {
    return EstimateMarkerFromStereoImages(pair_->left_rgb8, pair_->right_rgb8, XiScope(),
                                          EndoscopeBoard(), kCornerSigmaPx, options);
  }
  static MarkerDetectionOptions EdgeFit() {
    return {.corner_refinement = CornerRefinement::kEdgeFit};
  }
  static Pair* pair_;
};
Pair* StereoMarkerImagesTest::pair_ = nullptr;

TEST_F(StereoMarkerImagesTest, AnIdealPairGivesTheTruthByEveryMethod) {
  const StereoMarkerResult result = Estimate(EdgeFit());
  ASSERT_TRUE(result.usable) << result.reason;
  ASSERT_TRUE(result.joint.usable) << result.joint.reason;
  ASSERT_TRUE(result.left.usable) << result.left.reason;
  EXPECT_TRUE(result.eyes_reason.empty());
  // Bounds: the stand-in averages 3 x 3 rays a pixel where the outline fit models the exact
  // area, which leaves the corners a few thousandths of a pixel off: measured, the centres are
  // 0.2 um (triangulated) and 0.5 um (joint) off and the rotations 0.014 and 0.0015 degrees. The
  // bounds are 5 um (a fortieth of the triangulation's predicted 0.2 mm for 0.1 px corners) and
  // 0.1 / 0.03 degrees. cornerSubPix's corners (CornerRefinement::kSubpix) fail them: 0.06 and
  // 0.16 mm, 0.8 and 0.18 degrees off on this pair.
  EXPECT_TRUE(
      CompareTransforms(result.stereo.X_CM, EndoscopeMarkerAt120mm(), 0.1 / kDegPerRad, 0.005e-3));
  EXPECT_TRUE(
      CompareTransforms(result.joint.X_CM, EndoscopeMarkerAt120mm(), 0.03 / kDegPerRad, 0.005e-3));
  EXPECT_NEAR(result.stereo_viewing_angle_rad, result.joint_viewing_angle_rad, 0.01);
  EXPECT_TRUE(result.joint_start == "left eye's pose" || result.joint_start == "triangulated pose")
      << result.joint_start;
}

// The left eye's one-image pose is the left eye's method (stereo_left); its checks must not refuse
// the methods that use only the eyes' corners. Failing its reprojection check (limit 0 px) stands
// in for IPPE's mirror tilt seen "at 171 degrees" on a face-on marker, which is hard to provoke.
TEST_F(StereoMarkerImagesTest, TheLeftEyesOnePoseChecksDoNotGateTheStereoMethods) {
  const StereoMarkerResult reference = Estimate(EdgeFit());
  MarkerDetectionOptions strict = EdgeFit();
  strict.max_reprojection_rms_px = 0;
  const StereoMarkerResult result = Estimate(strict);
  EXPECT_FALSE(result.left.usable);
  EXPECT_NE(result.left.reason.find("do not fit a flat square"), std::string::npos)
      << result.left.reason;
  ASSERT_TRUE(result.usable) << result.reason;
  ASSERT_TRUE(result.joint.usable) << result.joint.reason;
  // The same corners, so the very same poses.
  EXPECT_TRUE(CompareTransforms(result.stereo.X_CM, reference.stereo.X_CM, 0, 0));
  EXPECT_TRUE(CompareTransforms(result.joint.X_CM, reference.joint.X_CM, 0, 0));
}

// The viewing-angle limit is checked on the stereo methods' own poses: the marker is tilted 15
// degrees, so a 10 degree limit refuses both, each naming its pose.
TEST_F(StereoMarkerImagesTest, TheStereoPosesOwnViewingAngleIsChecked) {
  MarkerDetectionOptions options = EdgeFit();
  options.max_viewing_angle_rad = 10.0 * std::numbers::pi / 180;
  const StereoMarkerResult result = Estimate(options);
  EXPECT_FALSE(result.usable);
  EXPECT_NE(result.reason.find("the triangulated marker seen too obliquely"), std::string::npos)
      << result.reason;
  EXPECT_FALSE(result.joint.usable);
  EXPECT_NE(result.joint.reason.find("the joint fit's marker seen too obliquely"),
            std::string::npos)
      << result.joint.reason;
}

// An eye whose marker is too small for its corners' precision refuses both stereo methods, and
// says which eye (the marker is 129 px wide).
TEST_F(StereoMarkerImagesTest, AnEyeWhoseMarkerIsTooSmallRefusesBothNamingTheEye) {
  MarkerDetectionOptions options = EdgeFit();
  options.min_side_px = 200;
  const StereoMarkerResult result = Estimate(options);
  EXPECT_FALSE(result.usable);
  EXPECT_FALSE(result.joint.usable);
  EXPECT_EQ(result.reason, result.eyes_reason);
  EXPECT_EQ(result.eyes_reason.rfind("left eye: marker too small to trust", 0), 0u)
      << result.eyes_reason;
}

TEST_F(StereoMarkerImagesTest, AnEyeWithoutTheMarkerRefusesBothNamingTheEye) {
  const cv::Mat blank(pair_->right_rgb8.size(), pair_->right_rgb8.type(),
                      cv::Scalar(255, 255, 255));
  const StereoMarkerResult result = EstimateMarkerFromStereoImages(
      pair_->left_rgb8, blank, XiScope(), EndoscopeBoard(), kCornerSigmaPx, EdgeFit());
  EXPECT_FALSE(result.usable);
  EXPECT_FALSE(result.joint.usable);
  EXPECT_TRUE(result.left.usable) << result.left.reason;
  EXPECT_EQ(result.eyes_reason.rfind("right eye: ", 0), 0u) << result.eyes_reason;
  EXPECT_EQ(result.joint_start, "none");
}

// Nearly face-on, OpenCV 4.6's IPPE_SQUARE can return two poses tens of pixels off the corners,
// from which Levenberg-Marquardt reached the mirror tilt (the rendered cell's noise-free view at
// insertion 0.103 m: 4.9 degrees off). The pose is the better of every refined candidate, the
// mirror tilt among them, so it must be the true tilt at every small angle from face-on: within
// 0.02 degrees (measured 0.002-0.008 on these images), where the mirror is off by twice the angle.
TEST_F(StereoMarkerImagesTest, TheOneImagePoseTakesTheTrueTiltNearFaceOn) {
  for (double degrees : {0.3, 0.6, 1.0, 2.0, 3.0, 5.0, 8.0}) {
    Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
    X_CM.linear() = (Eigen::AngleAxisd(degrees / kDegPerRad, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()) *
                     Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()))
                        .toRotationMatrix();
    X_CM.translation() = Eigen::Vector3d(0, 0, 0.12);
    const Pair pair = RenderPair(X_CM);
    const MarkerDetection detection =
        DetectMarker(pair.left_rgb8, XiScope().left, EndoscopeBoard(), EdgeFit());
    ASSERT_TRUE(detection.usable) << detection.reason;
    const double error_rad =
        Eigen::AngleAxisd(X_CM.linear().transpose() * detection.X_CM.linear()).angle();
    EXPECT_LT(error_rad * kDegPerRad, 0.02) << degrees << " degrees from face-on";
  }
}

}  // namespace
}  // namespace rigidcal::vision
