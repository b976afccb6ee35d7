#include "vision/camera_pipeline.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calib/test/testing.h"
#include "calib/units.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::vision {
namespace {

bool Contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

// The points whose mapping the benchmarks depend on: the dots and the 9 ring locations (a 3 x 3
// grid 40 mm apart on the board), in W.
Eigen::Matrix3Xd CheckPoints(const Board& board) {
  const Eigen::Matrix3Xd dots = board.DotsInBoard();
  Eigen::Matrix3Xd points(3, dots.cols() + 9);
  points.leftCols(dots.cols()) = dots;
  Eigen::Index column = dots.cols();
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) points.col(column++) = Eigen::Vector3d(0.04 * i, 0.04 * j, 0);
  }
  return points;
}

// How far an estimate of the board frame (X_CW, or a marker pose X_CM, which is X_CW on this
// board) is from the truth: the largest distance between where it and the truth put a check point,
// the tilt (angle between the z axes), the range error along the true viewing ray, and the
// rotation about the board normal.
struct PoseErrors {
  double max_point_m = 0, tilt_rad = 0, range_m = 0, in_plane_rad = 0;
};

PoseErrors Errors(const Eigen::Isometry3d& X_CW_estimate, const Eigen::Isometry3d& X_CW_true,
                  const Board& board) {
  PoseErrors errors;
  const Eigen::Matrix3Xd p_WQ = CheckPoints(board);
  errors.max_point_m = ((X_CW_estimate * p_WQ) - (X_CW_true * p_WQ)).colwise().norm().maxCoeff();
  errors.tilt_rad = std::acos(
      std::clamp(X_CW_estimate.linear().col(2).dot(X_CW_true.linear().col(2)), -1.0, 1.0));
  errors.range_m = (X_CW_estimate.translation() - X_CW_true.translation())
                       .dot(X_CW_true.translation().normalized());
  const Eigen::Matrix3d R_error = X_CW_true.linear().transpose() * X_CW_estimate.linear();
  errors.in_plane_rad = std::atan2(R_error(1, 0), R_error(0, 0));
  return errors;
}

struct Viewpoint {
  double distance_m, tilt_deg, azimuth_deg, roll_deg;
};

// Working distances of the dVRK set-up (0.3 to 0.45 m: the 30 mm marker spans 61 to 92 px) and
// views up to 45 degrees off the board normal, from several sides, rolled.
const std::vector<Viewpoint> kViewpoints = {
    {0.30, 0, 0, 0},    {0.30, 20, 70, 15},  {0.30, 35, 200, -30}, {0.30, 45, 130, 5},
    {0.38, 0, 0, 90},   {0.38, 20, 0, 5},    {0.38, 35, 250, 40},  {0.38, 45, 70, -10},
    {0.45, 10, 300, 0}, {0.45, 20, 70, 180}, {0.45, 35, 0, 5},     {0.45, 45, 160, -60},
};

class CameraPipelineTest : public ::testing::Test {
 protected:
  Board board_;
  CameraIntrinsics camera_ = testing::D435ColourCamera();
};

