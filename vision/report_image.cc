#include "vision/report_image.h"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "vision/images.h"

namespace rigidcal::vision {
namespace {

std::optional<cv::Point2d> Project(const CameraIntrinsics& camera, const Eigen::Vector3d& p_CQ) {
  if (!(p_CQ.z() > 1e-6)) return std::nullopt;
  const Eigen::Vector2d pixel = ProjectToPixel(camera, p_CQ);
  return cv::Point2d(pixel.x(), pixel.y());
}

// cv::line etc. take integer points; 4 fractional bits give them 1/16 px placement.
constexpr int kShift = 4;
cv::Point Fixed(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * (1 << kShift))),
          static_cast<int>(std::lround(p.y * (1 << kShift)))};
}

void Line(cv::Mat& image, const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& colour,
          int thickness) {
  cv::line(image, Fixed(a), Fixed(b), colour, thickness, cv::LINE_AA, kShift);
}

void DrawAxes(cv::Mat& image, const CameraIntrinsics& camera, const Eigen::Isometry3d& X_CF,
              double length_m, int thickness) {
  const auto origin = Project(camera, X_CF.translation());
  if (!origin) return;
  const cv::Scalar colours[3] = {report_colours::kAxisX, report_colours::kAxisY,
                                 report_colours::kAxisZ};
  for (int axis = 0; axis < 3; ++axis) {
    const auto tip = Project(camera, X_CF * (length_m * Eigen::Vector3d::Unit(axis)));
    if (tip) Line(image, *origin, *tip, colours[axis], thickness);
  }
}

void DrawCircleInPlane(cv::Mat& image, const CameraIntrinsics& camera,
                       const Eigen::Isometry3d& X_CM, double radius_m, const cv::Scalar& colour) {
  constexpr int kSides = 180;
  std::optional<cv::Point2d> previous;
  for (int k = 0; k <= kSides; ++k) {
    const double angle = 2 * std::numbers::pi * k / kSides;
    const auto point = Project(
        camera, X_CM * Eigen::Vector3d(radius_m * std::cos(angle), radius_m * std::sin(angle), 0));
    if (point && previous) Line(image, *previous, *point, colour, 1);
    previous = point;
  }
}

void DrawText(cv::Mat& image, const std::string& text, const cv::Scalar& colour) {
  std::istringstream lines(text);
  std::string line;
  int y = 8;
  constexpr double kScale = 0.5;
  constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
  while (std::getline(lines, line)) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(line, kFont, kScale, 1, &baseline);
    cv::rectangle(image, cv::Rect(4, y, size.width + 8, size.height + baseline + 6),
                  cv::Scalar(0, 0, 0), cv::FILLED);
    cv::putText(image, line, cv::Point(8, y + size.height + 3), kFont, kScale, colour, 1,
                cv::LINE_AA);
    y += size.height + baseline + 6;
  }
}

}  // namespace

cv::Mat DrawCalibrationReport(const cv::Mat& color_rgb8, const CameraIntrinsics& camera,
                              const Board& board, const CameraEstimate& estimate) {
  if (const std::string why = WhyColorImageInvalid(color_rgb8, camera); !why.empty()) {
    throw std::invalid_argument("DrawCalibrationReport: " + why);
  }
  cv::Mat report = color_rgb8.clone();
  const MarkerPoseEstimate& marker = estimate.marker;
  const MarkerDetection& detection = marker.detection;
  if (detection.found) {
    for (size_t k = 0; k < 4; ++k) {
      const Eigen::Vector2d& a = detection.corners_px[k];
      const Eigen::Vector2d& b = detection.corners_px[(k + 1) % 4];
      Line(report, {a.x(), a.y()}, {b.x(), b.y()}, report_colours::kMarkerOutline, 2);
    }
    const Eigen::Vector2d& first = detection.corners_px[0];
    cv::circle(report, Fixed({first.x(), first.y()}), 6 << kShift, report_colours::kMarkerOutline,
               1, cv::LINE_AA, kShift);
    DrawAxes(report, camera, detection.X_CM, board.marker_size_m, 1);
  }
  if (marker.alignment_ran) {
    DrawCircleInPlane(report, camera, detection.X_CM, marker.alignment.region_radius_m,
                      report_colours::kRegion);
  }
  if (marker.usable) {
    DrawAxes(report, camera, marker.X_CM, board.marker_size_m, 3);
    const Eigen::Matrix3Xd p_CD = marker.X_CM * board.DotsInBoard();
    for (Eigen::Index i = 0; i < p_CD.cols(); ++i) {
      const auto dot = Project(camera, p_CD.col(i));
      if (!dot) continue;
      cv::circle(report, Fixed(*dot), 7 << kShift, report_colours::kDot, 2, cv::LINE_AA, kShift);
      cv::putText(report, std::to_string(i + 1),
                  cv::Point(static_cast<int>(dot->x) + 9, static_cast<int>(dot->y) - 9),
                  cv::FONT_HERSHEY_SIMPLEX, 0.5, report_colours::kDot, 1, cv::LINE_AA);
    }
  }
  if (estimate.usable) {
    DrawAxes(report, camera, estimate.X_CW, board.dot_radius_m, 1);
    const auto origin = Project(camera, estimate.X_CW.translation());
    if (origin) {
      cv::putText(report, "W",
                  cv::Point(static_cast<int>(origin->x) - 20, static_cast<int>(origin->y) + 20),
                  cv::FONT_HERSHEY_SIMPLEX, 0.6, report_colours::kText, 2, cv::LINE_AA);
    }
  }
  DrawText(report, DescribeEstimate(estimate),
           estimate.usable ? report_colours::kText : report_colours::kTextUnusable);
  cv::putText(
      report,
      "green: detected marker (corner 0 ringed); axes x red, y green, z blue: thin colour-only "
      "pose, thick depth-aligned, long thin W; magenta: generated dots; yellow: depth region",
      cv::Point(8, report.rows - 10), cv::FONT_HERSHEY_SIMPLEX, 0.4, report_colours::kText, 1,
      cv::LINE_AA);
  return report;
}

void SaveReportImage(const std::filesystem::path& file, const cv::Mat& report_rgb8) {
  WriteColorPng(file, report_rgb8);
}

}  // namespace rigidcal::vision
