#include "calib/stereo_marker.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "calib/plane_fit.h"

namespace rigidcal {

std::string RectifiedStereo::WhyInvalid() const {
  if (const std::string why = left.WhyInvalid(); !why.empty()) return "left eye: " + why;
  for (double k : left.distortion) {
    if (k != 0) return "left eye: distortion left in a rectified pair";
  }
  if (!std::isfinite(right_cx_px)) return "right eye: cx is not finite";
  if (!(baseline_m > 0) || !std::isfinite(baseline_m)) {
    std::ostringstream why;
    why << "baseline " << baseline_m << " m is not finite and > 0";
    return why.str();
  }
  return {};
}

namespace {

void CheckStereo(const RectifiedStereo& stereo, const char* function) {
  if (const std::string why = stereo.WhyInvalid(); !why.empty())
    throw std::invalid_argument(std::string(function) + ": " + why);
}

double Disparity(const RectifiedStereo& stereo, const Eigen::Vector2d& left_px,
                 const Eigen::Vector2d& right_px) {
  return (left_px.x() - stereo.left.cx) - (right_px.x() - stereo.right_cx_px);
}

Eigen::Vector3d Triangulate(const RectifiedStereo& stereo, const Eigen::Vector2d& left_px,
                            const Eigen::Vector2d& right_px) {
  const CameraIntrinsics& c = stereo.left;
  const double z = c.fx * stereo.baseline_m / Disparity(stereo, left_px, right_px);
  const double v = 0.5 * (left_px.y() + right_px.y());
  return {(left_px.x() - c.cx) * z / c.fx, (v - c.cy) * z / c.fy, z};
}

}  // namespace

Eigen::Vector3d TriangulateRectified(const RectifiedStereo& stereo, const Eigen::Vector2d& left_px,
                                     const Eigen::Vector2d& right_px) {
  CheckStereo(stereo, "TriangulateRectified");
  const double d = Disparity(stereo, left_px, right_px);
  if (!(d > 0)) {
    std::ostringstream why;
    why << "TriangulateRectified: disparity " << d << " px is not > 0 (left " << left_px.transpose()
        << ", right " << right_px.transpose() << ")";
    throw std::invalid_argument(why.str());
  }
  return Triangulate(stereo, left_px, right_px);
}

double StereoDepthSigma(double z_m, double focal_px, double baseline_m, double sigma_d_px) {
  return z_m * z_m * sigma_d_px / (focal_px * baseline_m);
}

double EpipolarRmsPx(const StereoCorners& corners) {
  double squared = 0;
  for (int k = 0; k < 4; ++k)
    squared += std::pow(corners.left_px[k].y() - corners.right_px[k].y(), 2);
  return std::sqrt(squared / 4);
}

std::string WhyRowsDisagree(double epipolar_rms_px, double max_px) {
  if (epipolar_rms_px <= max_px) return {};
  std::ostringstream why;
  why << "the corners' rows differ between the eyes by " << epipolar_rms_px << " px RMS (at most "
      << max_px << "): the pair is not rectified, or the right eye's marker is another";
  return why.str();
}

StereoMarkerEstimate EstimateMarkerFromStereo(const StereoCorners& corners,
                                              const RectifiedStereo& stereo, const Board& board,
                                              const StereoMarkerOptions& options) {
  CheckStereo(stereo, "EstimateMarkerFromStereo");
  if (const std::string why = board.WhyInvalid(); !why.empty())
    throw std::invalid_argument("EstimateMarkerFromStereo: board: " + why);
  for (int k = 0; k < 4; ++k) {
    if (!corners.left_px[k].allFinite() || !corners.right_px[k].allFinite())
      throw std::invalid_argument("EstimateMarkerFromStereo: corner " + std::to_string(k) +
                                  " is not finite");
  }
  StereoMarkerEstimate out;
  out.min_disparity_px = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    out.min_disparity_px =
        std::min(out.min_disparity_px, Disparity(stereo, corners.left_px[k], corners.right_px[k]));
  }
  out.epipolar_rms_px = EpipolarRmsPx(corners);
  if (!(out.min_disparity_px > 0)) {
    std::ostringstream why;
    why << "a marker corner has disparity " << out.min_disparity_px
        << " px (not > 0): the eyes are swapped, or the right eye's corner is another's";
    out.reason = why.str();
    return out;
  }
  for (int k = 0; k < 4; ++k)
    out.p_CQ.col(k) = Triangulate(stereo, corners.left_px[k], corners.right_px[k]);
  const PlaneFit plane = FitPlane(out.p_CQ);
  out.plane_rms_m = plane.rms_m;
  const Eigen::Vector3d centre = plane.centroid;
  // M's z points out of the marker towards the viewer: against the ray to the centre.
  const Eigen::Vector3d z =
      plane.normal.dot(centre) < 0 ? plane.normal : Eigen::Vector3d(-plane.normal);
  const Eigen::Vector3d x_dir =
      0.5 * (out.p_CQ.col(1) + out.p_CQ.col(2) - out.p_CQ.col(0) - out.p_CQ.col(3));
  const Eigen::Vector3d x = (x_dir - x_dir.dot(z) * z).normalized();
  out.X_CM.linear().col(0) = x;
  out.X_CM.linear().col(1) = z.cross(x);
  out.X_CM.linear().col(2) = z;
  out.X_CM.translation() = centre;
  out.depth_m = centre.z();
  out.depth_sigma_per_px_m = StereoDepthSigma(centre.z(), stereo.left.fx, stereo.baseline_m, 1.0);
  double side = 0;
  for (int k = 0; k < 4; ++k) {
    const double e = (out.p_CQ.col((k + 1) % 4) - out.p_CQ.col(k)).norm() - board.marker_size_m;
    side += e * e;
  }
  out.side_rms_m = std::sqrt(side / 4);
  out.reason = WhyRowsDisagree(out.epipolar_rms_px, options.max_epipolar_rms_px);
  if (!out.reason.empty()) return out;
  if (out.side_rms_m > options.max_side_error_fraction * board.marker_size_m) {
    std::ostringstream why;
    why << "the triangulated marker's sides are off its " << board.marker_size_m * 1e3 << " mm by "
        << out.side_rms_m * 1e3 << " mm RMS (at most " << options.max_side_error_fraction * 100
        << " %): a wrong baseline, focal length or marker size";
    out.reason = why.str();
    return out;
  }
  out.usable = true;
  return out;
}

