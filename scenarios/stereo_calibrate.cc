#include "scenarios/stereo_calibrate.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "calib/marker_pose_error.h"
#include "calib/units.h"
#include "vision/aruco_detection.h"
#include "vision/stereo_charuco.h"
#include "vision/stereo_marker.h"

namespace rigidcal::scenarios {

RectifiedStereo RectifiedStereoOf(const dataset::Dataset& dataset) {
  if (!dataset.camera || !dataset.camera_right)
    throw std::invalid_argument("RectifiedStereoOf: the dataset has no stereo camera");
  RectifiedStereo stereo;
  stereo.left = *dataset.camera;
  stereo.right_cx_px = dataset.camera_right->camera.cx;
  stereo.baseline_m = dataset.camera_right->baseline_m;
  return stereo;
}

namespace {

// The predicted error's diagnostics, for kStereoCornerSigmaPx per corner coordinate.
void AddPrediction(const MarkerPosePrediction& predicted, dataset::Diagnostics* diagnostics) {
  diagnostics->insert(diagnostics->end(),
                      {{"predicted_corner_sigma_px", kStereoCornerSigmaPx},
                       {"predicted_centre_mm", predicted.centre_m * kMmPerM},
                       {"predicted_rotation_deg", predicted.rotation_rad * kDegPerRad},
                       {"predicted_dots_mm", predicted.dots_m * kMmPerM}});
}

}  // namespace

CameraMeasurement RefusedOnPatch(const std::string& method, const dataset::Capture& capture) {
  CameraMeasurement refused;
  refused.method = method;
  refused.source = "images: the board's single ArUco marker";
  refused.reason = "capture " + std::to_string(capture.id) +
                   ": the board carries a ChArUco patch (board.pattern: charuco), not the single "
                   "marker this method reads: use " +
                   kCameraMethodStereoCharuco;
  return refused;
}

namespace {

// MeasureStereoCapture on a board with a ChArUco patch.
StereoCaptureMeasurements MeasurePatchCapture(const dataset::Dataset& dataset,
                                              const dataset::Capture& capture,
                                              const cv::Mat& left_rgb8, const cv::Mat& right_rgb8) {
  const vision::StereoPatchResult result = vision::EstimatePatchFromStereoImages(
      left_rgb8, right_rgb8, RectifiedStereoOf(dataset), dataset.board, kStereoCornerSigmaPx,
      vision::MarkerDetectionOptions{}.max_viewing_angle_rad);
  const std::string where = "capture " + std::to_string(capture.id) + " (" + capture.color_file;
  StereoCaptureMeasurements out;
  out.colour_only_X_CM = result.left_X_CM;
  // The left eye alone: the patch's pose from its corners (solvePnP). No mirror-tilt refusal as
  // the single marker's: its rule is for a square's four corners, and 25 corners over 30 mm tell
  // the tilts apart (tests/stereo_end_to_end_test.cc measures it face-on).
  CameraMeasurement& left = out.left;
  left.method = kCameraMethodStereoLeft;
  left.source =
      "images: the left eye's pose of the ChArUco patch alone (IPPE refined on its corners' "
      "reprojection error)";
  const double left_angle = result.left_X_CM ? vision::ViewingAngleRad(*result.left_X_CM)
                                             : vision::StereoPatchResult::kNaN;
  left.diagnostics = {{"patch_corners", static_cast<int>(result.left.ids.size())},
                      {"corner_reprojection_rms_px", result.left.reprojection_rms_px},
                      {"viewing_angle_deg", left_angle * kDegPerRad}};
  AddPrediction(result.left_predicted, &left.diagnostics);
  if (!result.left_X_CM) {
    left.reason = where + "): " + result.left.reason;
  } else if (const std::string oblique =
                 vision::WhyTooOblique(left_angle, vision::MarkerDetectionOptions{});
             !oblique.empty()) {
    left.reason = where + "): " + oblique;
  } else {
    left.X_CM = result.left_X_CM;
  }
  CameraMeasurement& joint = out.joint;
  joint.method = kCameraMethodStereoJoint;
  joint.source =
      "images: the ChArUco patch's pose fitted to both eyes' corners at once (Levenberg-Marquardt "
      "on their reprojection errors, from the left eye's pose and the triangulated one)";
  const StereoPoseFit& j = result.joint;
  joint.diagnostics = {{"patch_corners_matched", result.corners_matched},
                       {"stereo_reprojection_rms_px", j.reprojection_rms_px},
                       {"stereo_reprojection_left_rms_px", j.left_rms_px},
                       {"stereo_reprojection_right_rms_px", j.right_rms_px},
                       {"stereo_epipolar_rms_px", j.epipolar_rms_px},
                       {"viewing_angle_deg", result.joint_viewing_angle_rad * kDegPerRad},
                       {"fit_iterations", j.iterations},
                       {"fit_start", result.joint_start}};
  AddPrediction(result.joint_predicted, &joint.diagnostics);
  if (j.usable) {
    joint.X_CM = j.X_CM;
  } else {
    joint.reason = where + ", " + capture.right_file + "): " +
                   (result.left.ids.empty() || result.right.ids.empty() ? result.reason : j.reason);
  }
  CameraMeasurement& pair = out.pair;
  pair.method = kCameraMethodStereoCharuco;
  pair.source =
      "images: the ChArUco patch's chessboard corners triangulated from the rectified stereo "
      "pair, the plane and the in-plane fit of their layout";
  const StereoTargetEstimate& s = result.stereo;
  pair.diagnostics = {{"patch_corners_left", static_cast<int>(result.left.ids.size())},
                      {"patch_corners_right", static_cast<int>(result.right.ids.size())},
                      {"patch_corners_matched", result.corners_matched},
                      {"patch_markers_left", result.left.markers_seen},
                      {"patch_markers_right", result.right.markers_seen},
                      {"corner_reprojection_rms_px", result.left.reprojection_rms_px},
                      {"viewing_angle_deg", result.viewing_angle_rad * kDegPerRad},
                      {"stereo_depth_mm", s.depth_m * kMmPerM},
                      {"stereo_min_disparity_px", s.min_disparity_px},
                      {"stereo_epipolar_rms_px", s.epipolar_rms_px},
                      {"stereo_corner_sigma_from_rows_px", s.epipolar_rms_px / std::sqrt(2.0)},
                      {"stereo_plane_rms_mm", s.plane_rms_m * kMmPerM},
                      {"stereo_fit_rms_mm", s.fit_rms_m * kMmPerM},
                      {"stereo_depth_sigma_per_px_mm", s.depth_sigma_per_px_m * kMmPerM}};
  AddPrediction(result.predicted, &pair.diagnostics);
  if (result.usable) {
    pair.X_CM = s.X_CM;
  } else {
    pair.reason = where + ", " + capture.right_file + "): " + result.reason;
  }
  return out;
}

}  // namespace

StereoCaptureMeasurements MeasureStereoCapture(const dataset::Dataset& dataset,
                                               const dataset::Capture& capture,
                                               const cv::Mat& left_rgb8,
                                               const cv::Mat& right_rgb8) {
  if (dataset.board.pattern == BoardPattern::kCharuco)
    return MeasurePatchCapture(dataset, capture, left_rgb8, right_rgb8);
  const vision::StereoMarkerResult result = vision::EstimateMarkerFromStereoImages(
      left_rgb8, right_rgb8, RectifiedStereoOf(dataset), dataset.board, kStereoCornerSigmaPx);
  const std::string where = "capture " + std::to_string(capture.id) + " (" + capture.color_file;
  StereoCaptureMeasurements out;
  const vision::MarkerDetection& l = result.left;
  const double mirror_chance =
      l.usable
          ? PredictMirrorTiltChance(l.X_CM, *dataset.camera, dataset.board, kStereoCornerSigmaPx)
          : std::numeric_limits<double>::quiet_NaN();
  CameraMeasurement& left = out.left;
  left.method = kCameraMethodStereoLeft;
  left.source =
      "images: the left eye's marker pose alone (IPPE refined on its corners' reprojection error)";
  left.diagnostics = {{"marker_found", l.found},
                      {"corner_reprojection_rms_px", l.reprojection_rms_px},
                      {"marker_side_px", l.min_side_px},
                      {"viewing_angle_deg", l.viewing_angle_rad * kDegPerRad},
                      {"ambiguity_ratio", l.ambiguity_ratio},
                      {"mirror_tilt_chance", mirror_chance},
                      {"corner_refinement", std::string("edge_fit")},
                      {"edge_fit_residual_rms", l.edge_fit_residual_rms},
                      {"edge_fit_shift_px", l.edge_fit_shift_px}};
  AddPrediction(result.left_predicted, &left.diagnostics);
  if (l.usable) out.colour_only_X_CM = l.X_CM;
  if (!l.usable) {
    left.reason = where + "): " + l.reason;
  } else if (mirror_chance > kMaxMirrorTiltChance) {
    std::ostringstream why;
    why.precision(3);
    why << where << "): the left eye alone cannot tell the marker's tilt from its mirror's: "
        << "seen " << l.viewing_angle_rad * kDegPerRad << " degrees from face-on, "
        << kStereoCornerSigmaPx << " px corners would give the mirror tilt with a "
        << mirror_chance * 100 << " % chance (at most " << kMaxMirrorTiltChance * 100
        << " %): tilt the board or the endoscope, or use " << kCameraMethodStereoJoint;
    left.reason = why.str();
  } else {
    left.X_CM = l.X_CM;
  }

  CameraMeasurement& pair = out.pair;
  pair.method = kCameraMethodStereo;
  pair.source =
      "images: the marker's corners triangulated from the rectified stereo pair, the plane fitted "
      "to them";
  const StereoMarkerEstimate& s = result.stereo;
  pair.diagnostics = {{"marker_found_left", result.left.found},
                      {"marker_found_right", result.right.found},
                      {"corner_reprojection_rms_px", result.left.reprojection_rms_px},
                      {"corner_refinement", std::string("edge_fit")},
                      {"edge_fit_shift_left_px", result.left.edge_fit_shift_px},
                      {"edge_fit_shift_right_px", result.right.edge_fit_shift_px},
                      {"marker_side_px", result.left.min_side_px},
                      {"viewing_angle_deg", result.stereo_viewing_angle_rad * kDegPerRad},
                      {"stereo_depth_mm", s.depth_m * kMmPerM},
                      {"stereo_min_disparity_px", s.min_disparity_px},
                      {"stereo_epipolar_rms_px", s.epipolar_rms_px},
                      {"stereo_corner_sigma_from_rows_px", s.epipolar_rms_px / std::sqrt(2.0)},
                      {"stereo_plane_rms_mm", s.plane_rms_m * kMmPerM},
                      {"stereo_side_rms_mm", s.side_rms_m * kMmPerM},
                      {"stereo_depth_sigma_per_px_mm", s.depth_sigma_per_px_m * kMmPerM}};
  AddPrediction(result.predicted, &pair.diagnostics);
  if (result.usable) {
    pair.X_CM = s.X_CM;
  } else {
    pair.reason = where + ", " + capture.right_file + "): " + result.reason;
  }

  CameraMeasurement& joint = out.joint;
  joint.method = kCameraMethodStereoJoint;
  joint.source =
      "images: the marker's pose fitted to both eyes' corners at once (Levenberg-Marquardt on "
      "their 16 reprojection errors, from the left eye's pose and the triangulated one)";
  const StereoPoseFit& j = result.joint;
  joint.diagnostics = {{"marker_found_left", result.left.found},
                       {"marker_found_right", result.right.found},
                       {"stereo_reprojection_rms_px", j.reprojection_rms_px},
                       {"stereo_reprojection_left_rms_px", j.left_rms_px},
                       {"stereo_reprojection_right_rms_px", j.right_rms_px},
                       {"stereo_epipolar_rms_px", j.epipolar_rms_px},
                       {"viewing_angle_deg", result.joint_viewing_angle_rad * kDegPerRad},
                       {"fit_iterations", j.iterations},
                       {"fit_start", result.joint_start}};
  AddPrediction(result.joint_predicted, &joint.diagnostics);
  if (j.usable) {
    joint.X_CM = j.X_CM;
  } else {
    // The eye without usable corners, or the fit's own reason.
    const std::string why = result.eyes_reason.empty() ? j.reason : result.eyes_reason;
    joint.reason = where + ", " + capture.right_file + "): " + why;
  }
  return out;
}

}  // namespace rigidcal::scenarios
