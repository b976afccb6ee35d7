#pragma once
// The camera side of the calibration (../shared/method.md, Step 2) from one RGB-D capture:
//   detect the marker (2.1) -> align it on the depth (2.2) -> generate the dots and the point above
//   (2.3) -> X_CW by Step 1's construction (2.4),
// with every diagnostic a person needs to judge the estimate. And, for the AX = XB baselines, the
// marker pose of a capture from the colour image alone, as those methods are used in practice, or
// with the depth alignment as an extra row.

#include <Eigen/Geometry>
#include <string>

#include "calib/board.h"
#include "calib/board_frame.h"
#include "calib/camera_model.h"
#include "vision/aruco_detection.h"
#include "vision/depth_alignment.h"
#include "vision/images.h"

namespace rigidcal::vision {

/// Where the marker pose comes from.
enum class MarkerPoseSource {
  kColourOnly,    ///< Step 2.1 alone: the four corners (the classic AX = XB input).
  kDepthAligned,  ///< Step 2.1 aligned on the depth image (Step 2.2).
};

/// "colour-only" or "depth-aligned".
std::string MarkerPoseSourceName(MarkerPoseSource source);

struct CameraPipelineOptions {
  MarkerDetectionOptions detection;
  AlignmentOptions alignment;
};

/// A marker pose with where it came from and what each stage reported.
struct MarkerPoseEstimate {
  bool usable = false;
  std::string reason;  ///< The first stage's reason that made it unusable; empty when usable.
  MarkerPoseSource source = MarkerPoseSource::kDepthAligned;
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();  ///< The pose to use (metres).
  MarkerDetection detection;  ///< Step 2.1; detection.X_CM is the colour-only pose.
  DepthAlignment alignment;   ///< Step 2.2; default (not usable, empty reason) if it did not run.
  bool alignment_ran = false;
};

/// One camera estimate of the board frame.
struct CameraEstimate {
  bool usable = false;
  std::string reason;  ///< Why it is not usable (first failing stage); empty when usable.
  Eigen::Isometry3d X_CW = Eigen::Isometry3d::Identity();  ///< The board frame in the camera.
  MarkerPoseEstimate marker;                               ///< Steps 2.1 and 2.2.
  BoardFrameEstimate board_frame;  ///< Steps 2.3 and 2.4 (board_frame.X_FW is X_CW).
};

/// Why `frame` is not a capture of `camera` that `source` can use (WhyColorImageInvalid, and
/// WhyDepthImageInvalid for kDepthAligned, which reads the depth), or empty.
std::string WhyFrameInvalid(const RgbdImages& frame, const CameraIntrinsics& camera,
                            MarkerPoseSource source);

/// The marker pose of one capture from `source`. For kColourOnly the depth image is not used and
/// may be empty. A frame that does not match the camera (type, size) and every degenerate input of
/// DetectMarker and AlignMarkerOnDepth come back with usable = false and the reason; throws
/// std::invalid_argument only for invalid intrinsics or board.
MarkerPoseEstimate EstimateMarkerPose(const RgbdImages& frame, const CameraIntrinsics& camera,
                                      const Board& board, MarkerPoseSource source,
                                      const CameraPipelineOptions& options = {});

/// Step 2 from one capture: X_CW through the marker pose of `source` (the method's is
/// kDepthAligned; kColourOnly is the comparison row). Usable only when every stage is. Errors as
/// EstimateMarkerPose.
CameraEstimate EstimateCameraFromRgbd(const RgbdImages& frame, const CameraIntrinsics& camera,
                                      const Board& board, const CameraPipelineOptions& options = {},
                                      MarkerPoseSource source = MarkerPoseSource::kDepthAligned);

/// The diagnostics of an estimate for a person, one item per line, in mm and degrees: marker found
/// or not (and the ids seen), corner reprojection RMS, side and viewing angle, depth valid fraction
/// in the board region, plane inliers and RMS, the correction the depth made to the marker pose,
/// and the reason when unusable. For the command line and the report image; it prints nothing.
std::string DescribeEstimate(const CameraEstimate& estimate);

}  // namespace rigidcal::vision
