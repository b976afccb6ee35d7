#include "calib/stereo_target.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "calib/plane_fit.h"

namespace rigidcal {

StereoTargetEstimate EstimateTargetFromStereo(const StereoTargetPoints& points,
                                              const RectifiedStereo& stereo,
                                              const StereoTargetOptions& options) {
  const char* who = "EstimateTargetFromStereo";
  if (const std::string why = stereo.WhyInvalid(); !why.empty())
    throw std::invalid_argument(std::string(who) + ": " + why);
  const int n = points.size();
  if (points.left_px.cols() != n || points.right_px.cols() != n) {
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(n) +
                                " printed points but " + std::to_string(points.left_px.cols()) +
                                " left and " + std::to_string(points.right_px.cols()) +
                                " right ones");
  }
  if (!points.p_MQ.allFinite() || !points.left_px.allFinite() || !points.right_px.allFinite())
    throw std::invalid_argument(std::string(who) + ": a point is not finite");

  StereoTargetEstimate out;
  if (n < options.min_points) {
    out.reason = "the target has " + std::to_string(n) + " points seen by both eyes (at least " +
                 std::to_string(options.min_points) + ")";
    return out;
  }
  const Eigen::RowVectorXd disparity = (points.left_px.row(0).array() - stereo.left.cx) -
                                       (points.right_px.row(0).array() - stereo.right_cx_px);
  out.min_disparity_px = disparity.minCoeff();
  out.epipolar_rms_px =
      std::sqrt((points.left_px.row(1) - points.right_px.row(1)).squaredNorm() / n);
  if (!(out.min_disparity_px > 0)) {
    std::ostringstream why;
    why << "a target point has disparity " << out.min_disparity_px
        << " px (not > 0): the eyes are swapped, or a point is matched to another";
    out.reason = why.str();
    return out;
  }
  out.p_CQ.resize(3, n);
  for (int k = 0; k < n; ++k) {
    out.p_CQ.col(k) = TriangulateRectified(stereo, points.left_px.col(k), points.right_px.col(k));
  }
  const PlaneFit plane = FitPlane(out.p_CQ);
  out.plane_rms_m = plane.rms_m;
  // M's z points out of the board towards the viewer: against the ray to the centroid.
  const Eigen::Vector3d z =
      plane.normal.dot(plane.centroid) < 0 ? plane.normal : Eigen::Vector3d(-plane.normal);
  // Any in-plane basis (e1, e2, z) of C; the points in it, relative to their centroid.
  const Eigen::Vector3d e1 = z.unitOrthogonal(), e2 = z.cross(e1);
  const Eigen::Vector3d printed_centroid = points.p_MQ.rowwise().mean();
  Eigen::Matrix2Xd seen(2, n), printed(2, n);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d d = out.p_CQ.col(k) - plane.centroid;
    seen.col(k) << d.dot(e1), d.dot(e2);
    printed.col(k) = (points.p_MQ.col(k) - printed_centroid).head<2>();
  }
  // The in-plane rotation a that best fits the printed points to the seen ones (2-D Procrustes:
  // a = atan2 of the cross and dot sums).
  double dot = 0, cross = 0;
  for (int k = 0; k < n; ++k) {
    dot += printed.col(k).dot(seen.col(k));
    cross += printed(0, k) * seen(1, k) - printed(1, k) * seen(0, k);
  }
  const double a = std::atan2(cross, dot);
  const Eigen::Vector3d x = std::cos(a) * e1 + std::sin(a) * e2;
  out.X_CM.linear().col(0) = x;
  out.X_CM.linear().col(1) = z.cross(x);
  out.X_CM.linear().col(2) = z;
  out.X_CM.translation() = plane.centroid - out.X_CM.linear() * printed_centroid;
  double misfit = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d fitted = out.X_CM * points.p_MQ.col(k);
    const Eigen::Vector3d d = out.p_CQ.col(k) - fitted;
    misfit += (d - d.dot(z) * z).squaredNorm();
  }
  out.fit_rms_m = std::sqrt(misfit / n);
  out.depth_m = out.X_CM.translation().z();
  out.depth_sigma_per_px_m = StereoDepthSigma(out.depth_m, stereo.left.fx, stereo.baseline_m, 1.0);
  out.reason = WhyRowsDisagree(out.epipolar_rms_px, options.max_epipolar_rms_px);
  if (!out.reason.empty()) return out;
  const double span = std::sqrt(printed.squaredNorm() / n);
  if (!(out.fit_rms_m <= options.max_fit_fraction * span)) {
    std::ostringstream why;
    why << "the triangulated points miss their printed layout by " << out.fit_rms_m * 1e3
        << " mm RMS in the plane (at most " << options.max_fit_fraction * 100 << " % of its "
        << span * 1e3 << " mm span): a wrong baseline, focal length or patch size";
    out.reason = why.str();
    return out;
  }
  out.usable = true;
  return out;
}

MarkerPosePrediction PredictStereoTargetError(const StereoTargetPoints& points,
                                              const RectifiedStereo& stereo, const Board& board,
                                              double sigma_px) {
  StereoTargetOptions lenient;
  lenient.max_epipolar_rms_px = lenient.max_fit_fraction = std::numeric_limits<double>::infinity();
  const StereoTargetEstimate at = EstimateTargetFromStereo(points, stereo, lenient);
  if (!at.usable) throw std::invalid_argument("PredictStereoTargetError: " + at.reason);
  const int n = points.size();
  // The coordinates: the left eye's (u, v) of every point, then the right's.
  Eigen::VectorXd coordinates(4 * n);
  coordinates.head(2 * n) = points.left_px.reshaped();
  coordinates.tail(2 * n) = points.right_px.reshaped();
  auto estimate = [&](const Eigen::VectorXd& c) {
    StereoTargetPoints moved = points;
    moved.left_px = c.head(2 * n).reshaped(2, n);
    moved.right_px = c.tail(2 * n).reshaped(2, n);
    return EstimateTargetFromStereo(moved, stereo, lenient).X_CM;
  };
  return PropagatePixelErrorToBoard(coordinates, estimate, board, sigma_px);
}

}  // namespace rigidcal
