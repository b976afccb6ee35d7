#include "vision/aruco_detection.h"

#include <gtest/gtest.h>

#include <numbers>

#include "calib/test/testing.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::vision {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

bool Contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

class ArucoDetectionTest : public ::testing::Test {
 protected:
  MarkerDetection DetectAt(double distance_m, double tilt_rad,
                           const testing::SyntheticBoardOptions& options = {}) {
    X_CW_ = testing::CameraLookingAtBoard(distance_m, tilt_rad, 20 * kDeg, 5 * kDeg);
    const RgbdFrame frame = testing::RenderBoard(board_, camera_, X_CW_, options);
    return DetectMarker(frame.color_rgb8, camera_, board_);
  }
  Board board_;
  CameraIntrinsics camera_ = testing::D435ColourCamera();
  Eigen::Isometry3d X_CW_ = Eigen::Isometry3d::Identity();
};

// The corners come back in OpenCV's order, each within 0.3 px of the true corner's projection: the
// sub-pixel refinement on an anti-aliased edge is good to about 0.1 px; 0.3 px is 3 sigma.
TEST_F(ArucoDetectionTest, CornersAreTheMarkersInOpenCvOrder) {
  const MarkerDetection detection = DetectAt(0.35, 20 * kDeg);
  ASSERT_TRUE(detection.usable) << detection.reason;
  EXPECT_TRUE(detection.found);
  EXPECT_EQ(detection.ids_seen, std::vector<int>{0});
  const Eigen::Matrix<double, 3, 4> p_MCorner = MarkerCornersInMarker(board_.marker_size_m);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d truth = ProjectToPixel(camera_, X_CW_ * p_MCorner.col(k));  // M = W
    EXPECT_LT((detection.corners_px[size_t(k)] - truth).norm(), 0.3) << "corner " << k;
  }
  // A 30 mm marker at 0.35 m, fx 920: about 79 px a side, foreshortened by the 20 degree tilt.
  EXPECT_NEAR(detection.min_side_px, 920 * 0.03 / 0.35, 8);
  EXPECT_NEAR(detection.viewing_angle_rad, 20 * kDeg, 1 * kDeg);
  EXPECT_LT(detection.reprojection_rms_px, 0.3);
}

// The colour-only pose is the truth to within what four corners allow: the range from the apparent
// size (0.1 px of 79 px is 0.13 %, 0.45 mm at 0.35 m; 3 sigma 1.5 mm), the tilt to about a degree.
TEST_F(ArucoDetectionTest, ColourPoseIsNearTheTruth) {
  const MarkerDetection detection = DetectAt(0.35, 30 * kDeg);
  ASSERT_TRUE(detection.usable) << detection.reason;
  EXPECT_TRUE(rigidcal::testing::CompareTransforms(detection.X_CM, X_CW_, 1.0 * kDeg, 1.5e-3));
}

TEST_F(ArucoDetectionTest, NoMarkerIsNotFound) {
  testing::SyntheticBoardOptions options;
  options.draw_marker = false;
  const MarkerDetection detection = DetectAt(0.35, 20 * kDeg, options);
  EXPECT_FALSE(detection.found);
  EXPECT_FALSE(detection.usable);
  EXPECT_TRUE(Contains(detection.reason, "marker not found")) << detection.reason;
  EXPECT_TRUE(Contains(detection.reason, "DICT_4X4_50")) << detection.reason;
  EXPECT_TRUE(detection.ids_seen.empty());
  // A blank image too.
  const cv::Mat blank(camera_.height, camera_.width, CV_8UC3, cv::Scalar(200, 200, 200));
  EXPECT_TRUE(Contains(DetectMarker(blank, camera_, board_).reason, "marker not found"));
}

TEST_F(ArucoDetectionTest, WrongIdSaysWhichIdsWereSeen) {
  testing::SyntheticBoardOptions options;
  options.drawn_marker_id = 1;
  const MarkerDetection detection = DetectAt(0.35, 20 * kDeg, options);
  EXPECT_FALSE(detection.found);
  EXPECT_EQ(detection.ids_seen, std::vector<int>{1});
  EXPECT_TRUE(Contains(detection.reason, "ids [1]")) << detection.reason;
  EXPECT_TRUE(Contains(detection.reason, "board's marker is id 0")) << detection.reason;
}

