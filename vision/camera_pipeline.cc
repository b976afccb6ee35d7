#include "vision/camera_pipeline.h"

#include <numbers>
#include <sstream>
#include <stdexcept>

#include "calib/camera_registration.h"
#include "calib/units.h"

namespace rigidcal::vision {
namespace {}  // namespace

std::string MarkerPoseSourceName(MarkerPoseSource source) {
  switch (source) {
    case MarkerPoseSource::kColourOnly:
      return "colour-only";
    case MarkerPoseSource::kDepthAligned:
      return "depth-aligned";
  }
  return "unknown";
}

std::string WhyFrameInvalid(const RgbdImages& frame, const CameraIntrinsics& camera,
                            MarkerPoseSource source) {
  if (std::string why = WhyColorImageInvalid(frame.color_rgb8, camera); !why.empty()) return why;
  if (source == MarkerPoseSource::kDepthAligned)
    return WhyDepthImageInvalid(frame.depth_mm, camera);
  return "";
}

MarkerPoseEstimate EstimateMarkerPose(const RgbdImages& frame, const CameraIntrinsics& camera,
                                      const Board& board, MarkerPoseSource source,
                                      const CameraPipelineOptions& options) {
  if (const std::string why = camera.WhyInvalid(); !why.empty()) {
    throw std::invalid_argument("EstimateMarkerPose: invalid intrinsics: " + why);
  }
  if (const std::string why = board.WhyInvalid(); !why.empty()) {
    throw std::invalid_argument("EstimateMarkerPose: invalid board: " + why);
  }
  MarkerPoseEstimate estimate;
  estimate.source = source;
  if (const std::string why = WhyFrameInvalid(frame, camera, source); !why.empty()) {
    estimate.reason = why;
    return estimate;
  }
  estimate.detection = DetectMarker(frame.color_rgb8, camera, board, options.detection);
  estimate.X_CM = estimate.detection.X_CM;
  if (!estimate.detection.usable) {
    estimate.reason = estimate.detection.reason;
    return estimate;
  }
  if (source == MarkerPoseSource::kDepthAligned) {
    estimate.alignment = AlignMarkerOnDepth(frame.depth_mm, camera, board, estimate.detection.X_CM,
                                            options.alignment);
    estimate.alignment_ran = true;
    if (!estimate.alignment.usable) {
      estimate.reason = estimate.alignment.reason;
      return estimate;
    }
    estimate.X_CM = estimate.alignment.X_CM;
  }
  estimate.usable = true;
  return estimate;
}

CameraEstimate EstimateCameraFromRgbd(const RgbdImages& frame, const CameraIntrinsics& camera,
                                      const Board& board, const CameraPipelineOptions& options,
                                      MarkerPoseSource source) {
  CameraEstimate estimate;
  estimate.marker = EstimateMarkerPose(frame, camera, board, source, options);
  if (!estimate.marker.usable) {
    estimate.reason = estimate.marker.reason;
    return estimate;
  }
  // Steps 2.3-2.4: the dots and the point above generated from the marker pose, then Step 1.
  estimate.board_frame = EstimateBoardFrameInCamera(estimate.marker.X_CM, board);
  estimate.X_CW = estimate.board_frame.X_FW;
  if (!estimate.board_frame.summary.usable) {
    estimate.reason = "board frame: " + estimate.board_frame.summary.reason;
    return estimate;
  }
  estimate.usable = true;
  return estimate;
}

std::string DescribeEstimate(const CameraEstimate& estimate) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  const MarkerPoseEstimate& marker = estimate.marker;
  const MarkerDetection& detection = marker.detection;
  text.precision(2);
  text << "camera estimate (" << MarkerPoseSourceName(marker.source)
       << "): " << (estimate.usable ? "usable" : "NOT usable: " + estimate.reason) << "\n";
  text << "marker: " << (detection.found ? "found" : "not found") << ", ids seen [";
  for (size_t i = 0; i < detection.ids_seen.size(); ++i) {
    text << (i ? ", " : "") << detection.ids_seen[i];
  }
  text << "]\n";
  if (detection.found) {
    text << "marker corners: reprojection RMS " << detection.reprojection_rms_px
         << " px, shortest side " << detection.min_side_px << " px, viewing angle "
         << detection.viewing_angle_rad * kDegPerRad << " deg, IPPE ambiguity ratio "
         << detection.ambiguity_ratio << "\n";
  }
  if (marker.alignment_ran) {
    const DepthAlignment& alignment = marker.alignment;
    text << "depth: valid fraction in the board region " << 100 * alignment.valid_fraction << " % ("
         << alignment.valid_points << " of " << alignment.region_pixels << " pixels)\n";
    text << "plane: " << alignment.plane_inliers << " inliers (" << 100 * alignment.inlier_fraction
         << " %), RMS " << alignment.plane_rms_m * 1e3 << " mm, robust residual "
         << alignment.residual_scale_m * 1e3 << " mm, expected " << alignment.expected_rms_m * 1e3
         << " mm at " << alignment.median_depth_m << " m\n";
    text << "depth correction of the marker pose: " << alignment.correction_translation_m * 1e3
         << " mm, " << alignment.correction_rotation_rad * kDegPerRad << " deg\n";
  }
  if (estimate.usable) {
    const Eigen::Vector3d& p_CW = estimate.X_CW.translation();
    text.precision(1);
    text << "X_CW: origin (" << p_CW.x() * 1e3 << ", " << p_CW.y() * 1e3 << ", " << p_CW.z() * 1e3
         << ") mm in C\n";
  }
  return text.str();
}

}  // namespace rigidcal::vision
