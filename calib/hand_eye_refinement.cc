#include "calib/hand_eye_refinement.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "calib/metrics.h"
#include "calib/transform.h"

namespace rigidcal {
namespace {

double Median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  double median = values[mid];
  if (values.size() % 2 == 0) {
    median = (median + *std::max_element(values.begin(),
                                         values.begin() + static_cast<std::ptrdiff_t>(mid))) /
             2;
  }
  return median;
}

// X * [exp(w), v]: the local update of a pose by a 6-vector (rotation vector w, then translation v,
// both in X's own frame).
Eigen::Isometry3d Perturbed(const Eigen::Isometry3d& X, const Eigen::Matrix<double, 6, 1>& delta) {
  Eigen::Isometry3d D = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d w = delta.head<3>();
  if (w.norm() > 0) D.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  D.translation() = delta.tail<3>();
  return X * D;
}

struct Problem {
  const CameraIntrinsics& camera;
  const std::vector<CornerCapture>& captures;
  int residual_count = 0;

  // Residuals (observed - projected) stacked capture by capture, corner by corner, u then v.
  // False when a corner falls behind the camera.
  bool Residuals(const Eigen::Isometry3d& X_KC, const Eigen::Isometry3d& X_BkT,
                 Eigen::VectorXd* r) const {
    r->resize(residual_count);
    const Eigen::Isometry3d X_CK = X_KC.inverse();
    Eigen::Index row = 0;
    for (const CornerCapture& capture : captures) {
      const Eigen::Isometry3d X_CT = X_CK * capture.X_BkK.inverse() * X_BkT;
      for (Eigen::Index q = 0; q < capture.p_TQ.cols(); ++q) {
        const Eigen::Vector3d p_CQ = X_CT * Eigen::Vector3d(capture.p_TQ.col(q));
        if (!(p_CQ.z() > 0)) return false;
        const Eigen::Vector2d uv = ProjectToPixel(camera, p_CQ);
        (*r)[row++] = capture.uv(0, q) - uv.x();
        (*r)[row++] = capture.uv(1, q) - uv.y();
      }
    }
    return true;
  }
};

}  // namespace

OutlierRejection RejectHandEyeOutliers(const HandEyeMotions& motions,
                                       const Eigen::Isometry3d& X_KC) {
  const size_t m = motions.X_BkK.size();
  if (m != motions.X_CM.size() || m < 3) {
    throw std::invalid_argument(
        "RejectHandEyeOutliers: needs at least 3 captures with a pose each (" + std::to_string(m) +
        " ECM poses, " + std::to_string(motions.X_CM.size()) + " marker poses)");
  }
  OutlierRejection out;
  for (size_t j = 0; j < m; ++j) {
    std::vector<double> trans, rot;
    for (size_t i = 0; i < m; ++i) {
      if (i == j) continue;
      const Eigen::Isometry3d A = motions.X_BkK[i].inverse() * motions.X_BkK[j];
      const Eigen::Isometry3d B = motions.X_CM[i] * motions.X_CM[j].inverse();
      const Eigen::Isometry3d AX = A * X_KC, XB = X_KC * B;
      trans.push_back((AX.translation() - XB.translation()).norm());
      rot.push_back(RotationAngleBetween(AX.linear(), XB.linear()));
    }
    out.translation_residual_m.push_back(Median(trans));
    out.rotation_residual_rad.push_back(Median(rot));
  }
  const auto bound = [](const std::vector<double>& r, double floor) {
    const double median = Median(r);
    std::vector<double> deviation;
    for (double v : r) deviation.push_back(std::abs(v - median));
    return std::max(floor, median + 3.0 * 1.4826 * Median(deviation));
  };
  const double t_bound = bound(out.translation_residual_m, kOutlierFloorTranslation_m);
  const double r_bound = bound(out.rotation_residual_rad, kOutlierFloorRotation_rad);
  for (size_t j = 0; j < m; ++j) {
    const bool reject =
        out.translation_residual_m[j] > t_bound || out.rotation_residual_rad[j] > r_bound;
    (reject ? out.rejected : out.inliers).push_back(static_cast<int>(j));
  }
  return out;
}

Eigen::Isometry3d MeanTargetInBase(const std::vector<Eigen::Isometry3d>& X_BkK,
                                   const std::vector<Eigen::Isometry3d>& X_CT,
                                   const Eigen::Isometry3d& X_KC) {
  if (X_BkK.empty() || X_BkK.size() != X_CT.size()) {
    throw std::invalid_argument("MeanTargetInBase: " + std::to_string(X_BkK.size()) +
                                " ECM poses and " + std::to_string(X_CT.size()) +
                                " target poses (need the same number, at least 1)");
  }
  Eigen::Matrix3d R_sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d p_sum = Eigen::Vector3d::Zero();
  for (size_t j = 0; j < X_BkK.size(); ++j) {
    const Eigen::Isometry3d X_BkT = X_BkK[j] * X_KC * X_CT[j];
    R_sum += X_BkT.linear();
    p_sum += X_BkT.translation();
  }
  return MakeTransform(NearestRotation(R_sum), p_sum / static_cast<double>(X_BkK.size()));
}

