#include "vision/depth_points.h"

#include <gtest/gtest.h>

#include "calib/test/testing.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::vision {
namespace {

// facts.md's worked values for the D435 at 1280 x 720: 0.23 mm at 0.3 m, 0.63 mm at 0.5 m.
TEST(DepthNoiseModelTest, MatchesIntelsFormulaAndExamples) {
  const DepthNoiseModel model;
  EXPECT_NEAR(model.StereoRms_m(0.3), 0.225e-3, 0.005e-3);
  EXPECT_NEAR(model.StereoRms_m(0.5), 0.625e-3, 0.005e-3);
  // Quantisation adds 1 mm / sqrt(12) = 0.289 mm in quadrature.
  EXPECT_NEAR(model.ReadingRms_m(0.3), std::hypot(0.225e-3, 1e-3 / std::sqrt(12.0)), 1e-12);
}

TEST(DepthToPointsTest, BackProjectsPixelsWithTheirDepth) {
  const CameraIntrinsics camera = testing::D435ColourCamera();
  cv::Mat depth_mm = cv::Mat::zeros(camera.height, camera.width, CV_16UC1);
  // Pixel 92 px right of and 46 px below the principal point (cx = 639.5, cy = 359.5), 460 mm.
  depth_mm.at<uint16_t>(405, 731) = 460;
  // Further down the rows: a second point, and one masked out.
  depth_mm.at<uint16_t>(700, 10) = 1000;
  depth_mm.at<uint16_t>(710, 20) = 1000;
  cv::Mat mask = cv::Mat::zeros(depth_mm.size(), CV_8UC1);
  mask.at<uint8_t>(405, 731) = 1;
  mask.at<uint8_t>(700, 10) = 255;
  const Eigen::Matrix3Xd p_CQ = DepthToPoints(depth_mm, camera, mask);
  ASSERT_EQ(p_CQ.cols(), 2);
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(
      p_CQ.col(0), Eigen::Vector3d(91.5 / 920 * 0.46, 45.5 / 920 * 0.46, 0.46), 1e-15));
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(
      p_CQ.col(1), Eigen::Vector3d(-629.5 / 920, 340.5 / 920, 1.0), 1e-15));
  EXPECT_EQ(DepthToPoints(depth_mm, camera).cols(), 3);  // no mask: every valid pixel
}

// With distortion, a point goes back where it came from: the depth image is aligned to the colour
// camera, so its pixels are the colour camera's, distorted (calib's model, to 1e-9 m).
TEST(DepthToPointsTest, RemovesTheColourCamerasDistortion) {
  CameraIntrinsics camera = testing::D435ColourCamera();
  camera.distortion = {0.05, -0.1, 0.001, -0.0005, 0.02};
  cv::Mat depth_mm = cv::Mat::zeros(camera.height, camera.width, CV_16UC1);
  depth_mm.at<uint16_t>(50, 1200) = 512;
  const Eigen::Matrix3Xd p_CQ = DepthToPoints(depth_mm, camera);
  ASSERT_EQ(p_CQ.cols(), 1);
  EXPECT_NEAR(p_CQ(2, 0), 0.512, 1e-15);
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(ProjectToPixel(camera, p_CQ.col(0)),
                                                 Eigen::Vector2d(1200, 50), 1e-9));
}

TEST(DepthToPointsTest, RefusesWrongImages) {
  const CameraIntrinsics camera = testing::D435ColourCamera();
  EXPECT_THROW(DepthToPoints(cv::Mat(camera.height, camera.width, CV_8UC1), camera),
               std::invalid_argument);
  EXPECT_THROW(DepthToPoints(cv::Mat(480, 640, CV_16UC1), camera), std::invalid_argument);
  const cv::Mat depth_mm = cv::Mat::zeros(camera.height, camera.width, CV_16UC1);
  EXPECT_THROW(DepthToPoints(depth_mm, camera, cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
  EXPECT_EQ(DepthToPoints(depth_mm, camera).cols(), 0);
}

TEST(DepthToPointsTest, OrganisedPointsAreTheSamePointsInFloat) {
  // Every pixel of the synthetic board image: the organised float32 cloud's point of each valid
  // pixel is DepthToPoints's (double) to float's resolution (6e-8 relative, 3e-8 m at 0.5 m; the
  // bound adds the rays' own float rounding), and its invalid pixels are zero.
  const CameraIntrinsics camera = testing::D435ColourCamera();
  const RgbdImages frame =
      testing::RenderBoard(Board{}, camera, testing::CameraLookingAtBoard(0.37, 0.2, 0.5, 0.3));
  const Eigen::Matrix3Xd p_CQ = DepthToPoints(frame.depth_mm, camera);
  OrganisedPoints points;
  DepthToOrganisedPoints(frame.depth_mm, camera, points);
  ASSERT_EQ(points.width, camera.width);
  ASSERT_EQ(points.height, camera.height);
  Eigen::Index column = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3f p = points.Point(u, v);
      if (frame.depth_mm.at<uint16_t>(v, u) == 0) {
        ASSERT_EQ(p, Eigen::Vector3f::Zero());
        continue;
      }
      ASSERT_LT((p.cast<double>() - p_CQ.col(column++)).norm(), 2e-7) << u << ", " << v;
    }
  }
  EXPECT_EQ(column, p_CQ.cols());
  EXPECT_GT(column, 100000) << "the board fills part of the image";
}

TEST(DepthToPointsTest, OrganisedPointsRefuseDistortionAndWrongImages) {
  CameraIntrinsics camera = testing::D435ColourCamera();
  OrganisedPoints points;
  points.width = 7;
  EXPECT_THROW(
      DepthToOrganisedPoints(cv::Mat(camera.height, camera.width, CV_8UC1), camera, points),
      std::invalid_argument);
  EXPECT_THROW(DepthToOrganisedPoints(cv::Mat(480, 640, CV_16UC1), camera, points),
               std::invalid_argument);
  camera.distortion = {0.05, -0.1, 0.001, -0.0005, 0.02};
  const cv::Mat depth_mm = cv::Mat::zeros(camera.height, camera.width, CV_16UC1);
  EXPECT_THROW(DepthToOrganisedPoints(depth_mm, camera, points), std::invalid_argument);
  EXPECT_EQ(points.width, 7) << "left as it was";
}

}  // namespace
}  // namespace rigidcal::vision
