#include "vision/depth_alignment.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "calib/plane_fit.h"
#include "vision/images.h"
#include "vision/ransac_plane.h"

namespace rigidcal::vision {
namespace {

struct Plane {
  Eigen::Vector3d point, normal;  // normal unit
};

bool RansacPlaneOf(const Eigen::Matrix3Xd& p_CQ, double threshold_m,
                   const AlignmentOptions& options, Plane& plane) {
  RansacPlaneOptions ransac;
  ransac.threshold_m = threshold_m;
  ransac.max_iterations = options.ransac_max_iterations;
  ransac.probability = options.ransac_probability;
  ransac.max_points = std::max(1, options.ransac_max_points);
  const RansacPlane found = FindPlaneRansac(p_CQ, ransac);
  if (!found.found) return false;
  plane.point = found.point;
  plane.normal = found.normal;
  return true;
}

Eigen::ArrayXd Distances(const Eigen::Matrix3Xd& p_CQ, const Plane& plane) {
  return ((p_CQ.colwise() - plane.point).transpose() * plane.normal).array().abs();
}

Eigen::Matrix3Xd Select(const Eigen::Matrix3Xd& p_CQ, const Eigen::ArrayXd& distance,
                        double threshold_m) {
  Eigen::Matrix3Xd inliers(3, (distance <= threshold_m).count());
  Eigen::Index column = 0;
  for (Eigen::Index i = 0; i < p_CQ.cols(); ++i) {
    if (distance[i] <= threshold_m) inliers.col(column++) = p_CQ.col(i);
  }
  return inliers;
}

double Median(Eigen::ArrayXd values) {
  const auto middle = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

cv::Mat BoardRegionMask(const CameraIntrinsics& camera, const Eigen::Isometry3d& X_CM,
                        double radius_m) {
  cv::Mat mask = cv::Mat::zeros(camera.height, camera.width, CV_8UC1);
  // The circle's image is a conic; a 360-gon deviates from it by radius (1 - cos(0.5 deg)), 1.9 um
  // at 50 mm, far below a pixel.
  constexpr int kSides = 360;
  std::vector<cv::Point> polygon;
  for (int k = 0; k < kSides; ++k) {
    const double angle = 2 * std::numbers::pi * k / kSides;
    const Eigen::Vector3d p_CQ =
        X_CM * Eigen::Vector3d(radius_m * std::cos(angle), radius_m * std::sin(angle), 0);
    if (!(p_CQ.z() > 0)) continue;  // behind the camera: not part of what it sees
    const Eigen::Vector2d pixel = ProjectToPixel(camera, p_CQ);
    // fillPoly takes integer vertices: 8 fractional bits put them on a 1/256 px grid.
    polygon.emplace_back(static_cast<int>(std::lround(pixel.x() * 256)),
                         static_cast<int>(std::lround(pixel.y() * 256)));
  }
  if (polygon.size() >= 3) {
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255), cv::LINE_8,
                 8);
  }
  return mask;
}

Eigen::Isometry3d AlignPoseOnPlane(const Eigen::Isometry3d& X_CM, const Eigen::Vector3d& p_CP,
                                   const Eigen::Vector3d& n_C) {
  Eigen::Vector3d z = n_C.normalized();
  if (z.dot(p_CP) > 0) z = -z;  // face the camera, which is at C's origin
  const Eigen::Vector3d ray = X_CM.translation().normalized();
  const double along = z.dot(ray);
  if (std::abs(along) < 1e-9) {
    throw std::invalid_argument("AlignPoseOnPlane: the viewing ray is parallel to the plane");
  }
  const Eigen::Vector3d x_colour = X_CM.linear().col(0);
  const Eigen::Vector3d x_in_plane = x_colour - x_colour.dot(z) * z;
  if (x_in_plane.norm() < 1e-9) {
    throw std::invalid_argument("AlignPoseOnPlane: the marker's x axis is along the plane normal");
  }
  const Eigen::Vector3d x = x_in_plane.normalized();
  Eigen::Isometry3d X_CM_aligned = Eigen::Isometry3d::Identity();
  X_CM_aligned.linear().col(0) = x;
  X_CM_aligned.linear().col(1) = z.cross(x);
  X_CM_aligned.linear().col(2) = z;
  // The ray p(t) = t ray meets the plane (p - p_CP) . z = 0 at t = (p_CP . z) / (ray . z).
  X_CM_aligned.translation() = (p_CP.dot(z) / along) * ray;
  return X_CM_aligned;
}

DepthAlignment AlignMarkerOnDepth(const cv::Mat& depth_mm, const CameraIntrinsics& camera,
                                  const Board& board, const Eigen::Isometry3d& X_CM_colour,
                                  const AlignmentOptions& options) {
  if (const std::string why = camera.WhyInvalid(); !why.empty()) {
    throw std::invalid_argument("AlignMarkerOnDepth: invalid intrinsics: " + why);
  }
  if (const std::string why = WhyDepthImageInvalid(depth_mm, camera); !why.empty()) {
    throw std::invalid_argument("AlignMarkerOnDepth: " + why);
  }
  DepthAlignment alignment;
  alignment.X_CM = X_CM_colour;
  std::ostringstream why;
  why.precision(3);

  const double region_radius_m = board.dot_radius_m + options.region_margin_m;
  alignment.region_radius_m = region_radius_m;
  const cv::Mat region = BoardRegionMask(camera, X_CM_colour, region_radius_m);
  alignment.region_pixels = cv::countNonZero(region);
  const Eigen::Matrix3Xd p_CQ = DepthToPoints(depth_mm, camera, region);
  alignment.valid_points = static_cast<int>(p_CQ.cols());
  alignment.valid_fraction =
      alignment.region_pixels > 0 ? double(alignment.valid_points) / alignment.region_pixels : 0.0;
  if (alignment.valid_fraction < options.min_valid_fraction ||
      alignment.valid_points < options.min_points) {
    why << "the board region has too little valid depth: " << alignment.valid_points << " of "
        << alignment.region_pixels << " pixels within " << region_radius_m * 1e3
        << " mm of the marker centre (" << 100 * alignment.valid_fraction << " %; at least "
        << 100 * options.min_valid_fraction << " % and " << options.min_points
        << " points are needed)";
    alignment.reason = why.str();
    return alignment;
  }
  alignment.median_depth_m = Median(p_CQ.row(2).transpose().array());
  alignment.expected_rms_m = options.noise.ReadingRms_m(alignment.median_depth_m);
  alignment.inlier_threshold_m = options.ransac_threshold_sigmas * alignment.expected_rms_m;

  Plane plane;
  if (!RansacPlaneOf(p_CQ, alignment.inlier_threshold_m, options, plane)) {
    alignment.reason = "the depth in the board region has no plane (RANSAC found no model)";
    return alignment;
  }
  // Least squares on the inliers (method.md Step 0), then once more on the inliers of that plane:
  // RANSAC's plane through 3 noisy points selects a slightly tilted slab.
  PlaneFit fit;
  Eigen::ArrayXd distance = Distances(p_CQ, plane);
  for (int pass = 0; pass < 2; ++pass) {
    const Eigen::Matrix3Xd inliers = Select(p_CQ, distance, alignment.inlier_threshold_m);
    if (inliers.cols() < 3) break;
    fit = FitPlane(inliers);
    plane = {fit.centroid, fit.normal};
    distance = Distances(p_CQ, plane);
  }
  alignment.plane_inliers = static_cast<int>((distance <= alignment.inlier_threshold_m).count());
  alignment.inlier_fraction = double(alignment.plane_inliers) / alignment.valid_points;
  if (alignment.plane_inliers >= 3) {
    double squared = 0;
    for (Eigen::Index i = 0; i < distance.size(); ++i) {
      if (distance[i] <= alignment.inlier_threshold_m) squared += distance[i] * distance[i];
    }
    alignment.plane_rms_m = std::sqrt(squared / alignment.plane_inliers);
  }
  alignment.residual_scale_m = 1.4826 * Median(distance);
  alignment.plane_point_C = plane.point;
  alignment.plane_normal_C = plane.normal.dot(plane.point) > 0 ? -plane.normal : plane.normal;

  if (alignment.residual_scale_m > options.max_residual_ratio * alignment.expected_rms_m) {
    why << "the plane fit's residual is implausible for the sensor: robust RMS "
        << alignment.residual_scale_m * 1e3 << " mm, more than " << options.max_residual_ratio
        << " times the " << alignment.expected_rms_m * 1e3 << " mm expected at "
        << alignment.median_depth_m
        << " m (a noisy depth image, or the region is not the flat board)";
  } else if (alignment.inlier_fraction < options.min_inlier_fraction) {
    why << "the board region is not one plane: only " << 100 * alignment.inlier_fraction
        << " % of its " << alignment.valid_points << " depth points lie within "
        << alignment.inlier_threshold_m * 1e3 << " mm of the best plane (at least "
        << 100 * options.min_inlier_fraction << " % needed)";
  }
  if (!why.str().empty()) {
    alignment.reason = why.str();
    return alignment;
  }

  const Eigen::Vector3d ray = X_CM_colour.translation().normalized();
  if (std::abs(alignment.plane_normal_C.dot(ray)) < 1e-3) {
    alignment.reason = "the board plane in the depth image is edge-on to the viewing ray";
    return alignment;
  }
  // kColourRange: the same construction on the plane moved parallel through the colour centre.
  const Eigen::Vector3d& p_CP = options.centre == MarkerCentre::kOnDepthPlane
                                    ? alignment.plane_point_C
                                    : X_CM_colour.translation();
  alignment.X_CM = AlignPoseOnPlane(X_CM_colour, p_CP, alignment.plane_normal_C);
  alignment.correction_translation_m =
      (alignment.X_CM.translation() - X_CM_colour.translation()).norm();
  alignment.correction_rotation_rad =
      Eigen::AngleAxisd(X_CM_colour.linear().transpose() * alignment.X_CM.linear()).angle();
  const double range_m = X_CM_colour.translation().norm();
  if (alignment.correction_translation_m > options.max_correction_fraction * range_m) {
    why << "depth and colour disagree: the depth plane moves the marker centre by "
        << alignment.correction_translation_m * 1e3 << " mm, more than "
        << 100 * options.max_correction_fraction << " % of its " << range_m * 1e3
        << " mm range (is the depth image aligned to colour, in mm?)";
    alignment.reason = why.str();
    return alignment;
  }
  alignment.usable = true;
  return alignment;
}

}  // namespace rigidcal::vision