RefinedHandEye RefineHandEyeOnCorners(const CameraIntrinsics& camera,
                                      const std::vector<CornerCapture>& captures,
                                      const Eigen::Isometry3d& X_KC0,
                                      const Eigen::Isometry3d& X_BkT0) {
  RefinedHandEye out;
  out.X_KC = X_KC0;
  out.X_BkT = X_BkT0;
  RefinementSummary& s = out.summary;
  if (const std::string why = camera.WhyInvalid(); !why.empty()) {
    s.reason = "invalid intrinsics: " + why;
    return out;
  }
  if (captures.size() < 3) {
    s.reason =
        "the refinement needs at least 3 captures; there are " + std::to_string(captures.size());
    return out;
  }
  Problem problem{camera, captures};
  for (size_t j = 0; j < captures.size(); ++j) {
    const CornerCapture& capture = captures[j];
    if (capture.p_TQ.cols() != capture.uv.cols() || capture.p_TQ.cols() < 4) {
      s.reason = "capture " + std::to_string(j) + " has " + std::to_string(capture.uv.cols()) +
                 " corners for " + std::to_string(capture.p_TQ.cols()) +
                 " target points (needs the same number, at least 4)";
      return out;
    }
    problem.residual_count += 2 * static_cast<int>(capture.uv.cols());
  }
  s.captures_used = static_cast<int>(captures.size());
  s.corners_used = problem.residual_count / 2;

  Eigen::VectorXd r;
  if (!problem.Residuals(out.X_KC, out.X_BkT, &r)) {
    s.reason = "a corner lies behind the camera at the starting estimate";
    return out;
  }
  double cost = r.squaredNorm();
  s.initial_rms_px = std::sqrt(cost / static_cast<double>(r.size()));
  double lambda = 1e-3;
  constexpr double kStep = 1e-7;
  constexpr int kMaxIterations = 100;
  Eigen::MatrixXd J(problem.residual_count, 12);
  Eigen::VectorXd r_plus, r_minus;
  const auto jacobian = [&]() {
    for (int k = 0; k < 12; ++k) {
      Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
      d[k % 6] = kStep;
      const bool camera_part = k < 6;
      const bool ok_plus =
          problem.Residuals(camera_part ? Perturbed(out.X_KC, d) : out.X_KC,
                            camera_part ? out.X_BkT : Perturbed(out.X_BkT, d), &r_plus);
      const bool ok_minus =
          problem.Residuals(camera_part ? Perturbed(out.X_KC, -d) : out.X_KC,
                            camera_part ? out.X_BkT : Perturbed(out.X_BkT, -d), &r_minus);
      if (!ok_plus || !ok_minus) return false;
      J.col(k) = (r_plus - r_minus) / (2 * kStep);
    }
    return true;
  };
  // The first-order covariance of X_KC's parameters, sigma^2 (J^T J)^-1 with sigma^2 estimated
  // from the final residuals (n - 12 degrees of freedom): the Cramer-Rao bound for Gaussian corner
  // noise, and the refinement's predicted error.
  const auto finish = [&]() {
    s.final_rms_px = std::sqrt(cost / static_cast<double>(r.size()));
    s.usable = out.X_KC.matrix().allFinite() && out.X_BkT.matrix().allFinite();
    if (!s.usable) {
      s.reason = "the refinement diverged (non-finite result)";
      return;
    }
    if (jacobian()) {
      const double sigma2 = cost / std::max(1.0, static_cast<double>(r.size()) - 12.0);
      const Eigen::MatrixXd covariance =
          sigma2 * (J.transpose() * J).ldlt().solve(Eigen::MatrixXd::Identity(12, 12));
      s.predicted_rotation_sd_rad = std::sqrt(covariance.block<3, 3>(0, 0).trace());
      s.predicted_translation_sd_m = std::sqrt(covariance.block<3, 3>(3, 3).trace());
    }
  };
  for (s.iterations = 0; s.iterations < kMaxIterations; ++s.iterations) {
    if (!jacobian()) {
      s.reason = "a corner moved behind the camera during the refinement";
      return out;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd Jtr = J.transpose() * r;
    bool improved = false;
    double step_norm = 0;
    for (int attempt = 0; attempt < 20 && !improved; ++attempt) {
      Eigen::MatrixXd H = JtJ;
      H.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
      // r = observed - projected, so d(r)/d(params) = J and the step solves H delta = -J^T r.
      const Eigen::VectorXd delta = H.ldlt().solve(-Jtr);
      if (!delta.allFinite()) break;
      const Eigen::Isometry3d X_KC = Perturbed(out.X_KC, delta.head<6>());
      const Eigen::Isometry3d X_BkT = Perturbed(out.X_BkT, delta.tail<6>());
      Eigen::VectorXd r_new;
      if (problem.Residuals(X_KC, X_BkT, &r_new) && r_new.squaredNorm() <= cost) {
        const double new_cost = r_new.squaredNorm();
        const double decrease = cost - new_cost;
        out.X_KC = X_KC;
        out.X_BkT = X_BkT;
        r = r_new;
        step_norm = delta.norm();
        improved = true;
        lambda = std::max(lambda / 10, 1e-12);
        if (decrease <= 1e-12 * cost || step_norm < 1e-12) {
          cost = new_cost;
          ++s.iterations;
          finish();
          return out;
        }
        cost = new_cost;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;  // no step decreases the cost: at the minimum to round-off
  }
  finish();
  return out;
}

}  // namespace rigidcal
