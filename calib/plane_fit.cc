#include "calib/plane_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rigidcal {

PlaneFit FitPlane(const Eigen::Matrix3Xd& points) {
  if (points.cols() < 3) {
    throw std::invalid_argument("FitPlane: needs at least 3 points, got " +
                                std::to_string(points.cols()));
  }
  if (!points.allFinite()) throw std::invalid_argument("FitPlane: a point is not finite");
  PlaneFit fit;
  fit.centroid = points.rowwise().mean();
  const Eigen::Matrix3Xd A = points.colwise() - fit.centroid;
  // For large clouds the 3 x 3 scatter A A^T has the same left singular vectors at a fraction of
  // the cost; its eigenvalues are the squared singular values. For the handful of touched dots the
  // SVD of A itself keeps full precision (exact data must come back to 1e-9).
  if (points.cols() <= 64) {
    const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(A, Eigen::ComputeFullU);
    fit.singular_values = svd.singularValues();
    fit.normal = svd.matrixU().col(2);
  } else {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A * A.transpose());
    // Eigenvalues ascending: reverse into descending singular values.
    const Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0.0);
    fit.singular_values << std::sqrt(lambda[2]), std::sqrt(lambda[1]), std::sqrt(lambda[0]);
    fit.normal = eig.eigenvectors().col(0);
  }
  fit.rms_m = fit.singular_values[2] / std::sqrt(static_cast<double>(points.cols()));
  return fit;
}

}  // namespace rigidcal