MarkerPosePrediction PredictStereoMarkerError(const StereoCorners& corners,
                                              const RectifiedStereo& stereo, const Board& board,
                                              double sigma_px) {
  StereoMarkerOptions lenient;
  lenient.max_epipolar_rms_px = lenient.max_side_error_fraction =
      std::numeric_limits<double>::infinity();
  const StereoMarkerEstimate at = EstimateMarkerFromStereo(corners, stereo, board, lenient);
  if (!at.usable) throw std::invalid_argument("PredictStereoMarkerError: " + at.reason);
  // The 16 coordinates: the left eye's corners, then the right's, (u, v) each.
  Eigen::VectorXd coordinates(16);
  for (int k = 0; k < 4; ++k) {
    coordinates.segment<2>(2 * k) = corners.left_px[k];
    coordinates.segment<2>(8 + 2 * k) = corners.right_px[k];
  }
  auto estimate = [&](const Eigen::VectorXd& c) {
    StereoCorners moved;
    for (int k = 0; k < 4; ++k) {
      moved.left_px[k] = c.segment<2>(2 * k);
      moved.right_px[k] = c.segment<2>(8 + 2 * k);
    }
    return EstimateMarkerFromStereo(moved, stereo, board, lenient).X_CM;
  };
  return PropagatePixelErrorToBoard(coordinates, estimate, board, sigma_px);
}

}  // namespace rigidcal
