#pragma once
// Camera registration from the stereo endoscope's rectified pair on a board whose centre carries a
// ChArUco patch (calib/board.h), the ChArUco variant of method (a) (calib/stereo_target.h): the
// patch's chessboard corners found in each eye (vision/charuco_detection.h: the markers, then
// every saddle refined by cornerSubPix), matched by their ids, triangulated, the plane and the
// in-plane fit of their printed layout giving the marker frame M; and, as for the single marker
// (vision/stereo_marker.h), the left eye's pose alone and the pose fitted to both eyes' corners
// at once (calib/stereo_pose.h's FitPoseToStereoPoints).

#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "calib/board.h"
#include "calib/marker_pose_error.h"
#include "calib/stereo_pose.h"
#include "calib/stereo_target.h"
#include "vision/charuco_detection.h"

namespace rigidcal::vision {

struct StereoPatchResult {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool usable = false;
  std::string reason;  ///< Why not usable ("left eye: ...", "right eye: ..." or the stereo's).
  CharucoDetection left, right;  ///< Each eye's detection (its one-image pose and checks).
  int corners_matched = 0;       ///< Chessboard corners both eyes found.
  /// The left eye's one-image pose of the patch as M (X_CT X_TM; solvePnP on its corners), when
  /// that eye's detection is usable: what the AX = XB baselines take from each capture.
  std::optional<Eigen::Isometry3d> left_X_CM;
  MarkerPosePrediction left_predicted;  ///< Its predicted error (the left eye's corners alone).
  StereoTargetEstimate stereo;          ///< The triangulated patch (both eyes found it).
  double viewing_angle_rad = kNaN;      ///< The triangulated pose's.
  MarkerPosePrediction predicted;       ///< For the corner sigma given, when usable.
  /// The pose fitted to both eyes' matched corners from the left eye's pose and the triangulated
  /// one (when both eyes found corners; usable or not, with its reason), its viewing angle, its
  /// predicted error (when usable) and the start it converged from ("left eye's pose",
  /// "triangulated pose" or "none").
  StereoPoseFit joint;
  double joint_viewing_angle_rad = kNaN;
  MarkerPosePrediction joint_predicted;
  std::string joint_start = "none";
};

/// M in the left eye (C) from the rectified pair `left_rgb8`, `right_rgb8` (CV_8UC3, RGB, the
/// left's size) of a board with the ChArUco pattern. Each eye is detected with its own intrinsics
/// (the left's, the right's cx). `corner_sigma_px` is the corner error (1 sigma per coordinate)
/// the prediction assumes. A patch not found in an eye, too few corners in both, or an estimate
/// that fails its checks (calib/stereo_target.h; the viewing angle within `max_viewing_angle_rad`)
/// is a result with usable = false and the reason. Throws std::invalid_argument for images of the
/// wrong type or size, an invalid pair, or a board without the ChArUco pattern.
StereoPatchResult EstimatePatchFromStereoImages(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                                                const RectifiedStereo& stereo, const Board& board,
                                                double corner_sigma_px,
                                                double max_viewing_angle_rad);

}  // namespace rigidcal::vision
