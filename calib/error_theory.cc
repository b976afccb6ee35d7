#include "calib/error_theory.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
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