// The "done when": on images it did not render itself, the pipeline recovers the camera
// pose so that every dot and ring location maps within 0.5 mm of the truth. What remains is the
// colour corners' error in the marker's in-plane rotation and position (the depth removes the
// tilt and range errors): a 0.1 px corner bias over a 61 px marker side at 0.45 m turns it by up
// to 0.2 degrees, 0.2 mm at the dots' 50 mm.
TEST_F(CameraPipelineTest, RecoversTheCameraPoseWithinHalfAMillimetre) {
  std::printf("%5s %5s %5s %5s | colour only: %8s %8s %8s %8s | depth aligned: %8s %8s %8s %8s\n",
              "m", "tilt", "az", "roll", "max mm", "tilt deg", "range mm", "inpl deg", "max mm",
              "tilt deg", "range mm", "inpl deg");
  PoseErrors worst_colour, worst_depth;
  for (const Viewpoint& view : kViewpoints) {
    const Eigen::Isometry3d X_CW =
        testing::CameraLookingAtBoard(view.distance_m, view.tilt_deg * kRadPerDeg,
                                      view.azimuth_deg * kRadPerDeg, view.roll_deg * kRadPerDeg);
    const RgbdImages frame = testing::RenderBoard(board_, camera_, X_CW);
    const CameraEstimate estimate = EstimateCameraFromRgbd(frame, camera_, board_);
    ASSERT_TRUE(estimate.usable) << estimate.reason;
    const PoseErrors colour = Errors(estimate.marker.detection.X_CM, X_CW, board_);
    const PoseErrors depth = Errors(estimate.X_CW, X_CW, board_);
    std::printf(
        "%5.2f %5.0f %5.0f %5.0f |              %8.3f %8.3f %8.3f %8.3f |                "
        "%8.3f %8.3f %8.3f %8.3f\n",
        view.distance_m, view.tilt_deg, view.azimuth_deg, view.roll_deg, colour.max_point_m * 1e3,
        colour.tilt_rad / kRadPerDeg, colour.range_m * 1e3, colour.in_plane_rad / kRadPerDeg,
        depth.max_point_m * 1e3, depth.tilt_rad / kRadPerDeg, depth.range_m * 1e3,
        depth.in_plane_rad / kRadPerDeg);
    EXPECT_LT(depth.max_point_m, 0.5e-3) << view.distance_m << " " << view.tilt_deg;
    // The depth plane is fitted to 40000 to 90000 points quantised to 1 mm. Were the rounding
    // errors independent its tilt would be good to 0.29 mm / (sqrt(40000) x 25 mm) = 0.003 degrees
    // and its range to 0.29 mm / 200; but on a tilted plane the rounding error is a sawtooth of the
    // depth, and the region spans only some tens of its 1 mm periods, so a partial period leaves a
    // bias of up to about (q / 2) / periods, a few hundredths of a mm across the region:
    // 0.05 degrees (0.04 mm over 50 mm) and 0.05 mm.
    EXPECT_LT(depth.tilt_rad, 0.05 * kRadPerDeg);
    EXPECT_LT(std::abs(depth.range_m), 0.05e-3);
    // X_CW by Step 1's construction is the aligned marker pose (M = W on this board).
    EXPECT_TRUE(
        rigidcal::testing::CompareTransforms(estimate.X_CW, estimate.marker.X_CM, 1e-9, 1e-9));
    for (PoseErrors* worst : {&worst_colour, &worst_depth}) {
      const PoseErrors& e = worst == &worst_colour ? colour : depth;
      worst->max_point_m = std::max(worst->max_point_m, e.max_point_m);
      worst->tilt_rad = std::max(worst->tilt_rad, e.tilt_rad);
      worst->range_m = std::max(worst->range_m, std::abs(e.range_m));
      worst->in_plane_rad = std::max(worst->in_plane_rad, std::abs(e.in_plane_rad));
    }
  }
  std::printf("worst colour-only: %.3f mm, tilt %.3f deg, range %.3f mm, in-plane %.3f deg\n",
              worst_colour.max_point_m * 1e3, worst_colour.tilt_rad / kRadPerDeg,
              worst_colour.range_m * 1e3, worst_colour.in_plane_rad / kRadPerDeg);
  std::printf("worst depth-aligned: %.3f mm, tilt %.3f deg, range %.3f mm, in-plane %.3f deg\n",
              worst_depth.max_point_m * 1e3, worst_depth.tilt_rad / kRadPerDeg,
              worst_depth.range_m * 1e3, worst_depth.in_plane_rad / kRadPerDeg);
  // The in-plane rotation is the colour pose's (the alignment keeps its x axis): the same error.
  EXPECT_NEAR(worst_depth.in_plane_rad, worst_colour.in_plane_rad, 0.01 * kRadPerDeg);
}

// The alternative corner refinement (see CornerRefinement): with the depth replacing the range,
// line fits to the outline turn the marker less than cornerSubPix does, and the recovery stays
// within 0.5 mm (measured: 0.20 mm worst over the 12 viewpoints, 0.35 mm with kSubpix).
TEST_F(CameraPipelineTest, ContourRefinementAlsoRecoversTheCameraPose) {
  CameraPipelineOptions options;
  options.detection.corner_refinement = CornerRefinement::kContour;
  for (size_t i = 1; i < kViewpoints.size(); i += 3) {
    const Viewpoint& view = kViewpoints[i];
    const Eigen::Isometry3d X_CW =
        testing::CameraLookingAtBoard(view.distance_m, view.tilt_deg * kRadPerDeg,
                                      view.azimuth_deg * kRadPerDeg, view.roll_deg * kRadPerDeg);
    const RgbdImages frame = testing::RenderBoard(board_, camera_, X_CW);
    const CameraEstimate estimate = EstimateCameraFromRgbd(frame, camera_, board_, options);
    ASSERT_TRUE(estimate.usable) << estimate.reason;
    EXPECT_LT(Errors(estimate.X_CW, X_CW, board_).max_point_m, 0.5e-3) << i;
  }
}

