#include "calib/stereo_pose.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "calib/transform.h"

namespace rigidcal {

namespace {

using MatrixX6d = Eigen::Matrix<double, Eigen::Dynamic, 6>;

void CheckStereo(const RectifiedStereo& stereo, const std::string& who) {
  if (const std::string why = stereo.WhyInvalid(); !why.empty())
    throw std::invalid_argument(who + ": " + why);
}

// The 4N projections of the N points p_MQ at X_CM (the left eye's (u, v) of every point, then the
// right's) and their Jacobian in (dtheta, dt), in closed form:
// for p = R p_MQ + t and an eye at x offset b, d(u, v)/dp = [fx / Z, 0, -fx (X - b) / Z^2;
// 0, fy / Z, -fy Y / Z^2] and dp/d(dtheta, dt) = [-[R p_MQ]x, I]. False when a corner is not in
// front of the camera.
bool Project(const Eigen::Isometry3d& X_CM, const RectifiedStereo& stereo,
             const Eigen::Matrix3Xd& p_MQ, Eigen::VectorXd* u, MatrixX6d* J) {
  const CameraIntrinsics& c = stereo.left;
  const Eigen::Index n = p_MQ.cols();
  u->resize(4 * n);
  if (J != nullptr) J->resize(4 * n, 6);
  for (int eye = 0; eye < 2; ++eye) {
    const double b = eye == 0 ? 0.0 : stereo.baseline_m;
    const double cx = eye == 0 ? c.cx : stereo.right_cx_px;
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Vector3d arm = X_CM.linear() * p_MQ.col(k);
      const Eigen::Vector3d p = arm + X_CM.translation();
      if (!(p.z() > 0)) return false;
      const Eigen::Index row = 2 * n * eye + 2 * k;
      const double x = p.x() - b, inv_z = 1 / p.z();
      (*u)(row) = c.fx * x * inv_z + cx;
      (*u)(row + 1) = c.fy * p.y() * inv_z + c.cy;
      if (J == nullptr) continue;
      Eigen::Matrix<double, 2, 3> du_dp;
      du_dp << c.fx * inv_z, 0, -c.fx * x * inv_z * inv_z, 0, c.fy * inv_z,
          -c.fy * p.y() * inv_z * inv_z;
      Eigen::Matrix<double, 3, 6> dp_dxi;
      dp_dxi << -Skew(arm), Eigen::Matrix3d::Identity();
      J->block<2, 6>(row, 0) = du_dp * dp_dxi;
    }
  }
  return true;
}

Eigen::Isometry3d Perturbed(const Eigen::Isometry3d& X_CM, const Eigen::Matrix<double, 6, 1>& xi) {
  const double angle = xi.head<3>().norm();
  Eigen::Isometry3d out = X_CM;
  if (angle > 0) {
    out.linear() =
        Eigen::AngleAxisd(angle, xi.head<3>() / angle).toRotationMatrix() * X_CM.linear();
  }
  out.translation() += xi.tail<3>();
  return out;
}

struct Converged {
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
  double cost = std::numeric_limits<double>::infinity();  // The sum of squared residuals.
  int iterations = 0;
};

// Levenberg-Marquardt (Marquardt's scaling by diag(J^T J)) from X_start. The problem is small and
// well posed near the answer, so it converges in a few steps; it stops when a step changes the
// cost by less than 1e-14 of it or moves the pose by less than 1e-12 (radians, metres).
Converged Minimise(const Eigen::VectorXd& observed, const RectifiedStereo& stereo,
                   const Eigen::Matrix3Xd& p_MQ, const Eigen::Isometry3d& X_start,
                   int max_iterations) {
  Converged out;
  Eigen::VectorXd u;
  MatrixX6d J;
  if (!Project(X_start, stereo, p_MQ, &u, &J)) return out;
  out.X_CM = X_start;
  out.cost = (observed - u).squaredNorm();
  double lambda = 1e-3;
  for (; out.iterations < max_iterations; ++out.iterations) {
    const Eigen::VectorXd r = observed - u;
    const Eigen::Matrix<double, 6, 6> JtJ = J.transpose() * J;
    const Eigen::Matrix<double, 6, 1> Jtr = J.transpose() * r;
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::Matrix<double, 6, 6> A = JtJ;
      A.diagonal() *= 1 + lambda;
      const Eigen::Matrix<double, 6, 1> step = A.ldlt().solve(Jtr);
      const Eigen::Isometry3d X_try = Perturbed(out.X_CM, step);
      Eigen::VectorXd u_try;
      MatrixX6d J_try;
      const double cost_try = Project(X_try, stereo, p_MQ, &u_try, &J_try)
                                  ? (observed - u_try).squaredNorm()
                                  : std::numeric_limits<double>::infinity();
      if (cost_try <= out.cost) {
        const double gain = out.cost - cost_try;
        out.X_CM = X_try;
        out.cost = cost_try;
        u = u_try;
        J = J_try;
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        if (gain <= 1e-14 * cost_try || step.cwiseAbs().maxCoeff() < 1e-12) return out;
        break;
      }
      lambda *= 10;
    }
    if (!improved) return out;  // No step lowers the cost: at the minimum to round-off.
  }
  return out;
}

}  // namespace

Eigen::Matrix<double, 16, 1> ProjectMarkerCornersStereo(const Eigen::Isometry3d& X_CM,
                                                        const RectifiedStereo& stereo,
                                                        double marker_size_m) {
  CheckStereo(stereo, "ProjectMarkerCornersStereo");
  Eigen::VectorXd u;
  if (!Project(X_CM, stereo, MarkerCornersInMarker(marker_size_m), &u, nullptr))
    throw std::invalid_argument(
        "ProjectMarkerCornersStereo: a marker corner is not in front of "
        "the camera");
  return u;
}

