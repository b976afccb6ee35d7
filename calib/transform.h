#pragma once
// Rigid transforms: construction, validation and the one conversion for ROS's x,y,z,w quaternions.
// See calib/frames.h for the naming of frames.

#include <Eigen/Geometry>
#include <string>

namespace rigidcal {

/// The pose of a frame: rotation R and translation p (metres).
Eigen::Isometry3d MakeTransform(const Eigen::Matrix3d& R, const Eigen::Vector3d& p);

/// The pose from a ROS-order quaternion (x, y, z, w) and a translation (metres).
/// Throws std::invalid_argument if any value is not finite or |q| differs from 1 by more than
/// `unit_tolerance` (the quaternion is normalised otherwise).
Eigen::Isometry3d TransformFromXyzw(const Eigen::Vector3d& p, const Eigen::Vector4d& q_xyzw,
                                    double unit_tolerance = 1e-6);

/// The ROS-order quaternion (x, y, z, w) of a transform's rotation, with w >= 0.
Eigen::Vector4d XyzwFromTransform(const Eigen::Isometry3d& X);

/// Checks that a 4x4 matrix is a rigid transform: finite, last row (0 0 0 1), rotation block
/// orthonormal within `tolerance` with determinant +1. Returns an empty string when it is, and what
/// is wrong otherwise.
std::string WhyNotRigid(const Eigen::Matrix4d& matrix, double tolerance = 1e-6);

/// The transform of a 4x4 matrix; throws std::invalid_argument with WhyNotRigid's reason. The
/// rotation block is re-orthonormalised (nearest rotation) so that round-off does not accumulate.
Eigen::Isometry3d TransformFromMatrix(const Eigen::Matrix4d& matrix, double tolerance = 1e-6);

/// The nearest rotation matrix (in the Frobenius norm) to M, through its SVD.
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& M);

/// The skew-symmetric matrix [v]x with [v]x w = v x w.
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

}  // namespace rigidcal
