#include "calib/error_theory.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "calib/transform.h"

namespace rigidcal {

double PredictedTreRms(const Eigen::Matrix3Xd& fiducials, double fle_rms_m,
                       const Eigen::Vector3d& p_FTarget) {
  const Eigen::Index n = fiducials.cols();
  if (n < 3) throw std::invalid_argument("PredictedTreRms: needs at least 3 fiducials");
  if (!(fle_rms_m >= 0)) throw std::invalid_argument("PredictedTreRms: FLE must be >= 0");
  const Eigen::Vector3d centroid = fiducials.rowwise().mean();
  const Eigen::Matrix3Xd centred = fiducials.colwise() - centroid;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(centred * centred.transpose());
  const Eigen::Vector3d r = p_FTarget - centroid;
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = eig.eigenvectors().col(k);
    // Squared distance of a point from the line through the centroid along `axis`.
    const double d2 = (r - r.dot(axis) * axis).squaredNorm();
    double f2 = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector3d q = centred.col(i);
      f2 += (q - q.dot(axis) * axis).squaredNorm();
    }
    f2 /= static_cast<double>(n);
    if (f2 <= 1e-18 * std::max(1.0, centred.squaredNorm())) {
      throw std::invalid_argument("PredictedTreRms: the fiducials are collinear");
    }
    sum += d2 / f2;
  }
  return fle_rms_m * std::sqrt((1.0 + sum / 3.0) / static_cast<double>(n));
}

double PredictedFreRms(int fiducial_count, double fle_rms_m) {
  if (fiducial_count < 3)
    throw std::invalid_argument("PredictedFreRms: needs at least 3 fiducials");
  return fle_rms_m * std::sqrt(1.0 - 2.0 / fiducial_count);
}

double PredictedTreRmsDotOne(const Board& board, double fle_rms_m,
                             const Eigen::Vector3d& p_WTarget) {
  if (const std::string why = board.WhyInvalid(); !why.empty()) {
    throw std::invalid_argument("PredictedTreRmsDotOne: invalid board: " + why);
  }
  if (!(fle_rms_m >= 0)) throw std::invalid_argument("PredictedTreRmsDotOne: FLE must be >= 0");
  const Eigen::Matrix3Xd p_WD = board.DotsInBoard();
  const double n = static_cast<double>(p_WD.cols());
  const double sigma2 = fle_rms_m * fle_rms_m / 3.0;
  const Eigen::Matrix2Xd Q = p_WD.topRows<2>();
  Eigen::Matrix2d J;
  J << 0, 1, -1, 0;
  Eigen::Matrix3d cov_theta = Eigen::Matrix3d::Zero();
  cov_theta.topLeftCorner<2, 2>() = sigma2 * J * (Q * Q.transpose()).inverse() * J.transpose();
  cov_theta(2, 2) = sigma2 * (1.0 - 1.0 / n) / Q.col(0).squaredNorm();
  const Eigen::Matrix3d S = Skew(p_WTarget);
  const double tre2 = 3.0 * sigma2 / n + (S.transpose() * cov_theta * S).trace();
  return std::sqrt(tre2);
}

}  // namespace rigidcal

