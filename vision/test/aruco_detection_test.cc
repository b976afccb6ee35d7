#include "vision/aruco_detection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calib/camera_registration.h"
#include "calib/marker_pose_error.h"
#include "calib/test/testing.h"
#include "calib/units.h"
#include "vision/corner_edge_fit.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::vision {
namespace {

bool Contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

class ArucoDetectionTest : public ::testing::Test {
 protected:
  MarkerDetection DetectAt(double distance_m, double tilt_rad,
                           const testing::SyntheticBoardOptions& options = {}) {
    X_CW_ = testing::CameraLookingAtBoard(distance_m, tilt_rad, 20 * kRadPerDeg, 5 * kRadPerDeg);
    const RgbdImages frame = testing::RenderBoard(board_, camera_, X_CW_, options);
    return DetectMarker(frame.color_rgb8, camera_, board_);
  }
  Board board_;
  CameraIntrinsics camera_ = testing::D435ColourCamera();
  Eigen::Isometry3d X_CW_ = Eigen::Isometry3d::Identity();
};

// The corners come back in OpenCV's order, each within 0.3 px of the true corner's projection: the
// sub-pixel refinement on an anti-aliased edge is good to about 0.1 px; 0.3 px is 3 sigma.
TEST_F(ArucoDetectionTest, CornersAreTheMarkersInOpenCvOrder) {
  const MarkerDetection detection = DetectAt(0.35, 20 * kRadPerDeg);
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
  EXPECT_NEAR(detection.viewing_angle_rad, 20 * kRadPerDeg, 1 * kRadPerDeg);
  EXPECT_LT(detection.reprojection_rms_px, 0.3);
}

// The colour-only pose is the truth to within what four corners allow: the range from the apparent
// size (0.1 px of 79 px is 0.13 %, 0.45 mm at 0.35 m; 3 sigma 1.5 mm), the tilt to about a degree.
TEST_F(ArucoDetectionTest, ColourPoseIsNearTheTruth) {
  const MarkerDetection detection = DetectAt(0.35, 30 * kRadPerDeg);
  ASSERT_TRUE(detection.usable) << detection.reason;
  EXPECT_TRUE(
      rigidcal::testing::CompareTransforms(detection.X_CM, X_CW_, 1.0 * kRadPerDeg, 1.5e-3));
}

TEST_F(ArucoDetectionTest, NoMarkerIsNotFound) {
  testing::SyntheticBoardOptions options;
  options.draw_marker = false;
  const MarkerDetection detection = DetectAt(0.35, 20 * kRadPerDeg, options);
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
  const MarkerDetection detection = DetectAt(0.35, 20 * kRadPerDeg, options);
  EXPECT_FALSE(detection.found);
  EXPECT_EQ(detection.ids_seen, std::vector<int>{1});
  EXPECT_TRUE(Contains(detection.reason, "ids [1]")) << detection.reason;
  EXPECT_TRUE(Contains(detection.reason, "board's marker is id 0")) << detection.reason;
}

TEST_F(ArucoDetectionTest, WrongDictionarySaysWhichDictionaryHasMarkers) {
  testing::SyntheticBoardOptions options;
  options.drawn_dictionary = "DICT_6X6_250";
  const MarkerDetection detection = DetectAt(0.35, 20 * kRadPerDeg, options);
  EXPECT_FALSE(detection.found);
  EXPECT_TRUE(Contains(detection.reason, "no marker of DICT_4X4_50")) << detection.reason;
  EXPECT_TRUE(Contains(detection.reason, "DICT_6X6_250 ids [0]")) << detection.reason;
  EXPECT_TRUE(Contains(detection.reason, "aruco_dictionary")) << detection.reason;
}

// At 1 m the 30 mm marker spans 920 x 0.03 / 1 = 27.6 px, under the 30 px limit; it is still
// detected (its cells are 4.6 px), so the reason is its size, with the measured side.
TEST_F(ArucoDetectionTest, SmallMarkerIsTooSmall) {
  const MarkerDetection detection = DetectAt(1.0, 10 * kRadPerDeg);
  EXPECT_TRUE(detection.found);
  EXPECT_FALSE(detection.usable);
  EXPECT_LT(detection.min_side_px, 30);
  EXPECT_TRUE(Contains(detection.reason, "too small")) << detection.reason;
}

// At 68 degrees (over the 60 degree limit) and 0.3 m the marker's short side is still about
// 92 x cos(68) = 35 px, so it is detected and refused for the angle.
TEST_F(ArucoDetectionTest, ObliqueMarkerIsTooOblique) {
  const MarkerDetection detection = DetectAt(0.30, 68 * kRadPerDeg);
  EXPECT_TRUE(detection.found) << detection.reason;
  EXPECT_FALSE(detection.usable);
  EXPECT_NEAR(detection.viewing_angle_rad, 68 * kRadPerDeg, 2 * kRadPerDeg);
  EXPECT_TRUE(Contains(detection.reason, "too obliquely")) << detection.reason;
}

TEST_F(ArucoDetectionTest, DuplicateMarkerIsAmbiguous) {
  const RgbdImages frame =
      testing::RenderBoard(board_, camera_, testing::CameraLookingAtBoard(0.35, 0, 0, 0));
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
  EXPECT_TRUE(
      rigidcal::testing::CompareMatrices(p_MCorner.col(0), Eigen::Vector3d(-0.02, 0.02, 0), 0));
  EXPECT_TRUE(
      rigidcal::testing::CompareMatrices(p_MCorner.col(2), Eigen::Vector3d(0.02, -0.02, 0), 0));
  EXPECT_TRUE(
      rigidcal::testing::CompareMatrices(p_MCorner.rowwise().mean(), Eigen::Vector3d::Zero(), 0));
}

// An ideal camera: 640 x 480, f = 920 px, no distortion.
CameraIntrinsics IdealCamera() {
  CameraIntrinsics camera;
  camera.camera_name = "ideal";
  camera.width = 640;
  camera.height = 480;
  camera.fx = camera.fy = 920;
  camera.cx = 319.5;
  camera.cy = 239.5;
  camera.distortion = {0, 0, 0, 0, 0};
  return camera;
}

// One view of the board's marker on the ideal camera: the marker turned by theta against the
// pixel grid, its side side_px, its centre at `centre`, drawn by an exact pixel-area integral
// (16 x 16 samples per pixel, no texture filtering, no multisampling pattern, no gamma: what an
// ideal sensor without lens blur records) at the rendered frames' levels; and its true corners in
// OpenCV's order.
struct IdealView {
  cv::Mat rgb;
  std::array<Eigen::Vector2d, 4> truth;
  Eigen::Vector2d centre;
};

IdealView RenderIdealView(const CameraIntrinsics& camera, const Board& board, double theta,
                          double side_px, const Eigen::Vector2d& centre) {
  cv::Mat bits;  // 6 x 6 cells, the black border included; row 0 is the marker's top (+y in M)
  cv::aruco::drawMarker(
      cv::aruco::getPredefinedDictionary(ArucoDictionaryId(board.aruco_dictionary)),
      board.marker_id, 6, bits, 1);
  constexpr int kSamples = 16;
  constexpr double kWhite = 245, kBlack = 11;  // the rendered frames' levels
  const Eigen::Rotation2Dd turn(theta);
  // Marker coordinates (x right, y up, in cells from its centre) of an image point.
  auto cell_of = [&](const Eigen::Vector2d& p_px) {
    const Eigen::Vector2d m = turn.inverse() * (p_px - centre) / (side_px / 6);
    return Eigen::Vector2d(m.x(), -m.y());
  };
  cv::Mat grey(camera.height, camera.width, CV_8UC1, cv::Scalar(kWhite));
  const int reach = static_cast<int>(side_px * 0.75) + 2;
  for (int v = static_cast<int>(centre.y()) - reach; v <= centre.y() + reach; ++v) {
    for (int u = static_cast<int>(centre.x()) - reach; u <= centre.x() + reach; ++u) {
      double sum = 0;
      for (int a = 0; a < kSamples; ++a) {
        for (int b = 0; b < kSamples; ++b) {
          // Pixel (u, v) covers [u - 1/2, u + 1/2] x [v - 1/2, v + 1/2] (OpenCV's centres).
          const Eigen::Vector2d m = cell_of(
              Eigen::Vector2d(u - 0.5 + (a + 0.5) / kSamples, v - 0.5 + (b + 0.5) / kSamples));
          const int column = static_cast<int>(std::floor(m.x() + 3)),
                    row = static_cast<int>(std::floor(3 - m.y()));
          const bool black = column >= 0 && column < 6 && row >= 0 && row < 6 &&
                             bits.at<std::uint8_t>(row, column) == 0;
          sum += black ? kBlack : kWhite;
        }
      }
      grey.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(sum / (kSamples * kSamples));
    }
  }
  IdealView view;
  cv::cvtColor(grey, view.rgb, cv::COLOR_GRAY2RGB);
  view.centre = centre;
  const Eigen::Matrix<double, 3, 4> p_MCorner = MarkerCornersInMarker(1.0);
  for (int k = 0; k < 4; ++k) {
    view.truth[k] = centre + turn * (side_px * Eigen::Vector2d(p_MCorner(0, k), -p_MCorner(1, k)));
  }
  return view;
}

// The corner errors of a set of views: the mean inward error, the amplitude of the tangential
// error's -sin(4 theta) dependence on the marker's turn, the RMS of the error's norm.
class CornerErrors {
 public:
  void Add(const IdealView& view, const std::array<Eigen::Vector2d, 4>& found) {
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d& truth = view.truth[k];
      const Eigen::Vector2d error = found[k] - truth;
      const Eigen::Vector2d inward = (view.centre - truth).normalized();
      const Eigen::Vector2d tangential(-inward.y(), inward.x());  // +90 deg, x right, y down
      const Eigen::Vector2d edge = view.truth[(k + 1) % 4] - truth;
      double grid_turn = std::atan2(edge.y(), edge.x());
      while (grid_turn > std::numbers::pi / 4) grid_turn -= std::numbers::pi / 2;
      while (grid_turn <= -std::numbers::pi / 4) grid_turn += std::numbers::pi / 2;
      inward_sum_ += error.dot(inward);
      sin_tangential_ += -std::sin(4 * grid_turn) * error.dot(tangential);
      sin_sin_ += std::sin(4 * grid_turn) * std::sin(4 * grid_turn);
      squared_ += error.squaredNorm();
      ++corners_;
    }
  }
  int corners() const { return corners_; }
  double inward_px() const { return inward_sum_ / corners_; }
  double amplitude_px() const { return sin_tangential_ / sin_sin_; }
  double rms_px() const { return std::sqrt(squared_ / corners_); }

