#pragma once
// The calibration report a person can look at: the colour image with what the camera pipeline made
// of it drawn on top.

#include <filesystem>
#include <opencv2/core.hpp>

#include "calib/board.h"
#include "calib/camera_model.h"
#include "vision/camera_pipeline.h"

namespace rigidcal::vision {

/// Colours of the report (R, G, B).
namespace report_colours {
inline const cv::Scalar kMarkerOutline(0, 255, 0);
inline const cv::Scalar kAxisX(255, 0, 0), kAxisY(0, 200, 0), kAxisZ(0, 80, 255);
inline const cv::Scalar kDot(255, 0, 255);
inline const cv::Scalar kRegion(255, 200, 0);
inline const cv::Scalar kText(255, 255, 255), kTextUnusable(255, 80, 80);
}  // namespace report_colours

/// A copy of `color_rgb8` (CV_8UC3, RGB, the camera's size) with, where the estimate got that far:
/// the detected marker outline (corner 0 ringed), the colour-only marker axes (thin) and the
/// aligned ones (thick; x red, y green, z blue, one marker side long), the board region the depth
/// was taken from, the dots generated from the marker pose (numbered from 1), the board frame W's
/// axes (thin, one dot radius long: x ends on dot 1) at X_CW, DescribeEstimate's lines (red when
/// unusable) and a legend.
/// Drawing uses calib's camera model, distortion included. Throws std::invalid_argument for an
/// image of the wrong type or size.
cv::Mat DrawCalibrationReport(const cv::Mat& color_rgb8, const CameraIntrinsics& camera,
                              const Board& board, const CameraEstimate& estimate);

/// Writes a report image (CV_8UC3, RGB) as a PNG; throws as WriteColorPng does.
void SaveReportImage(const std::filesystem::path& file, const cv::Mat& report_rgb8);

}  // namespace rigidcal::vision