namespace rigidcal {
namespace {

// p_C seen by `true_camera` and back-projected by `nominal` at its own depth: Phi of the header.
Eigen::Vector3d SeenThrough(const CameraIntrinsics& nominal, const CameraIntrinsics& true_camera,
                            const Eigen::Vector3d& p_C) {
  return BackProjectPixel(nominal, ProjectToPixel(true_camera, p_C), p_C.z());
}

}  // namespace

CameraPlaneErrorPrediction PredictedDepthPlaneCameraError(const Board& board,
                                                          const CameraIntrinsics& camera,
                                                          const Eigen::Isometry3d& X_CW,
                                                          double region_radius_m,
                                                          const CameraErrorLevels& levels) {
  const std::string where = "PredictedDepthPlaneCameraError: ";
  if (const std::string why = board.WhyInvalid(); !why.empty())
    throw std::invalid_argument(where + "invalid board: " + why);
  if (const std::string why = camera.WhyInvalid(); !why.empty())
    throw std::invalid_argument(where + "invalid camera: " + why);
  if (!(region_radius_m > 0))
    throw std::invalid_argument(where + "region radius " + std::to_string(region_radius_m) +
                                " m is not positive");
  for (const double level : {levels.depth_drift_m, levels.depth_ripple_m, levels.extrinsic_m,
                             levels.extrinsic_rad, levels.focal_px, levels.principal_px, levels.k1})
    if (!(level >= 0)) throw std::invalid_argument(where + "a level is negative or NaN");
  if (levels.depth_ripple_m > 0 && !(levels.depth_ripple_length_px > 0))
    throw std::invalid_argument(where + "the ripple's correlation length is not positive");
  CameraIntrinsics nominal = camera;
  nominal.distortion.clear();
  const Eigen::Vector3d c = X_CW.translation();
  const Eigen::Vector3d e_x = X_CW.linear().col(0), e_y = X_CW.linear().col(1);
  const Eigen::Vector3d n = X_CW.linear().col(2);
  const Eigen::Vector3d r = c.normalized();
  const double n_r = n.dot(r);
  if (!(c.z() > 0) || std::abs(n_r) < 1e-3)
    throw std::invalid_argument(where + "the board is behind the camera or seen edge-on");

  // The board points' in-plane second moment (mean of q q^T, board coordinates).
  const Eigen::Matrix3Xd dots = board.DotsInBoard();
  const double points = static_cast<double>(dots.cols() + 1);
  const Eigen::Matrix2d M2 = dots.topRows<2>() * dots.topRows<2>().transpose() / points;
  Eigen::Matrix<double, 3, 2> E;
  E << e_x, e_y;

  CameraPlaneErrorPrediction prediction;
  prediction.bias_m2 = std::pow(levels.depth_scale_bias * c.norm(), 2);

  // The board region, uniform on its disc (as the fast mode samples it), and the least-squares
  // weights W (3 x N) of the offset and in-plane gradient at the centre.
  constexpr int kRings = 16, kSpokes = 48;
  const int samples = kRings * kSpokes;
  Eigen::MatrixXd X(samples, 3);
  Eigen::VectorXd h(samples);  // the offset along n of a unit depth offset at each sample
  Eigen::Matrix2Xd pixels(2, samples);
  Eigen::Matrix3Xd p_CSample(3, samples);
  for (int i = 0, k = 0; i < kRings; ++i) {
    const double radius = region_radius_m * std::sqrt((i + 0.5) / kRings);
    for (int j = 0; j < kSpokes; ++j, ++k) {
      const double angle = 2 * std::numbers::pi * (j + 0.5 * (i % 2)) / kSpokes;
      const Eigen::Vector2d q(radius * std::cos(angle), radius * std::sin(angle));
      const Eigen::Vector3d p_C = c + E * q;
      X.row(k) << 1.0, q.x(), q.y();
      h(k) = n.dot(p_C / p_C.z());
      pixels.col(k) = ProjectToPixel(nominal, p_C);
      p_CSample.col(k) = p_C;
    }
  }
  const Eigen::MatrixXd W = (X.transpose() * X).ldlt().solve(X.transpose());
  // (offset, gradient) -> mean-square error at the board points.
  auto plane_error_m2 = [&](const Eigen::Matrix3d& covariance) {
    return covariance(0, 0) / (n_r * n_r) + (M2 * covariance.bottomRightCorner<2, 2>()).trace();
  };
  if (levels.depth_drift_m > 0) {
    const Eigen::Vector3d fit = W * h;
    prediction.drift_m2 =
        levels.depth_drift_m * levels.depth_drift_m * plane_error_m2(fit * fit.transpose());
  }
  if (levels.depth_ripple_m > 0) {
    const double L2 = levels.depth_ripple_length_px * levels.depth_ripple_length_px;
    Eigen::MatrixXd K(samples, samples);
    for (int i = 0; i < samples; ++i)
      for (int j = 0; j < samples; ++j)
        K(i, j) = std::exp(-(pixels.col(i) - pixels.col(j)).squaredNorm() / (2 * L2));
    const Eigen::MatrixXd Wh = W * h.asDiagonal();
    const Eigen::Matrix3d covariance = Wh * K * Wh.transpose();
    prediction.ripple_m2 =
        levels.depth_ripple_m * levels.depth_ripple_m * plane_error_m2(covariance);
  }
  prediction.extrinsic_m2 =
      (std::pow(levels.extrinsic_m, 2) + std::pow(levels.extrinsic_rad * n.cross(c).norm(), 2)) /
          (n_r * n_r) +
      std::pow(levels.extrinsic_rad, 2) * M2.trace();

  // Intrinsics: each parameter's response at its own sigma.
  for (int parameter = 0; parameter < 5; ++parameter) {
    CameraIntrinsics true_camera = nominal;
    double* value[4] = {&true_camera.fx, &true_camera.fy, &true_camera.cx, &true_camera.cy};
    const double sigma = parameter < 2   ? levels.focal_px
                         : parameter < 4 ? levels.principal_px
                                         : levels.k1;
    if (!(sigma > 0)) continue;
    if (parameter < 4) {
      *value[parameter] += sigma;
    } else {
      true_camera.distortion = {sigma, 0, 0, 0, 0};
    }
    // The colour ray through Phi(c); the depth plane fitted to Phi(board region), its offset along
    // n at the centre a and gradient g; the ray meets it off Phi(c) by (a - n . (Phi(c) - c)) /
    // (n . r) along r (the region's curvature under k1 is what tells a from n . (Phi(c) - c)).
    // The colour pose's centre: where the pose solver puts it is, to first order, the mean of its
    // four corners' moves (Phi(c) - c for a linear Phi; under k1 Phi curves across the marker,
    // which moves the fitted centre by g'' times the corners' spread, 0.03 mm at 0.2 off axis).
    Eigen::Vector3d seen_c = Eigen::Vector3d::Zero();
    for (const double sx : {-0.5, 0.5}) {
      for (const double sy : {-0.5, 0.5}) {
        const Eigen::Vector3d corner = c + board.marker_size_m * (sx * e_x + sy * e_y);
        seen_c += (SeenThrough(nominal, true_camera, corner) - corner) / 4;
      }
    }
    Eigen::VectorXd offsets(samples);
    for (int k = 0; k < samples; ++k) {
      const Eigen::Vector3d p_C = p_CSample.col(k);
      offsets(k) = n.dot(SeenThrough(nominal, true_camera, p_C) - p_C);
    }
    const Eigen::Vector3d fit = W * offsets;
    const Eigen::Vector3d dc = seen_c + (fit(0) - n.dot(seen_c)) / n_r * r;
    const Eigen::Vector2d g = fit.tail<2>();
    // The colour pose's turn about n. Near its centre the marker's image is the board axes R2 =
    // [e_x e_y] through the projection's derivative at the centre's normalised point x_c, P_c =
    // [I2 | -x_c] (times f / z): B = P_c R2. The true camera shows g's derivative Jg (g the map of
    // normalised points, nominal back-projection of the true projection) times that, at x_c' =
    // g(x_c); the pose solver explains it with a scale s and a small turn theta: to first order
    //   (Jg - I) P_c R2 - (P_c' - P_c) R2 = ds P_c R2 + P_c [theta]x R2,
    // four equations, four unknowns (least squares where the board faces the camera squarely and
    // the tilt is unobservable); the turn that stays is theta . n.
    auto g_of = [&](const Eigen::Vector2d& x) {
      return SeenThrough(nominal, true_camera, Eigen::Vector3d(x.x(), x.y(), 1)).head<2>().eval();
    };
    const Eigen::Vector2d x_c = c.head<2>() / c.z(), x_c_seen = g_of(x_c);
    constexpr double kStepNormalised = 1e-4;
    Eigen::Matrix2d Jg;
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Vector2d step = kStepNormalised * Eigen::Vector2d::Unit(axis);
      Jg.col(axis) = (g_of(x_c + step) - g_of(x_c - step)) / (2 * kStepNormalised);
    }
    auto projection_derivative = [](const Eigen::Vector2d& x) {
      Eigen::Matrix<double, 2, 3> P;
      P << 1, 0, -x.x(), 0, 1, -x.y();
      return P;
    };
    const Eigen::Matrix<double, 2, 3> P_c = projection_derivative(x_c);
    const Eigen::Matrix2d B = P_c * E;
    const Eigen::Matrix2d observed =
        (Jg - Eigen::Matrix2d::Identity()) * B - (projection_derivative(x_c_seen) - P_c) * E;
    Eigen::Matrix4d A;
    A.col(0) = B.reshaped();
    for (int axis = 0; axis < 3; ++axis)
      A.col(1 + axis) = (P_c * Skew(Eigen::Vector3d::Unit(axis)) * E).eval().reshaped();
    const Eigen::Vector4d solution =
        A.completeOrthogonalDecomposition().solve(observed.reshaped().eval());
    const double spin = solution.tail<3>().dot(n);
    prediction.intrinsics_m2 += dc.squaredNorm() + g.dot(M2 * g) + spin * spin * M2.trace();
  }
  prediction.rms_m = std::sqrt(prediction.bias_m2 + prediction.drift_m2 + prediction.ripple_m2 +
                               prediction.extrinsic_m2 + prediction.intrinsics_m2);
  return prediction;
}

}  // namespace rigidcal
