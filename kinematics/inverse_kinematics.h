#pragma once
// Inverse kinematics of the dVRK arms by damped least squares on the modified-DH model (Wampler
// 1986; Buss, "Introduction to inverse kinematics with Jacobian transpose, pseudoinverse and damped
// least squares methods", 2004, eq. 11), with the joint limits enforced by clamping every step.
//
// A PSM's insertion axis passes through its RCM, so a 6-DoF pose goal is often unreachable: the
// tool points at the target from the RCM and only the 2-DoF wrist can turn the tip. IkTask says
// what of the goal must be met: the whole pose, the position and the tip's approach axis (its z
// axis: 5 DoF), or the position alone (3 DoF). Frames: everything in the arm's base frame B, tip
// frame as ForwardKinematics gives it.

#include <Eigen/Geometry>
#include <string>

#include "kinematics/dvrk_kinematics.h"

namespace rigidcal::kinematics {

enum class IkTask { kPose, kPositionAndApproach, kPosition };

struct IkOptions {
  IkTask task = IkTask::kPose;
  int max_iterations = 300;
  /// Damping lambda of (J J^T + lambda^2 I), in the units of the weighted residual (metres).
  double damping = 1e-3;
  /// Converged when the position residual is below this and the orientation residual below
  /// orientation_tolerance_rad (the part of it the task asks for).
  double position_tolerance_m = 1e-10;
  double orientation_tolerance_rad = 1e-9;
  /// Rotation residuals are weighted by this length against position residuals: a 1 rad error
  /// counts as much as orientation_scale_m of position error.
  double orientation_scale_m = 0.05;
  /// Largest change of any joint in one iteration (radians or metres), for robustness far from the
  /// goal.
  double max_step = 0.1;
};

struct IkResult {
  bool converged = false;
  Eigen::VectorXd q;                    ///< The best joint values found, always within the limits.
  double position_residual_m = 0;       ///< |p_goal - p_tip(q)|.
  double orientation_residual_rad = 0;  ///< Angle left of what the task asks for (0 for kPosition).
  int iterations = 0;
  std::string why;  ///< Empty when converged; else why not (iteration limit, a joint at its limit).
};

/// The geometric Jacobian of the tip at q (6 x dof): rows 0-2 the tip origin's linear velocity,
/// rows 3-5 the tip's angular velocity, both expressed in B, per unit joint velocity.
Eigen::MatrixXd TipJacobian(const ArmModel& arm, const Eigen::VectorXd& q);

/// Solves for joint values that put the tip at X_BGoal (as far as options.task asks), starting from
/// q_seed (clamped into the limits first). Never throws for an unreachable goal: it reports it
/// (converged false, with residuals and why). Throws std::invalid_argument when q_seed's size is
/// not the arm's dof or X_BGoal is not finite.
IkResult SolveIk(const ArmModel& arm, const Eigen::Isometry3d& X_BGoal,
                 const Eigen::VectorXd& q_seed, const IkOptions& options = {});

/// q clamped into the arm's joint limits.
Eigen::VectorXd ClampToLimits(const ArmModel& arm, const Eigen::VectorXd& q);

}  // namespace rigidcal::kinematics
