#pragma once
// The stereo endoscope's camera registration in the calibration job (scenarios/calibrate.h):
// method (a), the marker's corners triangulated from the rectified pair (vision/stereo_marker.h,
// calib/stereo_marker.h), as the camera method kCameraMethodStereo. A stereo dataset
// (dataset.yaml's camera_right) has no depth image: this method takes the place of the RGB-D
// methods for Step 2, and the paper's hand-eye chain (rigidcal, rigidcal_procrustes) goes through
// it. Method (c), the left eye alone (the marker's pose from its four corners), is measured beside
// it as kCameraMethodStereoLeft, and the pose fitted to both eyes' corners at once
// (calib/stereo_pose.h) as kCameraMethodStereoJoint.

#include <opencv2/core.hpp>
#include <optional>

#include "calib/stereo_marker.h"
#include "dataset/dataset.h"
#include "scenarios/calibrate.h"

namespace rigidcal::scenarios {

/// The corner error, 1 sigma per image coordinate, that the stereo method's predicted error
/// assumes: facts.md's upper figure for sub-pixel ArUco corners (0.05-0.1 px). The measured
/// counterpart is each result's `stereo_corner_sigma_from_rows_px` (the corners' row
/// disagreement between the rectified eyes over sqrt(2)).
inline constexpr double kStereoCornerSigmaPx = 0.1;

/// The left eye's method (kCameraMethodStereoLeft) refuses a pose whose tilt one image cannot
/// tell from its mirror's: when corners of kStereoCornerSigmaPx would turn it past face-on with
/// more than this chance (PredictMirrorTiltChance, calib/marker_pose_error.h). A wrong tilt turns
/// the board by twice its angle from face-on (6 degrees at 3, 3.7 mm at the endoscope board's
/// 35 mm dots). For the endoscope board at 120 mm (tilt sigma 0.7 degrees near face-on at
/// 0.1 px) 1 % refuses views within 1.6 degrees of face-on.
inline constexpr double kMaxMirrorTiltChance = 0.01;

/// The rectified pair of a stereo dataset (its camera and camera_right). Throws
/// std::invalid_argument for a dataset that is not a stereo one.
RectifiedStereo RectifiedStereoOf(const dataset::Dataset& dataset);

/// Capture `capture`'s marker measured from its two eyes' images `left_rgb8` and `right_rgb8`
/// (read by vision::ReadColorPng with each eye's intrinsics), each measurement with its
/// diagnostics and predicted errors (for kStereoCornerSigmaPx): by the pair (kCameraMethodStereo)
/// by the left eye alone (kCameraMethodStereoLeft) and by the joint fit (kCameraMethodStereoJoint).
/// `colour_only_X_CM` is the left eye's one-image pose under the checks the RGB-D camera's
/// colour-only pose has (not the mirror-tilt one), which the AX = XB baselines use on both cameras.
///
/// On a board with the ChArUco pattern `pair` is kCameraMethodStereoCharuco's measurement (the
/// patch's corners triangulated), `left` and `joint` the left eye's pose of the patch and the
/// pose fitted to both eyes' corners of it (vision/stereo_charuco.h), and `colour_only_X_CM` the
/// left eye's pose of the patch.
struct StereoCaptureMeasurements {
  CameraMeasurement pair, left, joint;
  std::optional<Eigen::Isometry3d> colour_only_X_CM;
};
StereoCaptureMeasurements MeasureStereoCapture(const dataset::Dataset& dataset,
                                               const dataset::Capture& capture,
                                               const cv::Mat& left_rgb8, const cv::Mat& right_rgb8);

/// The measurement of a single marker's camera `method` on a board with a ChArUco patch: not
/// measured, the reason naming the board and kCameraMethodStereoCharuco.
CameraMeasurement RefusedOnPatch(const std::string& method, const dataset::Capture& capture);

}  // namespace rigidcal::scenarios
