#include "vision/charuco_detection.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "calib/test/testing.h"
#include "calib/transform.h"

namespace rigidcal::vision {
namespace {

TEST(CharucoDetectionTest, TheTargetsCornersAreOpenCvsChessboardCorners) {
  const CharucoTarget target;
  EXPECT_TRUE(
      testing::CompareMatrices(target.CornersInTarget(), OpenCvCharucoCorners(target), 1e-7));
  CharucoTarget odd;
  odd.squares_x = 5;
  odd.squares_y = 7;
  EXPECT_TRUE(testing::CompareMatrices(odd.CornersInTarget(), OpenCvCharucoCorners(odd), 1e-7));
}

// The drawn target seen head-on by a camera whose pixels are the drawing's: 200 px a 25 mm square
// at fx = 1000 px is a range of 0.125 m; T's origin (the chessboard's bottom-left corner, behind a
// 100 px margin) at the drawing's top left is at pixel (99.5, 99.5) (pixel centres at integers:
// the square's edge between columns 99 and 100), T's x and y along the image's, its z away from the
// camera (calib/charuco_target.h).
TEST(CharucoDetectionTest, ADrawnTargetSeenHeadOnGivesItsFrameAndEveryCorner) {
  const CharucoTarget target;
  const cv::Mat image = CharucoTargetImage(target, 200, 100);
  ASSERT_EQ(image.cols, 1800);
  ASSERT_EQ(image.rows, 1400);
  CameraIntrinsics camera;
  camera.width = image.cols;
  camera.height = image.rows;
  camera.fx = camera.fy = 1000;
  camera.cx = 899.5;
  camera.cy = 699.5;
  const CharucoDetection detection = DetectCharuco(image, camera, target);
  ASSERT_TRUE(detection.usable) << detection.reason;
  EXPECT_EQ(detection.ids.size(), 35u);
  EXPECT_EQ(detection.markers_seen, 24);
  const Eigen::Isometry3d X_CT_expected =
      MakeTransform(Eigen::Matrix3d::Identity(), {-0.1, -0.075, 0.125});
  // The frame's axes and origin, and the corners to a few thousandths of a pixel: OpenCV 4.6's
  // interpolateCornersCharuco alone leaves them at 300.0 for the edge between columns 299 and 300
  // (+0.5 px, 0.06 mm here), which DetectCharuco's second cornerSubPix removes.
  EXPECT_TRUE(testing::CompareTransforms(detection.X_CT, X_CT_expected, 1e-4, 2e-6));
  EXPECT_NEAR(detection.corners_px(0, 0), 299.5, 0.01);
  EXPECT_NEAR(detection.corners_px(1, 0), 299.5, 0.01);
  EXPECT_LT(detection.reprojection_rms_px, 0.1);
}

TEST(CharucoDetectionTest, NoTargetIsAReason) {
  CameraIntrinsics camera;
  camera.width = 640;
  camera.height = 480;
  camera.fx = camera.fy = 500;
  camera.cx = 319.5;
  camera.cy = 239.5;
  const cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  const CharucoDetection detection = DetectCharuco(grey, camera, CharucoTarget{});
  EXPECT_FALSE(detection.usable);
  EXPECT_NE(detection.reason.find("not found"), std::string::npos);
}

TEST(CharucoDetectionTest, TooFewCornersIsAReason) {
  CameraIntrinsics camera;
  camera.width = 640;
  camera.height = 480;
  camera.fx = camera.fy = 500;
  camera.cx = 319.5;
  camera.cy = 239.5;
  CharucoDetection detection;
  Eigen::Matrix2Xd corners(2, 3);
  corners << 100, 200, 300, 100, 100, 100;
  EstimateCharucoPoseFromCorners({0, 1, 2}, corners, camera, CharucoTarget{}, {}, &detection);
  EXPECT_FALSE(detection.usable);
  EXPECT_NE(detection.reason.find("fewer than"), std::string::npos);
}

}  // namespace
}  // namespace rigidcal::vision