TEST_F(ArucoDetectionTest, WrongDictionarySaysWhichDictionaryHasMarkers) {
  testing::SyntheticBoardOptions options;
  options.drawn_dictionary = "DICT_6X6_250";
  const MarkerDetection detection = DetectAt(0.35, 20 * kDeg, options);
  EXPECT_FALSE(detection.found);
  EXPECT_TRUE(Contains(detection.reason, "no marker of DICT_4X4_50")) << detection.reason;
  EXPECT_TRUE(Contains(detection.reason, "DICT_6X6_250 ids [0]")) << detection.reason;
  EXPECT_TRUE(Contains(detection.reason, "aruco_dictionary")) << detection.reason;
}

// At 1 m the 30 mm marker spans 920 x 0.03 / 1 = 27.6 px, under the 30 px limit; it is still
// detected (its cells are 4.6 px), so the reason is its size, with the measured side.
TEST_F(ArucoDetectionTest, SmallMarkerIsTooSmall) {
  const MarkerDetection detection = DetectAt(1.0, 10 * kDeg);
  EXPECT_TRUE(detection.found);
  EXPECT_FALSE(detection.usable);
  EXPECT_LT(detection.min_side_px, 30);
  EXPECT_TRUE(Contains(detection.reason, "too small")) << detection.reason;
}

// At 68 degrees (over the 60 degree limit) and 0.3 m the marker's short side is still about
// 92 x cos(68) = 35 px, so it is detected and refused for the angle.
TEST_F(ArucoDetectionTest, ObliqueMarkerIsTooOblique) {
  const MarkerDetection detection = DetectAt(0.30, 68 * kDeg);
  EXPECT_TRUE(detection.found) << detection.reason;
  EXPECT_FALSE(detection.usable);
  EXPECT_NEAR(detection.viewing_angle_rad, 68 * kDeg, 2 * kDeg);
  EXPECT_TRUE(Contains(detection.reason, "too obliquely")) << detection.reason;
}

TEST_F(ArucoDetectionTest, DuplicateMarkerIsAmbiguous) {
  const RgbdFrame frame = testing::RenderBoard(
      board_, camera_, testing::CameraLookingAtBoard(0.35, 0, 0, 0));
  // The marker (79 px) with 20 px of white board around it, pasted a second time onto the
  // background at the left.
  cv::Mat twice = frame.color_rgb8.clone();
  frame.color_rgb8(cv::Rect(580, 300, 120, 120)).copyTo(twice(cv::Rect(100, 300, 120, 120)));
  const MarkerDetection detection = DetectMarker(twice, camera_, board_);
  EXPECT_FALSE(detection.usable);
  EXPECT_TRUE(Contains(detection.reason, "seen 2 times")) << detection.reason;
}

TEST_F(ArucoDetectionTest, PreconditionsThrow) {
  const cv::Mat small(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_THROW(DetectMarker(small, camera_, board_), std::invalid_argument);
  const cv::Mat grey(camera_.height, camera_.width, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(DetectMarker(grey, camera_, board_), std::invalid_argument);
  Board unknown = board_;
  unknown.aruco_dictionary = "DICT_9X9_1";
  const cv::Mat blank(camera_.height, camera_.width, CV_8UC3, cv::Scalar(200, 200, 200));
  EXPECT_THROW(DetectMarker(blank, camera_, unknown), std::invalid_argument);
}

TEST(ArucoDictionaryTest, NamesMapToOpenCvsEnum) {
  EXPECT_EQ(ArucoDictionaryId("DICT_4X4_50"), 0);
  EXPECT_EQ(ArucoDictionaryId("DICT_6X6_250"), 10);
  EXPECT_EQ(ArucoDictionaryId("DICT_APRILTAG_36h11"), 20);
  EXPECT_EQ(ArucoDictionaryNames().size(), 21u);
  try {
    ArucoDictionaryId("DICT_4x4_50");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "DICT_4X4_50")) << e.what();
  }
}

TEST(MarkerCornersTest, OpenCvOrderAndCentre) {
  const Eigen::Matrix<double, 3, 4> p_MCorner = MarkerCornersInMarker(0.04);
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(p_MCorner.col(0), Eigen::Vector3d(-0.02, 0.02, 0), 0));
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(p_MCorner.col(2), Eigen::Vector3d(0.02, -0.02, 0), 0));
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(p_MCorner.rowwise().mean(), Eigen::Vector3d::Zero(), 0));
}

}  // namespace
}  // namespace rigidcal::vision