 private:
  double inward_sum_ = 0, sin_tangential_ = 0, sin_sin_ = 0, squared_ = 0;
  int corners_ = 0;
};

// Where the rendered cell's corner error comes from (docs/fast-mode.md: on MuJoCo's frames every
// corner cornerSubPix refines lies 0.122 px inside the true one on average, and along the outline
// by -0.204 sin(4 theta) px, theta the marker's turn against the pixel grid). Here the marker is
// drawn by an exact pixel-area integral (16 x 16 samples per pixel, no texture filtering, no
// multisampling pattern, no gamma: what an ideal sensor without lens blur records), at the
// rendered sides (60 to 95 px), turns and sub-pixel phases. The detector finds the same errors
// (measured: inward 0.119 px, amplitude 0.218 px; with 2 x 2 samples, as 4x multisampling, 0.130
// and 0.222 px): they are cornerSubPix's own on any pixel-integrating camera (its gradient
// condition on a corner rounded by the pixel's box, and its square window, which cuts the two
// edges unequally when the marker is turned), not the renderer's. The bound, 0.03 px on both, is
// the two measurements' difference (0.003 and 0.014 px) plus 3 standard errors of the means here
// (0.044 px sd over 240 corners: 0.009 px), rounded up; a renderer artefact of the size of the
// error itself would fail it.
//
// And the outline fit (vision/corner_edge_fit.h) on the same views, from cornerSubPix's corners. The
// ideal camera records exactly what the fit models, so all that is left is the image's 8-bit
// rounding (half a level in 234 of contrast per pixel, averaged over some 2000 pixels per edge):
// measured inward 0.0000 px, amplitude 0.0000 px, RMS 0.0011 px, against cornerSubPix's 0.119,
// 0.218 and 0.220 px. The bounds, 0.002 px on the biases and 0.003 px RMS, are that with margin; a
// fit that ignored the pixel's box or the corners' exclusion would leave tenths. On MuJoCo's frames
// (multisampling, texture filtering) it leaves 0.00 +- 0.03 px (`RIGIDCAL_CORNER_REFINEMENT=edge_fit
// build/sim/rigidcal_corner_error 4 1 noise-free 10`).
TEST(CornerRefinementTest, TheRenderedCornerErrorIsTheDetectorsOwnAndTheEdgeFitRemovesIt) {
  const CameraIntrinsics camera = IdealCamera();
  const Board board;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0, 1);
  CornerErrors subpix, fitted;
  for (int view = 0; view < 60; ++view) {
    const double theta = (-45 + 90 * uniform(rng)) * kRadPerDeg, side_px = 60 + 35 * uniform(rng);
    const Eigen::Vector2d centre(camera.cx + uniform(rng) - 0.5, camera.cy + uniform(rng) - 0.5);
    const IdealView ideal = RenderIdealView(camera, board, theta, side_px, centre);
    const MarkerDetection detection = DetectMarker(ideal.rgb, camera, board);
    ASSERT_TRUE(detection.found) << detection.reason;
    cv::Mat gray;
    cv::cvtColor(ideal.rgb, gray, cv::COLOR_RGB2GRAY);
    const EdgeFitResult fit = FitMarkerOutline(gray, detection.corners_px);
    ASSERT_TRUE(fit.converged) << fit.reason;
    subpix.Add(ideal, detection.corners_px);
    fitted.Add(ideal, fit.corners_px);
  }
  std::printf(
      "ideal camera, %d corners: cornerSubPix inward %.4f px, amplitude %.4f px, RMS %.4f "
      "px; edge fit inward %.4f px, amplitude %.4f px, RMS %.4f px\n",
      subpix.corners(), subpix.inward_px(), subpix.amplitude_px(), subpix.rms_px(),
      fitted.inward_px(), fitted.amplitude_px(), fitted.rms_px());
  EXPECT_NEAR(subpix.inward_px(), 0.122, 0.03);
  EXPECT_NEAR(subpix.amplitude_px(), 0.204, 0.03);
  EXPECT_LT(std::abs(fitted.inward_px()), 0.002);
  EXPECT_LT(std::abs(fitted.amplitude_px()), 0.002);
  EXPECT_LT(fitted.rms_px(), 0.003);
}

