#include "calib/stereo_pose.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "calib/transform.h"

namespace rigidcal {

namespace {

void CheckStereo(const RectifiedStereo& stereo, const std::string& who) {
  if (const std::string why = stereo.WhyInvalid(); !why.empty())
    throw std::invalid_argument(who + ": " + why);
}

// The 16 projections of the corners at X_CM and their Jacobian in (dtheta, dt), in closed form:
// for p = R p_MQ + t and an eye at x offset b, d(u, v)/dp = [fx / Z, 0, -fx (X - b) / Z^2;
// 0, fy / Z, -fy Y / Z^2] and dp/d(dtheta, dt) = [-[R p_MQ]x, I]. False when a corner is not in
// front of the camera.
bool Project(const Eigen::Isometry3d& X_CM, const RectifiedStereo& stereo,
             const Eigen::Matrix<double, 3, 4>& p_MQ, Eigen::Matrix<double, 16, 1>* u,
             Eigen::Matrix<double, 16, 6>* J) {
  const CameraIntrinsics& c = stereo.left;
  for (int eye = 0; eye < 2; ++eye) {
    const double b = eye == 0 ? 0.0 : stereo.baseline_m;
    const double cx = eye == 0 ? c.cx : stereo.right_cx_px;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d arm = X_CM.linear() * p_MQ.col(k);
      const Eigen::Vector3d p = arm + X_CM.translation();
      if (!(p.z() > 0)) return false;
      const int row = 8 * eye + 2 * k;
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
  Eigen::Isometry3d X_CM;
  double cost = std::numeric_limits<double>::infinity();  // The sum of squared residuals.
  int iterations = 0;
};

// Levenberg-Marquardt (Marquardt's scaling by diag(J^T J)) from X_start. The problem is small and
// well posed near the answer, so it converges in a few steps; it stops when a step changes the
// cost by less than 1e-14 of it or moves the pose by less than 1e-12 (radians, metres).
Converged Minimise(const Eigen::Matrix<double, 16, 1>& observed, const RectifiedStereo& stereo,
                   const Eigen::Matrix<double, 3, 4>& p_MQ, const Eigen::Isometry3d& X_start,
                   int max_iterations) {
  Converged out;
  Eigen::Matrix<double, 16, 1> u;
  Eigen::Matrix<double, 16, 6> J;
  if (!Project(X_start, stereo, p_MQ, &u, &J)) return out;
  out.X_CM = X_start;
  out.cost = (observed - u).squaredNorm();
  double lambda = 1e-3;
  for (; out.iterations < max_iterations; ++out.iterations) {
    const Eigen::Matrix<double, 16, 1> r = observed - u;
    const Eigen::Matrix<double, 6, 6> JtJ = J.transpose() * J;
    const Eigen::Matrix<double, 6, 1> Jtr = J.transpose() * r;
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::Matrix<double, 6, 6> A = JtJ;
      A.diagonal() *= 1 + lambda;
      const Eigen::Matrix<double, 6, 1> step = A.ldlt().solve(Jtr);
      const Eigen::Isometry3d X_try = Perturbed(out.X_CM, step);
      Eigen::Matrix<double, 16, 1> u_try;
      Eigen::Matrix<double, 16, 6> J_try;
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
  Eigen::Matrix<double, 16, 1> u;
  if (!Project(X_CM, stereo, MarkerCornersInMarker(marker_size_m), &u, nullptr))
    throw std::invalid_argument(
        "ProjectMarkerCornersStereo: a marker corner is not in front of "
        "the camera");
  return u;
}

StereoPoseFit FitMarkerPoseToStereoCorners(const StereoCorners& corners,
                                           const RectifiedStereo& stereo, const Board& board,
                                           const std::vector<Eigen::Isometry3d>& starts,
                                           const StereoPoseOptions& options) {
  const std::string who = "FitMarkerPoseToStereoCorners";
  CheckStereo(stereo, who);
  if (const std::string why = board.WhyInvalid(); !why.empty())
    throw std::invalid_argument(who + ": board: " + why);
  if (starts.empty()) throw std::invalid_argument(who + ": no starting pose");
  Eigen::Matrix<double, 16, 1> observed;
  for (int k = 0; k < 4; ++k) {
    if (!corners.left_px[k].allFinite() || !corners.right_px[k].allFinite())
      throw std::invalid_argument(who + ": corner " + std::to_string(k) + " is not finite");
    observed.segment<2>(2 * k) = corners.left_px[k];
    observed.segment<2>(8 + 2 * k) = corners.right_px[k];
  }
  const Eigen::Matrix<double, 3, 4> p_MQ = MarkerCornersInMarker(board.marker_size_m);
  StereoPoseFit out;
  out.epipolar_rms_px = EpipolarRmsPx(corners);
  out.reason = WhyRowsDisagree(out.epipolar_rms_px, options.max_epipolar_rms_px);
  if (!out.reason.empty()) return out;
  Converged best;
  for (size_t s = 0; s < starts.size(); ++s) {
    const Converged fit = Minimise(observed, stereo, p_MQ, starts[s], options.max_iterations);
    if (fit.cost < best.cost) {
      best = fit;
      out.start = static_cast<int>(s);
    }
  }
  if (!std::isfinite(best.cost)) {
    out.reason = "no starting pose has the marker in front of the camera";
    return out;
  }
  out.X_CM = best.X_CM;
  out.iterations = best.iterations;
  Eigen::Matrix<double, 16, 1> u;
  Project(best.X_CM, stereo, p_MQ, &u, nullptr);
  const Eigen::Matrix<double, 16, 1> r = observed - u;
  out.reprojection_rms_px = std::sqrt(r.squaredNorm() / 16);
  out.left_rms_px = std::sqrt(r.head<8>().squaredNorm() / 8);
  out.right_rms_px = std::sqrt(r.tail<8>().squaredNorm() / 8);
  if (!(out.reprojection_rms_px <= options.max_reprojection_rms_px)) {
    std::ostringstream why;
    why << "the pose fits both eyes' corners to " << out.reprojection_rms_px << " px RMS (left "
        << out.left_rms_px << ", right " << out.right_rms_px << "; at most "
        << options.max_reprojection_rms_px
        << "): a wrong baseline or focal length, a pair that is not rectified, or a corner that "
           "is another's";
    out.reason = why.str();
    return out;
  }
  out.usable = true;
  return out;
}

MarkerPosePrediction PredictStereoPoseError(const Eigen::Isometry3d& X_CM,
                                            const RectifiedStereo& stereo, const Board& board,
                                            double sigma_px) {
  const std::string who = "PredictStereoPoseError";
  CheckStereo(stereo, who);
  if (const std::string why = board.WhyInvalid(); !why.empty())
    throw std::invalid_argument(who + ": board: " + why);
  Eigen::Matrix<double, 16, 1> u;
  Eigen::Matrix<double, 16, 6> J;
  if (!Project(X_CM, stereo, MarkerCornersInMarker(board.marker_size_m), &u, &J))
    throw std::invalid_argument(who + ": a marker corner is not in front of the camera");
  return MarkerPoseErrorFromJacobian(J, X_CM, board, sigma_px, who);
}

}  // namespace rigidcal