// With the D435's Gaussian depth noise (0.31 mm at 0.35 m, before the 1 mm quantisation) the
// plane is still fitted to ~65000 points: the noise moves its normal by about
// 0.42 mm / (sqrt(65000) x 27 mm) = 0.06 mrad (0.003 mm at the dots) and its range by
// 0.42 mm / 255 = 0.002 mm. So the bound stays 0.5 mm, and each noisy estimate is within
// 0.02 mm (about 6 sigma of the larger term) of the noise-free one.
TEST_F(CameraPipelineTest, D435DepthNoiseChangesTheEstimateByMicrometres) {
  for (const Viewpoint& view : {Viewpoint{0.35, 25, 40, 10}, Viewpoint{0.42, 40, 220, -20}}) {
    const Eigen::Isometry3d X_CW =
        testing::CameraLookingAtBoard(view.distance_m, view.tilt_deg * kRadPerDeg,
                                      view.azimuth_deg * kRadPerDeg, view.roll_deg * kRadPerDeg);
    testing::SyntheticBoardOptions options;
    const RgbdImages clean = testing::RenderBoard(board_, camera_, X_CW, options);
    const CameraEstimate reference = EstimateCameraFromRgbd(clean, camera_, board_);
    ASSERT_TRUE(reference.usable) << reference.reason;
    options.depth_noise = true;
    for (unsigned seed = 1; seed <= 4; ++seed) {
      options.seed = seed;
      RgbdImages noisy = clean;
      noisy.depth_mm = testing::RenderBoard(board_, camera_, X_CW, options).depth_mm;
      const CameraEstimate estimate = EstimateCameraFromRgbd(noisy, camera_, board_);
      ASSERT_TRUE(estimate.usable) << estimate.reason;
      EXPECT_LT(Errors(estimate.X_CW, X_CW, board_).max_point_m, 0.5e-3);
      EXPECT_LT(Errors(estimate.X_CW, reference.X_CW, board_).max_point_m, 0.02e-3);
      // The residual is what the model predicts: the plane RMS is near the reading RMS (a little
      // under: the perpendicular distance is the depth error times cos(tilt)).
      const DepthAlignment& alignment = estimate.marker.alignment;
      EXPECT_GT(alignment.plane_rms_m, 0.6 * alignment.expected_rms_m);
      EXPECT_LT(alignment.plane_rms_m, 1.1 * alignment.expected_rms_m);
    }
  }
}

// With distortion in camera.yaml, images rendered through it are undistorted by the detector's
// pose and the depth back-projection alike (a D435-like mild plumb_bob).
TEST_F(CameraPipelineTest, DistortionInTheIntrinsicsIsUsed) {
  CameraIntrinsics camera = camera_;
  camera.distortion = {0.08, -0.15, 0.0005, -0.0003, 0.05};
  const Eigen::Isometry3d X_CW =
      testing::CameraLookingAtBoard(0.35, 30 * kRadPerDeg, 60 * kRadPerDeg, 0,
                                    Eigen::Vector3d(0.03, -0.02, 0));  // off the image centre
  const RgbdImages frame = testing::RenderBoard(board_, camera, X_CW);
  const CameraEstimate estimate = EstimateCameraFromRgbd(frame, camera, board_);
  ASSERT_TRUE(estimate.usable) << estimate.reason;
  EXPECT_LT(Errors(estimate.X_CW, X_CW, board_).max_point_m, 0.5e-3);
}

