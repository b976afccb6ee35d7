#include "vision/report_image.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "calib/units.h"
#include "vision/images.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::vision {
namespace {

cv::Vec3b At(const cv::Mat& image, const Eigen::Vector2d& pixel) {
  return image.at<cv::Vec3b>(int(std::lround(pixel.y())), int(std::lround(pixel.x())));
}

class ReportImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    X_CW_ = testing::CameraLookingAtBoard(0.35, 25 * kRadPerDeg, 30 * kRadPerDeg, 0);
    frame_ = testing::RenderBoard(board_, camera_, X_CW_);
    estimate_ = EstimateCameraFromRgbd(frame_, camera_, board_);
    ASSERT_TRUE(estimate_.usable) << estimate_.reason;
  }
  Board board_;
  CameraIntrinsics camera_ = testing::D435ColourCamera();
  Eigen::Isometry3d X_CW_;
  RgbdImages frame_;
  CameraEstimate estimate_;
};

// What is drawn is where the geometry says: the dot rings around each generated dot, the marker
// outline through the detected corners, the aligned x axis in red from the marker centre.
TEST_F(ReportImageTest, DrawsTheDotsMarkerAndAxesWhereTheyProject) {
  const cv::Mat report = DrawCalibrationReport(frame_.color_rgb8, camera_, board_, estimate_);
  ASSERT_EQ(report.type(), CV_8UC3);
  ASSERT_EQ(report.size(), frame_.color_rgb8.size());
  const Eigen::Matrix3Xd p_CD = estimate_.marker.X_CM * board_.DotsInBoard();
  for (Eigen::Index i = 0; i < p_CD.cols(); ++i) {
    // The ring (radius 7 px, 2 px wide) passes 7 px left of the dot's centre.
    const Eigen::Vector2d centre = ProjectToPixel(camera_, p_CD.col(i));
    EXPECT_EQ(At(report, centre + Eigen::Vector2d(-7, 0)), cv::Vec3b(255, 0, 255))
        << "dot " << i + 1;
    // ... and the dot itself is left as it was (black), but for dot 1, where W's x axis ends.
    if (i > 0) {
      EXPECT_LT(At(report, centre)[0], 40) << "dot " << i + 1;
    }
  }
  const auto& corners = estimate_.marker.detection.corners_px;
  // A quarter along the right edge (its middle is on the x axis, drawn over the outline).
  const Eigen::Vector2d mid_edge = 0.75 * corners[1] + 0.25 * corners[2];
  const cv::Vec3b outline = At(report, mid_edge);
  EXPECT_EQ(outline[1], 255) << outline;
  // Halfway along the aligned x axis (one marker side long), thick and red; rendered in RGB order.
  const Eigen::Vector2d on_x = ProjectToPixel(
      camera_, estimate_.marker.X_CM * Eigen::Vector3d(board_.marker_size_m / 2, 0, 0));
  const cv::Vec3b x_axis = At(report, on_x);
  EXPECT_GT(x_axis[0], 200) << x_axis;
  EXPECT_LT(x_axis[2], 60) << x_axis;
  // The input is untouched.
  EXPECT_NE(cv::norm(report, frame_.color_rgb8, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(frame_.color_rgb8, testing::RenderBoard(board_, camera_, X_CW_).color_rgb8,
                     cv::NORM_INF),
            0.0);
}

TEST_F(ReportImageTest, UnusableEstimateIsDrawnAsText) {
  RgbdImages blank = frame_;
  blank.color_rgb8.setTo(cv::Scalar(100, 100, 100));
  const CameraEstimate failed = EstimateCameraFromRgbd(blank, camera_, board_);
  ASSERT_FALSE(failed.usable);
  const cv::Mat report = DrawCalibrationReport(blank.color_rgb8, camera_, board_, failed);
  // Text in the unusable colour somewhere in the top-left block, nothing else but the legend on
  // the bottom 20 rows.
  const cv::Mat top_left = report(cv::Rect(0, 0, 640, 60));
  cv::Mat red_mask;
  cv::inRange(top_left, cv::Scalar(200, 0, 0), cv::Scalar(255, 120, 120), red_mask);
  EXPECT_GT(cv::countNonZero(red_mask), 50);
  const cv::Rect middle(0, 100, 1280, 600);
  EXPECT_EQ(cv::norm(report(middle), blank.color_rgb8(middle), cv::NORM_INF), 0.0);
}

TEST_F(ReportImageTest, SavesAReadablePng) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "rigidcal_report_image_test.png";
  const cv::Mat report = DrawCalibrationReport(frame_.color_rgb8, camera_, board_, estimate_);
  SaveReportImage(file, report);
  if (const char* keep = std::getenv("RIGIDCAL_KEEP_REPORT_IMAGE")) SaveReportImage(keep, report);
  const cv::Mat read = ReadColorPng(file, camera_);
  EXPECT_EQ(cv::norm(read, report, cv::NORM_INF), 0.0);
  std::filesystem::remove(file);
  EXPECT_THROW(DrawCalibrationReport(cv::Mat(10, 10, CV_8UC3), camera_, board_, estimate_),
               std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::vision
