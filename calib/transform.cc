#include "calib/transform.h"

#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rigidcal {

Eigen::Isometry3d MakeTransform(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

Eigen::Isometry3d TransformFromXyzw(const Eigen::Vector3d& p, const Eigen::Vector4d& q_xyzw,
                                    double unit_tolerance) {
  if (!p.allFinite() || !q_xyzw.allFinite()) {
    throw std::invalid_argument("TransformFromXyzw: translation or quaternion is not finite");
  }
  const double norm = q_xyzw.norm();
  if (std::abs(norm - 1.0) > unit_tolerance) {
    std::ostringstream message;
    message << "TransformFromXyzw: quaternion (x y z w) = (" << q_xyzw.transpose()
            << ") is not a unit quaternion: |q| = " << norm;
    throw std::invalid_argument(message.str());
  }
  const Eigen::Quaterniond q(q_xyzw[3] / norm, q_xyzw[0] / norm, q_xyzw[1] / norm,
                             q_xyzw[2] / norm);
  return MakeTransform(q.toRotationMatrix(), p);
}

Eigen::Vector4d XyzwFromTransform(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.rotation());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return {q.x(), q.y(), q.z(), q.w()};
}

std::string WhyNotRigid(const Eigen::Matrix4d& matrix, double tolerance) {
  if (!matrix.allFinite()) return "the matrix has a value that is not finite";
  const Eigen::RowVector4d last_row = matrix.row(3);
  if ((last_row - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tolerance) {
    std::ostringstream message;
    message << "the last row is (" << last_row << "), not (0 0 0 1)";
    return message.str();
  }
  const Eigen::Matrix3d R = matrix.topLeftCorner<3, 3>();
  const double orthonormality = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  if (orthonormality > tolerance) {
    std::ostringstream message;
    message << "the rotation block is not orthonormal: |R^T R - I| = " << orthonormality;
    return message.str();
  }
  if (R.determinant() < 0) return "the rotation block has determinant -1 (a reflection)";
  return {};
}

Eigen::Isometry3d TransformFromMatrix(const Eigen::Matrix4d& matrix, double tolerance) {
  const std::string why = WhyNotRigid(matrix, tolerance);
  if (!why.empty()) throw std::invalid_argument("not a rigid transform: " + why);
  return MakeTransform(NearestRotation(matrix.topLeftCorner<3, 3>()),
                       matrix.topRightCorner<3, 1>());
}

Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& M) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace rigidcal
