#include "scenarios/stereo_calibrate.h"

#include <cmath>
#include <stdexcept>

#include "calib/units.h"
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

CameraMeasurement MeasureStereoCapture(const dataset::Dataset& dataset,
                                       const dataset::Capture& capture, const cv::Mat& left_rgb8,
                                       const cv::Mat& right_rgb8,
                                       std::optional<Eigen::Isometry3d>* colour_only_X_CM) {
  const vision::StereoMarkerResult result = vision::EstimateMarkerFromStereoImages(
      left_rgb8, right_rgb8, RectifiedStereoOf(dataset), dataset.board, kStereoCornerSigmaPx);
  *colour_only_X_CM = result.left.usable ? std::optional(result.left.X_CM) : std::nullopt;
  CameraMeasurement measurement;
  measurement.method = kCameraMethodStereo;
  measurement.source =
      "images: the marker's corners triangulated from the rectified stereo pair, the plane fitted "
      "to them";
  const StereoMarkerEstimate& s = result.stereo;
  measurement.diagnostics = {
      {"marker_found_left", result.left.found},
      {"marker_found_right", result.right.found},
      {"corner_reprojection_rms_px", result.left.reprojection_rms_px},
      {"marker_side_px", result.left.min_side_px},
      {"viewing_angle_deg", result.left.viewing_angle_rad * kDegPerRad},
      {"stereo_depth_mm", s.depth_m * kMmPerM},
      {"stereo_min_disparity_px", s.min_disparity_px},
      {"stereo_epipolar_rms_px", s.epipolar_rms_px},
      {"stereo_corner_sigma_from_rows_px", s.epipolar_rms_px / std::sqrt(2.0)},
      {"stereo_plane_rms_mm", s.plane_rms_m * kMmPerM},
      {"stereo_side_rms_mm", s.side_rms_m * kMmPerM},
      {"stereo_depth_sigma_per_px_mm", s.depth_sigma_per_px_m * kMmPerM},
      {"predicted_corner_sigma_px", kStereoCornerSigmaPx},
      {"predicted_centre_mm", result.predicted.centre_m * kMmPerM},
      {"predicted_rotation_deg", result.predicted.rotation_rad * kDegPerRad},
      {"predicted_dots_mm", result.predicted.dots_m * kMmPerM}};
  if (result.usable) {
    measurement.X_CM = s.X_CM;
  } else {
    measurement.reason = "capture " + std::to_string(capture.id) + " (" + capture.color_file +
                         ", " + capture.right_file + "): " + result.reason;
  }
  return measurement;
}

}  // namespace rigidcal::scenarios
