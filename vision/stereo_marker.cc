#include "vision/stereo_marker.h"

#include <stdexcept>
#include <vector>

namespace rigidcal::vision {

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
  // The corners must be found; the colour-only checks (side, viewing angle, reprojection) apply
  // to each eye as to the RGB-D camera's colour image.
  if (!result.left.usable) {
    result.reason = "left eye: " + result.left.reason;
    return result;
  }
  result.left_predicted =
      PredictMonocularMarkerError(result.left.X_CM, stereo.left, board, corner_sigma_px);
  if (!result.right.usable) {
    result.reason = "right eye: " + result.right.reason;
    return result;
  }
  StereoCorners corners;
  corners.left_px = result.left.corners_px;
  corners.right_px = result.right.corners_px;
  result.stereo = EstimateMarkerFromStereo(corners, stereo, board);
  // The joint fit from both poses the eyes gave: the left's one-image pose (IPPE's pick between
  // two tilts, refined) and the triangulated one (no such ambiguity, a coarser tilt).
  std::vector<Eigen::Isometry3d> starts = {result.left.X_CM};
  if (result.stereo.usable) starts.push_back(result.stereo.X_CM);
  result.joint = FitMarkerPoseToStereoCorners(corners, stereo, board, starts);
  if (result.joint.usable)
    result.joint_predicted =
        PredictStereoPoseError(result.joint.X_CM, stereo, board, corner_sigma_px);
  if (!result.stereo.usable) {
    result.reason = result.stereo.reason;
    return result;
  }
  result.predicted = PredictStereoMarkerError(corners, stereo, board, corner_sigma_px);
  result.usable = true;
  return result;
}

}  // namespace rigidcal::vision
