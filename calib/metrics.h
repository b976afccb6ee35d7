#pragma once
// How far an estimated transform is from the truth.

#include <Eigen/Geometry>

namespace rigidcal {

struct TransformError {
  double rotation_rad = 0;   ///< Geodesic angle of R_estimate^T R_truth, in [0, pi].
  double translation_m = 0;  ///< |p_estimate - p_truth|.
};

/// The error of `estimate` against `truth`, both poses of the same frame in the same frame.
TransformError CompareTransforms(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth);

/// The geodesic angle between two rotations, acos((trace(R_a^T R_b) - 1) / 2), computed through
/// atan2 so that it stays accurate for small angles.
double RotationAngleBetween(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

}  // namespace rigidcal
