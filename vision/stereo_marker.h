#pragma once
// Camera registration from the stereo endoscope's rectified pair, method (a) (calib/stereo_marker.h):
// the board's marker detected in each eye (vision/aruco_detection.h, sub-pixel corners), its
// corners triangulated, the board plane fitted to them and the marker pose built from it; and the
// joint fit of the pose to both eyes' corners (calib/stereo_pose.h) from the left eye's pose and
// the triangulated one.

#include <opencv2/core.hpp>
#include <string>

#include "calib/board.h"
#include "calib/stereo_marker.h"
#include "calib/stereo_pose.h"
#include "vision/aruco_detection.h"

namespace rigidcal::vision {

struct StereoMarkerResult {
  bool usable = false;
  std::string reason;  ///< Why not usable ("left eye: ...", "right eye: ...", or the stereo's).
  MarkerDetection left, right;  ///< Each eye's detection (its colour-only pose and checks).
  /// Why the eyes' corners cannot be used ("left eye: ..." or "right eye: ..."), for the
  /// triangulation and the joint fit alike; empty when both eyes have corners large enough.
  /// The one-image pose's own checks are not among them (see EstimateMarkerFromStereoImages).
  std::string eyes_reason;
  /// The predicted error of the left eye's pose alone (calib/marker_pose_error.h), for the same
  /// corner sigma; when the left eye's detection is usable, whatever the right's.
  MarkerPosePrediction left_predicted;
  StereoMarkerEstimate stereo;  ///< The triangulated marker (when both eyes found it).
  double stereo_viewing_angle_rad = MarkerDetection::kNaN;  ///< The triangulated pose's.
  /// The predicted error of the result (calib/stereo_marker.h's first-order propagation) for the
  /// corner sigma given to EstimateMarkerFromStereoImages.
  MarkerPosePrediction predicted;
  /// The pose fitted to both eyes' corners (when both eyes found the marker; usable or not, with
  /// its reason) and its predicted error for the same corner sigma (when usable).
  StereoPoseFit joint;
  MarkerPosePrediction joint_predicted;
  double joint_viewing_angle_rad = MarkerDetection::kNaN;  ///< The joint pose's.
  /// The starting pose the joint fit converged from: "left eye's pose", "triangulated pose", or
  /// "none" (no fit).
  std::string joint_start = "none";
};

/// The marker pose X_CM (in the left eye, C) from the rectified pair `left_rgb8`, `right_rgb8`
/// (CV_8UC3, RGB order, the left's size). Each eye is detected with its own intrinsics (the left's,
/// the right's cx) and `detection`'s options: a rectified pair has no distortion, so the outline
/// fit (CornerRefinement::kEdgeFit, the default here) applies. `corner_sigma_px` is the corner
/// error (1 sigma per coordinate) the prediction assumes.
///
/// The triangulation and the joint fit need each eye's corners (found, refined, the shortest side
/// at least `detection.min_side_px`), not each eye's one-image pose: that pose's checks (viewing
/// angle, reprojection) are the left eye's method's. A face-on marker's one-image pose can be
/// IPPE's mirror tilt, seen "at 171 degrees"; it must not refuse a pair whose triangulation is
/// fine. The viewing-angle limit applies to the triangulated and the joint pose instead.
///
/// A marker not found in an eye, or a stereo estimate that fails its checks, is a result with
/// usable = false and the reason; `usable` and `reason` are the triangulation's, `joint` says its
/// own. Throws std::invalid_argument for images of the wrong type or size, an invalid pair or
/// board.
StereoMarkerResult EstimateMarkerFromStereoImages(
    const cv::Mat& left_rgb8, const cv::Mat& right_rgb8, const RectifiedStereo& stereo,
    const Board& board, double corner_sigma_px,
    const MarkerDetectionOptions& detection = {.corner_refinement = CornerRefinement::kEdgeFit});

}  // namespace rigidcal::vision
