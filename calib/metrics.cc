#include "calib/metrics.h"

#include <cmath>

namespace rigidcal {

double RotationAngleBetween(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  const Eigen::Matrix3d R = R_a.transpose() * R_b;
  // sin(angle) = |vee(R - R^T)| / 2, cos(angle) = (trace(R) - 1) / 2.
  const Eigen::Vector3d axis_sin(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * axis_sin.norm(), 0.5 * (R.trace() - 1.0));
}

TransformError CompareTransforms(const Eigen::Isometry3d& estimate,
                                 const Eigen::Isometry3d& truth) {
  return {RotationAngleBetween(estimate.linear(), truth.linear()),
          (estimate.translation() - truth.translation()).norm()};
}

}  // namespace rigidcal
