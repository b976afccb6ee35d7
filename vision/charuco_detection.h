#pragma once
// The ChArUco target of the practitioner's AX = XB baseline (calib/charuco_target.h) in the colour
// image: OpenCV 4.6's aruco::detectMarkers, then aruco::interpolateCornersCharuco with the
// intrinsics (the chessboard corners predicted from the markers' pose and refined by cornerSubPix),
// and the target's pose X_CT from the corners (solvePnP, Levenberg-Marquardt on the reprojection
// error), as a lab runs it.

#include <Eigen/Geometry>
#include <limits>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calib/camera_model.h"
#include "calib/charuco_target.h"

namespace rigidcal::vision {

struct CharucoDetectionOptions {
  /// A pose from fewer corners is not trusted: 6 corners (12 coordinates for 6 unknowns) over a
  /// target seen whole is the least OpenCV's own ChArUco pose needs with a margin (it asks for 4).
  int min_corners = 6;
  /// The corners must fit the flat target this well (RMS over all coordinates): a printed target
  /// seen by a calibrated camera fits to about 0.1 px (see aruco_detection.h).
  double max_reprojection_rms_px = 1.5;
};

struct CharucoDetection {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool usable = false;
  std::string reason;    ///< Why not usable; empty when it is.
  int markers_seen = 0;  ///< Markers of the target's dictionary found.
  std::vector<int> ids;  ///< Chessboard corner ids found (calib/charuco_target.h), ascending.
  Eigen::Matrix2Xd corners_px;  ///< Column k: where corner ids[k] is, pixels.
  Eigen::Isometry3d X_CT = Eigen::Isometry3d::Identity();  ///< The target in the camera.
  double reprojection_rms_px = kNaN;
};

/// Detects the target in `color_rgb8` (CV_8UC3, RGB, the camera's size) and estimates X_CT.
/// A target not found, too few corners or a poor fit is usable = false with the reason. Throws
/// std::invalid_argument for an image of the wrong type or size, invalid intrinsics or target, or
/// an unknown dictionary.
CharucoDetection DetectCharuco(const cv::Mat& color_rgb8, const CameraIntrinsics& camera,
                               const CharucoTarget& target,
                               const CharucoDetectionOptions& options = {});

/// DetectCharuco's second half: X_CT from corners (ids, pixels) and every check, into `detection`
/// (ids, corners_px, X_CT, reprojection_rms_px, usable, reason). The fast mode's analytic sensor
/// model calls it on projected corners plus noise, so that both solve the pose alike.
void EstimateCharucoPoseFromCorners(const std::vector<int>& ids, const Eigen::Matrix2Xd& corners_px,
                                    const CameraIntrinsics& camera, const CharucoTarget& target,
                                    const CharucoDetectionOptions& options,
                                    CharucoDetection* detection);

/// The target as OpenCV 4.6 draws it (CharucoBoard::draw), `px_per_square` pixels a square with a
/// white margin of `margin_px` all round, RGB. The chessboard's outer corner at the image's top
/// left is T's origin, T's y pointing down the drawing (calib/charuco_target.h).
cv::Mat CharucoTargetImage(const CharucoTarget& target, int px_per_square, int margin_px);

/// OpenCV 4.6's own chessboard corners of the target (CharucoBoard::chessboardCorners), 3 x n
/// metres: for the test that keeps CharucoTarget::CornersInTarget equal to them.
Eigen::Matrix3Xd OpenCvCharucoCorners(const CharucoTarget& target);

}  // namespace rigidcal::vision
