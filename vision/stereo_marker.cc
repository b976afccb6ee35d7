#include "vision/stereo_marker.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rigidcal::vision {
namespace {

// Why an eye's corners cannot be triangulated: not found or not refined, or too small for their
// precision (MarkerDetectionOptions::min_side_px). Empty when they can.
std::string WhyEyeUnusable(const std::string& eye, const MarkerDetection& detection,
                           const MarkerDetectionOptions& options) {
  if (!detection.has_corners) return eye + " eye: " + detection.reason;
  if (std::string small = WhyTooSmall(detection.min_side_px, options); !small.empty())
    return eye + " eye: " + small;
  return {};
}

}  // namespace

StereoMarkerResult EstimateMarkerFromStereoImages(const cv::Mat& left_rgb8,
                                                  const cv::Mat& right_rgb8,
                                                  const RectifiedStereo& stereo, const Board& board,
                                                  double corner_sigma_px,
                                                  const MarkerDetectionOptions& detection) {
  if (const std::string why = stereo.WhyInvalid(); !why.empty())
    throw std::invalid_argument("EstimateMarkerFromStereoImages: " + why);
  CameraIntrinsics right_camera = stereo.left;
  right_camera.cx = stereo.right_cx_px;
  StereoMarkerResult result;
  result.left = DetectMarker(left_rgb8, stereo.left, board, detection);
  result.right = DetectMarker(right_rgb8, right_camera, board, detection);
  if (result.left.usable)
    result.left_predicted =
        PredictMonocularMarkerError(result.left.X_CM, stereo.left, board, corner_sigma_px);
  result.eyes_reason = WhyEyeUnusable("left", result.left, detection);
  if (result.eyes_reason.empty())
    result.eyes_reason = WhyEyeUnusable("right", result.right, detection);
  if (!result.eyes_reason.empty()) {
    result.reason = result.eyes_reason;
    return result;
  }
  StereoCorners corners;
  corners.left_px = result.left.corners_px;
  corners.right_px = result.right.corners_px;
  result.stereo = EstimateMarkerFromStereo(corners, stereo, board);
  // The joint fit from both poses the eyes gave: the left's one-image pose (IPPE's pick between
  // two tilts, refined; present whenever the left eye has corners and IPPE solved) and the
  // triangulated one (no such ambiguity, a coarser tilt).
  std::vector<Eigen::Isometry3d> starts;
  std::vector<std::string> start_names;
  if (std::isfinite(result.left.reprojection_rms_px)) {
    starts.push_back(result.left.X_CM);
    start_names.push_back("left eye's pose");
  }
  if (result.stereo.usable) {
    starts.push_back(result.stereo.X_CM);
    start_names.push_back("triangulated pose");
  }
  if (!starts.empty()) {
    result.joint = FitMarkerPoseToStereoCorners(corners, stereo, board, starts);
    if (result.joint.start >= 0)
      result.joint_start = start_names[static_cast<size_t>(result.joint.start)];
  } else {
    result.joint.reason = "no starting pose: " + result.stereo.reason;
  }
  if (result.joint.usable) {
    result.joint_viewing_angle_rad = ViewingAngleRad(result.joint.X_CM);
    if (std::string oblique = WhyTooOblique(result.joint_viewing_angle_rad, detection);
        !oblique.empty()) {
      result.joint.usable = false;
      result.joint.reason = "the joint fit's " + oblique;
    }
  }
  if (result.joint.usable)
    result.joint_predicted =
        PredictStereoPoseError(result.joint.X_CM, stereo, board, corner_sigma_px);
  if (!result.stereo.usable) {
    result.reason = result.stereo.reason;
    return result;
  }
  result.stereo_viewing_angle_rad = ViewingAngleRad(result.stereo.X_CM);
  if (std::string oblique = WhyTooOblique(result.stereo_viewing_angle_rad, detection);
      !oblique.empty()) {
    result.reason = "the triangulated " + oblique;
    return result;
  }
  result.predicted = PredictStereoMarkerError(corners, stereo, board, corner_sigma_px);
  result.usable = true;
  return result;
}

}  // namespace rigidcal::vision
