#pragma once
// Where a tip is sent to touch a point: the pose that the touching procedure, the simulated
// operator and the benchmarks all aim an instrument with.

#include <Eigen/Geometry>

namespace rigidcal::rig {

/// The tip pose X_BGoal, in the arm's base frame B (origin at the RCM), that reaches p_W (metres,
/// in W) for an arm whose base is at X_WB: its position inverse(X_WB) p_W, and its approach axis
/// (the tip's z) half-way between the instrument's direction from the RCM and W's -z, so that the
/// wrist bends by half the instrument's tilt, well inside its limits.
inline Eigen::Isometry3d ReachPoseInBase(const Eigen::Isometry3d& X_WB,
                                         const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_BTarget = X_WB.inverse() * p_W;
  const Eigen::Vector3d shaft_B = p_BTarget.normalized();  // from the RCM (base origin)
  const Eigen::Vector3d down_B = X_WB.linear().transpose() * -Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d approach_B = (shaft_B + down_B).normalized();
  Eigen::Isometry3d X_BGoal = Eigen::Isometry3d::Identity();
  X_BGoal.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), approach_B).toRotationMatrix();
  X_BGoal.translation() = p_BTarget;
  return X_BGoal;
}

}  // namespace rigidcal::rig
