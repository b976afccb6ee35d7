#include "vision/test/synthetic_rgbd.h"

#include <gtest/gtest.h>

#include <numbers>

#include "calib/test/testing.h"
#include "calib/units.h"

namespace rigidcal::vision::testing {
namespace {

TEST(SyntheticRgbdTest, CameraLooksAtTheTargetFromTheDistance) {
  const Eigen::Isometry3d X_CW =
      CameraLookingAtBoard(0.35, 25 * kRadPerDeg, 30 * kRadPerDeg, 10 * kRadPerDeg);
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(X_CW * Eigen::Vector3d::Zero(),
                                                 Eigen::Vector3d(0, 0, 0.35), 1e-12));
  // The camera is above the board (W z towards the camera) and its axis is tilted by 25 degrees.
  const Eigen::Isometry3d X_WC = X_CW.inverse();
  EXPECT_GT(X_WC.translation().z(), 0);
  EXPECT_NEAR(std::acos(-X_WC.linear().col(2).z()), 25 * kRadPerDeg, 1e-12);
}

TEST(SyntheticRgbdTest, DepthIsTheAnalyticPlaneRoundedToAMillimetre) {
  const Board board;
  const CameraIntrinsics camera = D435ColourCamera();
  const Eigen::Isometry3d X_CW = CameraLookingAtBoard(0.35, 30 * kRadPerDeg, 0, 0);
  SyntheticBoardOptions options;
  options.supersampling = 1;
  const RgbdImages frame = RenderBoard(board, camera, X_CW, options);
  // Plane z_W = 0 in C: n_C . p_C = n_C . p_CW; on the ray p = z (x_n, y_n, 1).
  const Eigen::Vector3d n_C = X_CW.linear().col(2), p_CW = X_CW.translation();
  int checked = 0;
  for (int v = 0; v < camera.height; v += 37) {
    for (int u = 0; u < camera.width; u += 41) {
      const uint16_t depth_mm = frame.depth_mm.at<uint16_t>(v, u);
      if (depth_mm == 0) continue;
      const Eigen::Vector3d ray((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1);
      const double z_m = n_C.dot(p_CW) / n_C.dot(ray);
      EXPECT_LE(std::abs(depth_mm * 1e-3 - z_m), 0.5e-3 + 1e-12) << u << ", " << v;
      // Rounding, not truncation: the error is spread on both sides.
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
  // Off the board there is no depth: the image corner looks past the 160 mm board at 0.35 m.
  EXPECT_EQ(frame.depth_mm.at<uint16_t>(0, 0), 0);
}

TEST(SyntheticRgbdTest, DotsMarkerAndBackgroundAreWhereTheGeometrySays) {
  const Board board;
  const CameraIntrinsics camera = D435ColourCamera();
  const Eigen::Isometry3d X_CW = CameraLookingAtBoard(0.35, 20 * kRadPerDeg, 45 * kRadPerDeg, 0);
  SyntheticBoardOptions options;
  const RgbdImages frame = RenderBoard(board, camera, X_CW, options);
  auto colour_at = [&](const Eigen::Vector3d& p_WQ) {
    const Eigen::Vector2d pixel = ProjectToPixel(camera, X_CW * p_WQ);
    EXPECT_TRUE(pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() <= camera.width - 1 &&
                pixel.y() <= camera.height - 1)
        << "not in the image: " << p_WQ.transpose();
    return frame.color_rgb8.at<cv::Vec3b>(int(std::lround(pixel.y())), int(std::lround(pixel.x())));
  };
  const Eigen::Matrix3Xd p_WDots = board.DotsInBoard();
  for (const Eigen::Vector3d& p_WD : p_WDots.colwise()) {
    EXPECT_LT(colour_at(p_WD)[0], 30);  // a 3 mm disc is 7 px across here: its centre is black
  }
  EXPECT_GT(colour_at({0.065, 0.0, 0})[0], 225);  // white board between dot 1 and the edge
  // The marker's black border: 1 cell of 5 mm inside its 30 mm side.
  EXPECT_LT(colour_at({-0.0125, 0.0125, 0})[1], 30);
  EXPECT_EQ(colour_at({0.095, 0.0, 0}), options.background_rgb);  // 15 mm off the board's edge
}

TEST(SyntheticRgbdTest, TextureLayoutIsCentred) {
  const Board board;
  const SyntheticBoardOptions options;
  const cv::Mat texture = MakeBoardTexture(board, options);
  ASSERT_EQ(texture.size(), cv::Size(1600, 1600));
  // The marker spans columns 650 .. 949 (300 px): black border at both ends, white just outside.
  EXPECT_EQ(texture.at<cv::Vec3b>(800, 650)[0], 0);
  EXPECT_EQ(texture.at<cv::Vec3b>(800, 949)[0], 0);
  EXPECT_EQ(texture.at<cv::Vec3b>(800, 649)[0], 255);
  EXPECT_EQ(texture.at<cv::Vec3b>(800, 950)[0], 255);
  // Dot 1 at (R, 0): column 799.5 + 500.
  EXPECT_EQ(texture.at<cv::Vec3b>(800, 1300)[0], 0);
}

}  // namespace
}  // namespace rigidcal::vision::testing
