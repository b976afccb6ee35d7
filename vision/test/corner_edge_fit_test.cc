#include "vision/corner_edge_fit.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "vision/aruco_detection.h"

// The outline fit's geometry and refusals. Its accuracy on an ideal camera's and on MuJoCo's
// frames is measured in vision/test/aruco_detection_test.cc (CornerRefinementTest) and
// tests/stereo_end_to_end_test.cc.
namespace rigidcal::vision {
namespace {

std::array<Eigen::Vector2d, 4> Square(double x0, double y0, double side) {
  return {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x0 + side, y0),
          Eigen::Vector2d(x0 + side, y0 + side), Eigen::Vector2d(x0, y0 + side)};
}

TEST(CornerEdgeFitTest, PixelCoverageIsTheAreaInsideTheQuadrilateral) {
  // Pixel (10, 20) covers [9.5, 10.5] x [19.5, 20.5].
  EXPECT_DOUBLE_EQ(PixelCoverage(Square(0, 0, 100), 10, 20), 1.0);
  EXPECT_DOUBLE_EQ(PixelCoverage(Square(10, 0, 100), 10, 20), 0.5);
  EXPECT_DOUBLE_EQ(PixelCoverage(Square(10.25, 20.25, 100), 10, 20), 0.0625);
  EXPECT_DOUBLE_EQ(PixelCoverage(Square(30, 30, 10), 10, 20), 0.0);
  // A square turned 45 degrees about the pixel's centre, its corners 1 px from it, holds the whole
  // pixel (the pixel's corners lie on its edges); half as large, half the pixel.
  const std::array<Eigen::Vector2d, 4> diamond = {Eigen::Vector2d(10, 19), Eigen::Vector2d(11, 20),
                                                  Eigen::Vector2d(10, 21), Eigen::Vector2d(9, 20)};
  EXPECT_DOUBLE_EQ(PixelCoverage(diamond, 10, 20), 1.0);
  std::array<Eigen::Vector2d, 4> small = diamond;
  for (Eigen::Vector2d& p : small) p = Eigen::Vector2d(10, 20) + (p - Eigen::Vector2d(10, 20)) / 2;
  EXPECT_DOUBLE_EQ(PixelCoverage(small, 10, 20), 0.5);
}

// A black square drawn with exact pixel coverage is found where it was drawn, from a start half a
// pixel off.
TEST(CornerEdgeFitTest, ASquareDrawnByCoverageIsFoundExactly) {
  const std::array<Eigen::Vector2d, 4> truth = {
      Eigen::Vector2d(100.3, 80.7), Eigen::Vector2d(190.1, 84.2), Eigen::Vector2d(186.9, 173.6),
      Eigen::Vector2d(97.4, 170.2)};
  cv::Mat gray(256, 300, CV_8UC1);
  for (int v = 0; v < gray.rows; ++v) {
    for (int u = 0; u < gray.cols; ++u)
      gray.at<std::uint8_t>(v, u) =
          cv::saturate_cast<std::uint8_t>(240 - 220 * PixelCoverage(truth, u, v));
  }
  std::array<Eigen::Vector2d, 4> start = truth;
  for (int k = 0; k < 4; ++k) start[k] += Eigen::Vector2d(0.4 * (k % 2 ? 1 : -1), 0.3);
  const EdgeFitResult fit = FitMarkerOutline(gray, start);
  ASSERT_TRUE(fit.converged) << fit.reason;
  // The image's 8-bit rounding is all that is left: a few thousandths of a pixel.
  for (int k = 0; k < 4; ++k) EXPECT_LT((fit.corners_px[k] - truth[k]).norm(), 0.005) << k;
  EXPECT_NEAR(fit.white, 240, 0.5);
  EXPECT_NEAR(fit.black, 20, 0.5);
  EXPECT_LT(fit.residual_rms, 0.5);
}

TEST(CornerEdgeFitTest, RefusesWhatItCannotFit) {
  cv::Mat gray(100, 100, CV_8UC1, cv::Scalar(240));
  // Near the image's border.
  EXPECT_FALSE(FitMarkerOutline(gray, Square(1, 1, 50)).converged);
  // Not convex (two corners swapped).
  std::array<Eigen::Vector2d, 4> crossed = Square(20, 20, 50);
  std::swap(crossed[1], crossed[2]);
  const EdgeFitResult bowtie = FitMarkerOutline(gray, crossed);
  EXPECT_FALSE(bowtie.converged);
  EXPECT_NE(bowtie.reason.find("convex"), std::string::npos) << bowtie.reason;
  // No edges: a white image.
  const EdgeFitResult blank = FitMarkerOutline(gray, Square(20, 20, 50));
  EXPECT_FALSE(blank.converged);
  EXPECT_NE(blank.reason.find("contrast"), std::string::npos) << blank.reason;
  cv::Mat colour(100, 100, CV_8UC3);
  EXPECT_THROW(FitMarkerOutline(colour, Square(20, 20, 50)), std::invalid_argument);
  std::array<Eigen::Vector2d, 4> not_finite = Square(20, 20, 50);
  not_finite[2].x() = std::nan("");
  EXPECT_THROW(FitMarkerOutline(gray, not_finite), std::invalid_argument);
}

// The fit's edges are straight: a camera with distortion is refused, not fitted wrongly.
TEST(CornerEdgeFitTest, DetectMarkerRefusesItForADistortedCamera) {
  CameraIntrinsics camera;
  camera.camera_name = "distorted";
  camera.width = 100;
  camera.height = 100;
  camera.fx = camera.fy = 100;
  camera.cx = camera.cy = 49.5;
  camera.distortion = {0.1, 0, 0, 0, 0};
  cv::Mat rgb(100, 100, CV_8UC3, cv::Scalar(240, 240, 240));
  MarkerDetectionOptions options;
  options.corner_refinement = CornerRefinement::kEdgeFit;
  EXPECT_THROW(DetectMarker(rgb, camera, Board{}, options), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::vision