// A D435 depth scale bias of 2 % (facts.md: within 2 % of distance) moves the depth plane by
// 0.02 x 350 = 7 mm along the ray, and with it the method's marker centre; keeping the colour
// range (MarkerCentre::kColourRange) leaves only the colour range error (up to 1.6 mm in the
// viewpoints above) while the plane's normal is unaffected by a scale about the camera centre.
TEST_F(CameraPipelineTest, DepthScaleBiasMovesTheMethodsCentreButNotTheColourRange) {
  const Eigen::Isometry3d X_CW =
      testing::CameraLookingAtBoard(0.35, 25 * kRadPerDeg, 40 * kRadPerDeg, 0);
  testing::SyntheticBoardOptions options;
  options.depth_scale = 1.02;
  const RgbdImages frame = testing::RenderBoard(board_, camera_, X_CW, options);
  CameraPipelineOptions pipeline;
  const CameraEstimate on_plane = EstimateCameraFromRgbd(frame, camera_, board_, pipeline);
  pipeline.alignment.centre = MarkerCentre::kColourRange;
  const CameraEstimate colour_range = EstimateCameraFromRgbd(frame, camera_, board_, pipeline);
  ASSERT_TRUE(on_plane.usable) << on_plane.reason;
  ASSERT_TRUE(colour_range.usable) << colour_range.reason;
  const PoseErrors plane_errors = Errors(on_plane.X_CW, X_CW, board_);
  const PoseErrors colour_errors = Errors(colour_range.X_CW, X_CW, board_);
  std::printf(
      "2%% depth scale bias: centre on the depth plane: range %.2f mm, max %.2f mm; colour "
      "range: range %.2f mm, max %.2f mm\n",
      plane_errors.range_m * 1e3, plane_errors.max_point_m * 1e3, colour_errors.range_m * 1e3,
      colour_errors.max_point_m * 1e3);
  EXPECT_NEAR(plane_errors.range_m, 0.02 * 0.35, 0.5e-3);
  EXPECT_LT(std::abs(colour_errors.range_m), 1.5e-3);
  EXPECT_LT(colour_errors.tilt_rad,
            0.05 * kRadPerDeg);  // the quantisation bias of the tilt test above
}

// For the AX = XB baselines: the colour-only pose needs no depth and is the detector's; the
// depth-aligned row is the alignment's.
TEST_F(CameraPipelineTest, MarkerPoseForHandEyeBaselines) {
  const Eigen::Isometry3d X_CW = testing::CameraLookingAtBoard(0.35, 20 * kRadPerDeg, 0, 0);
  RgbdImages frame = testing::RenderBoard(board_, camera_, X_CW);
  const MarkerPoseEstimate aligned =
      EstimateMarkerPose(frame, camera_, board_, MarkerPoseSource::kDepthAligned);
  ASSERT_TRUE(aligned.usable) << aligned.reason;
  EXPECT_TRUE(aligned.alignment_ran);
  EXPECT_TRUE(rigidcal::testing::CompareTransforms(aligned.X_CM, aligned.alignment.X_CM, 0, 0));
  frame.depth_mm = cv::Mat();
  const MarkerPoseEstimate colour =
      EstimateMarkerPose(frame, camera_, board_, MarkerPoseSource::kColourOnly);
  ASSERT_TRUE(colour.usable) << colour.reason;
  EXPECT_FALSE(colour.alignment_ran);
  EXPECT_TRUE(rigidcal::testing::CompareTransforms(colour.X_CM, colour.detection.X_CM, 0, 0));
  EXPECT_TRUE(rigidcal::testing::CompareTransforms(colour.X_CM, aligned.detection.X_CM, 0, 0));
  EXPECT_EQ(MarkerPoseSourceName(colour.source), "colour-only");
  // The camera estimate from the colour-only pose is the comparison row.
  const CameraEstimate estimate =
      EstimateCameraFromRgbd(frame, camera_, board_, {}, MarkerPoseSource::kColourOnly);
  ASSERT_TRUE(estimate.usable) << estimate.reason;
  EXPECT_LT(Errors(estimate.X_CW, X_CW, board_).max_point_m, 3e-3);
}