// The one-image pose's first-order error (calib/marker_pose_error.h) against a seeded Monte Carlo
// of this estimator (IPPE, then Levenberg-Marquardt) under Gaussian corner noise: 0.1 px on every
// coordinate (facts.md: sub-pixel corners at 0.05-0.1 px), 4000 trials, the endoscope's left eye
// and board at 120 mm, tilted 15 degrees. The RMS of a 3-D error over 4000 trials has a relative
// spread of at most 1 / sqrt(2 * 4000) = 1.1 % (one dominant component), and the estimator's
// curvature at 0.1 px adds about 1 %: 5 % is a bound that a wrong Jacobian (a parameter dropped, a
// lever arm off) far exceeds. Every trial must keep IPPE's right solution: 15 degrees of tilt is
// many times the tilt's error.
TEST(MarkerPoseErrorTest, PredictionMatchesTheEstimatorsMonteCarlo) {
  const CameraIntrinsics camera = rigidcal::testing::XiScope().left;
  const Board board = rigidcal::testing::EndoscopeBoard();
  const Eigen::Isometry3d X_CM = rigidcal::testing::EndoscopeMarkerAt120mm();
  constexpr double sigma_px = 0.1;
  const MarkerPosePrediction predicted = PredictMonocularMarkerError(X_CM, camera, board, sigma_px);
  const Eigen::Matrix<double, 3, 4> p_MQ = MarkerCornersInMarker(board.marker_size_m);
  std::array<Eigen::Vector2d, 4> exact;
  for (int k = 0; k < 4; ++k)
    exact[static_cast<size_t>(k)] = ProjectToPixel(camera, X_CM * p_MQ.col(k));
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, sigma_px);
  rigidcal::testing::MarkerPoseErrors errors(X_CM, board);
  constexpr int kTrials = 4000;
  for (int t = 0; t < kTrials; ++t) {
    std::array<Eigen::Vector2d, 4> noisy = exact;
    for (Eigen::Vector2d& corner : noisy) corner += Eigen::Vector2d(noise(rng), noise(rng));
    MarkerDetection e;
    EstimateMarkerPoseFromCorners(noisy, camera, board, MarkerDetectionOptions{}, &e);
    ASSERT_TRUE(e.usable) << e.reason;
    const double angle = Eigen::AngleAxisd(e.X_CM.linear() * X_CM.linear().transpose()).angle();
    ASSERT_LT(angle, 5 * kRadPerDeg) << "trial " << t << ": IPPE's other solution";
    errors.Add(e.X_CM);
  }
  const ::testing::AssertionResult match =
      errors.Match(predicted, 0.05, "one image at 120 mm, 0.1 px");
  std::printf("%s\n", match.message());
  EXPECT_TRUE(match);
}