StereoPoseFit FitPoseToStereoPoints(const StereoTargetPoints& points, const RectifiedStereo& stereo,
                                    const std::vector<Eigen::Isometry3d>& starts,
                                    const StereoPoseOptions& options) {
  const std::string who = "FitPoseToStereoPoints";
  CheckStereo(stereo, who);
  if (starts.empty()) throw std::invalid_argument(who + ": no starting pose");
  const Eigen::Index n = points.p_MQ.cols();
  if (points.left_px.cols() != n || points.right_px.cols() != n || n == 0)
    throw std::invalid_argument(who + ": " + std::to_string(n) + " points but " +
                                std::to_string(points.left_px.cols()) + " left and " +
                                std::to_string(points.right_px.cols()) + " right ones");
  if (!points.p_MQ.allFinite() || !points.left_px.allFinite() || !points.right_px.allFinite())
    throw std::invalid_argument(who + ": a point is not finite");
  Eigen::VectorXd observed(4 * n);
  observed.head(2 * n) = points.left_px.reshaped();
  observed.tail(2 * n) = points.right_px.reshaped();
  StereoPoseFit out;
  out.epipolar_rms_px = std::sqrt((points.left_px.row(1) - points.right_px.row(1)).squaredNorm() /
                                  static_cast<double>(n));
  out.reason = WhyRowsDisagree(out.epipolar_rms_px, options.max_epipolar_rms_px);
  if (!out.reason.empty()) return out;
  Converged best;
  for (size_t s = 0; s < starts.size(); ++s) {
    const Converged fit =
        Minimise(observed, stereo, points.p_MQ, starts[s], options.max_iterations);
    if (fit.cost < best.cost) {
      best = fit;
      out.start = static_cast<int>(s);
    }
  }
  if (!std::isfinite(best.cost)) {
    out.reason = "no starting pose has the target in front of the camera";
    return out;
  }
  out.X_CM = best.X_CM;
  out.iterations = best.iterations;
  Eigen::VectorXd u;
  Project(best.X_CM, stereo, points.p_MQ, &u, nullptr);
  const Eigen::VectorXd r = observed - u;
  out.reprojection_rms_px = std::sqrt(r.squaredNorm() / static_cast<double>(4 * n));
  out.left_rms_px = std::sqrt(r.head(2 * n).squaredNorm() / static_cast<double>(2 * n));
  out.right_rms_px = std::sqrt(r.tail(2 * n).squaredNorm() / static_cast<double>(2 * n));
  if (!(out.reprojection_rms_px <= options.max_reprojection_rms_px)) {
    std::ostringstream why;
    why << "the pose fits both eyes' points to " << out.reprojection_rms_px << " px RMS (left "
        << out.left_rms_px << ", right " << out.right_rms_px << "; at most "
        << options.max_reprojection_rms_px
        << "): a wrong baseline or focal length, a pair that is not rectified, or a point that "
           "is another's";
    out.reason = why.str();
    return out;
  }
  out.usable = true;
  return out;
}

StereoPoseFit FitMarkerPoseToStereoCorners(const StereoCorners& corners,
                                           const RectifiedStereo& stereo, const Board& board,
                                           const std::vector<Eigen::Isometry3d>& starts,
                                           const StereoPoseOptions& options) {
  if (const std::string why = board.WhyInvalid(); !why.empty())
    throw std::invalid_argument("FitMarkerPoseToStereoCorners: board: " + why);
  StereoTargetPoints points;
  points.p_MQ = MarkerCornersInMarker(board.marker_size_m);
  points.left_px.resize(2, 4);
  points.right_px.resize(2, 4);
  for (int k = 0; k < 4; ++k) {
    points.left_px.col(k) = corners.left_px[k];
    points.right_px.col(k) = corners.right_px[k];
  }
  return FitPoseToStereoPoints(points, stereo, starts, options);
}

MarkerPosePrediction PredictStereoPoseError(const Eigen::Isometry3d& X_CM,
                                            const RectifiedStereo& stereo, const Board& board,
                                            double sigma_px) {
  const std::string who = "PredictStereoPoseError";
  CheckStereo(stereo, who);
  if (const std::string why = board.WhyInvalid(); !why.empty())
    throw std::invalid_argument(who + ": board: " + why);
  return PredictStereoPointsPoseError(X_CM, MarkerCornersInMarker(board.marker_size_m), stereo,
                                      board, sigma_px);
}

MarkerPosePrediction PredictStereoPointsPoseError(const Eigen::Isometry3d& X_CM,
                                                  const Eigen::Matrix3Xd& p_MQ,
                                                  const RectifiedStereo& stereo, const Board& board,
                                                  double sigma_px, bool left_eye_only) {
  const std::string who = "PredictStereoPointsPoseError";
  CheckStereo(stereo, who);
  if (const std::string why = board.WhyInvalid(); !why.empty())
    throw std::invalid_argument(who + ": board: " + why);
  Eigen::VectorXd u;
  MatrixX6d J;
  if (!Project(X_CM, stereo, p_MQ, &u, &J))
    throw std::invalid_argument(who + ": a point is not in front of the camera");
  if (left_eye_only) J = MatrixX6d(J.topRows(2 * p_MQ.cols()));
  return MarkerPoseErrorFromJacobian(J, X_CM, board, sigma_px, who);
}

}  // namespace rigidcal