// Every bad input is a result with a reason, never an exception and never a silent estimate.
TEST_F(CameraPipelineTest, BadInputsAreUnusableWithTheReason) {
  const Eigen::Isometry3d X_CW =
      testing::CameraLookingAtBoard(0.35, 20 * kRadPerDeg, 30 * kRadPerDeg, 0);
  const RgbdImages good = testing::RenderBoard(board_, camera_, X_CW);
  auto reason_for = [&](const RgbdImages& frame, const Board& board) {
    const CameraEstimate estimate = EstimateCameraFromRgbd(frame, camera_, board);
    EXPECT_FALSE(estimate.usable);
    return estimate.reason;
  };
  RgbdImages frame = good;
  frame.color_rgb8 = cv::Mat(camera_.height, camera_.width, CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_TRUE(Contains(reason_for(frame, board_), "marker not found"));
  Board other_id = board_;
  other_id.marker_id = 3;
  EXPECT_TRUE(Contains(reason_for(good, other_id), "board's marker is id 3"));
  Board other_dictionary = board_;
  other_dictionary.aruco_dictionary = "DICT_5X5_50";
  EXPECT_TRUE(Contains(reason_for(good, other_dictionary), "DICT_4X4_50 ids [0]"));
  frame = good;
  frame.depth_mm.setTo(0);
  EXPECT_TRUE(Contains(reason_for(frame, board_), "too little valid depth"));
  frame = good;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> anywhere_mm(250, 450);
  for (auto it = frame.depth_mm.begin<uint16_t>(); it != frame.depth_mm.end<uint16_t>(); ++it) {
    *it = static_cast<uint16_t>(anywhere_mm(rng));
  }
  EXPECT_TRUE(Contains(reason_for(frame, board_), "implausible for the sensor"));
  frame = good;
  frame.depth_mm = cv::Mat();
  EXPECT_TRUE(Contains(reason_for(frame, board_), "depth image is empty"));
  frame = good;
  cv::resize(good.depth_mm, frame.depth_mm, cv::Size(640, 360), 0, 0, cv::INTER_NEAREST);
  EXPECT_TRUE(Contains(reason_for(frame, board_), "640 x 360"));
  frame = good;
  cv::cvtColor(good.color_rgb8, frame.color_rgb8, cv::COLOR_RGB2GRAY);
  EXPECT_TRUE(Contains(reason_for(frame, board_), "8-bit 1-channel"));
  frame = good;
  good.depth_mm.convertTo(frame.depth_mm, CV_32F);
  EXPECT_TRUE(Contains(reason_for(frame, board_), "32-bit float"));
  // Too small and too oblique come through from the detector.
  const RgbdImages far = testing::RenderBoard(
      board_, camera_, testing::CameraLookingAtBoard(1.0, 10 * kRadPerDeg, 0, 0));
  EXPECT_TRUE(Contains(reason_for(far, board_), "too small"));
  const RgbdImages oblique = testing::RenderBoard(
      board_, camera_,
      testing::CameraLookingAtBoard(0.3, 68 * kRadPerDeg, 20 * kRadPerDeg, 5 * kRadPerDeg));
  EXPECT_TRUE(Contains(reason_for(oblique, board_), "too obliquely"));
}

TEST_F(CameraPipelineTest, InvalidBoardOrIntrinsicsThrow) {
  const RgbdImages frame =
      testing::RenderBoard(board_, camera_, testing::CameraLookingAtBoard(0.35, 0, 0, 0));
  Board bad = board_;
  bad.dot_radius_m = 0;
  EXPECT_THROW(EstimateCameraFromRgbd(frame, camera_, bad), std::invalid_argument);
  CameraIntrinsics no_focal = camera_;
  no_focal.fx = 0;
  EXPECT_THROW(EstimateCameraFromRgbd(frame, no_focal, board_), std::invalid_argument);
}

TEST_F(CameraPipelineTest, DescriptionHasEveryDiagnostic) {
  const RgbdImages frame = testing::RenderBoard(
      board_, camera_, testing::CameraLookingAtBoard(0.35, 20 * kRadPerDeg, 0, 0));
  const std::string text = DescribeEstimate(EstimateCameraFromRgbd(frame, camera_, board_));
  for (const char* fragment :
       {"usable", "marker: found", "ids seen [0]", "reprojection RMS", "valid fraction", "inliers",
        "RMS", "depth correction", " mm", " deg", "X_CW"}) {
    EXPECT_TRUE(Contains(text, fragment)) << fragment << " not in\n" << text;
  }
  RgbdImages blank = frame;
  blank.color_rgb8.setTo(cv::Scalar(100, 100, 100));
  const std::string failed = DescribeEstimate(EstimateCameraFromRgbd(blank, camera_, board_));
  EXPECT_TRUE(Contains(failed, "NOT usable: marker not found")) << failed;
}

}  // namespace
}  // namespace rigidcal::vision