// The chance that corner noise turns the one-image pose past face-on (PredictMirrorTiltChance)
// against a seeded Monte Carlo of this estimator: the endoscope's left eye and board at 120 mm on
// the optical axis, tilted by angles whose predicted chances are about 36, 16 and 2 % (the tilt's
// sigma is 0.7 degrees), 0.1 px Gaussian noise on every corner coordinate, 4000 trials each. A
// trial is past face-on when its normal lies on the mirror's side of the viewing ray. The count's
// binomial sd is at most sqrt(4000 * 0.36 * 0.64) = 30 (0.8 % of the trials; measured, the three
// are within 0.7 % of their predictions); the first-order model's curvature at these
// angles is not known in advance: the bound, 1.5 % of the trials plus 20 % of the prediction,
// fails a prediction off by a factor of 1.5, a wrong axis (the turn about v) or a sigma of the
// whole rotation instead of the tilt's.
TEST(MarkerPoseErrorTest, MirrorTiltChanceMatchesTheEstimatorsMonteCarlo) {
  const CameraIntrinsics camera = rigidcal::testing::XiScope().left;
  const Board board = rigidcal::testing::EndoscopeBoard();
  const Eigen::Matrix<double, 3, 4> p_MQ = MarkerCornersInMarker(board.marker_size_m);
  constexpr double sigma_px = 0.1;
  std::mt19937 rng(13);
  std::normal_distribution<double> noise(0.0, sigma_px);
  for (double degrees : {0.25, 0.7, 1.45}) {
    Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
    X_CM.linear() = (Eigen::AngleAxisd(degrees * kRadPerDeg, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    X_CM.translation() = Eigen::Vector3d(0, 0, 0.12);
    const double predicted = PredictMirrorTiltChance(X_CM, camera, board, sigma_px);
    const Eigen::Vector3d v = -X_CM.translation().normalized();
    const Eigen::Vector3d u = X_CM.linear().col(2).cross(v).normalized();
    std::array<Eigen::Vector2d, 4> exact;
    for (int k = 0; k < 4; ++k)
      exact[static_cast<size_t>(k)] = ProjectToPixel(camera, X_CM * p_MQ.col(k));
    constexpr int kTrials = 4000;
    int past = 0;
    for (int t = 0; t < kTrials; ++t) {
      std::array<Eigen::Vector2d, 4> noisy = exact;
      for (Eigen::Vector2d& corner : noisy) corner += Eigen::Vector2d(noise(rng), noise(rng));
      MarkerDetection e;
      EstimateMarkerPoseFromCorners(noisy, camera, board, MarkerDetectionOptions{}, &e);
      ASSERT_FALSE(e.reason.find("IPPE found no pose") != std::string::npos);
      const Eigen::Vector3d v_e = -e.X_CM.translation().normalized();
      if (e.X_CM.linear().col(2).cross(v_e).dot(u) < 0) ++past;
    }
    const double measured = static_cast<double>(past) / kTrials;
    std::printf("%.2f degrees from face-on: past it in %.4f of the trials, predicted %.4f\n",
                degrees, measured, predicted);
    EXPECT_NEAR(measured, predicted, 0.015 + 0.2 * predicted) << degrees << " degrees";
  }
  // Face-on either tilt is as likely.
  Eigen::Isometry3d face_on = Eigen::Isometry3d::Identity();
  face_on.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  face_on.translation() = Eigen::Vector3d(0, 0, 0.12);
  EXPECT_EQ(PredictMirrorTiltChance(face_on, camera, board, sigma_px), 0.5);
  EXPECT_THROW(PredictMirrorTiltChance(face_on, camera, board, 0), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::vision
