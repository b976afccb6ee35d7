#include "kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rigidcal::kinematics {
namespace {

Eigen::Matrix3d SkewOf(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

struct Residual {
  Eigen::VectorXd error;     // weighted: position rows in metres, orientation rows scaled
  Eigen::MatrixXd jacobian;  // of the error's negative (so that dq = J^+ error)
  double position_m = 0;
  double orientation_rad = 0;
};

Residual Evaluate(const ArmModel& arm, const Eigen::Isometry3d& X_BGoal, const Eigen::VectorXd& q,
                  const IkOptions& options) {
  const Eigen::Isometry3d X_BTip = ForwardKinematics(arm, q);
  const Eigen::MatrixXd J = TipJacobian(arm, q);
  const double w = options.orientation_scale_m;
  const Eigen::Vector3d dp = X_BGoal.translation() - X_BTip.translation();
  Residual r;
  r.position_m = dp.norm();
  switch (options.task) {
    case IkTask::kPosition:
      r.error = dp;
      r.jacobian = J.topRows(3);
      break;
    case IkTask::kPositionAndApproach: {
      // e = z_tip x z_goal vanishes when the approach axes agree; d e/dt = [z_goal]x [z_tip]x
      // omega.
      const Eigen::Vector3d z_tip = X_BTip.linear().col(2), z_goal = X_BGoal.linear().col(2);
      const Eigen::Vector3d e = z_tip.cross(z_goal);
      r.orientation_rad = std::atan2(e.norm(), z_tip.dot(z_goal));
      r.error.resize(6);
      r.error << dp, -w * e;
      r.jacobian.resize(6, arm.dof());
      r.jacobian << J.topRows(3), w * SkewOf(z_goal) * SkewOf(z_tip) * J.bottomRows(3);
      break;
    }
    case IkTask::kPose: {
      const Eigen::AngleAxisd dR(X_BGoal.linear() * X_BTip.linear().transpose());
      r.orientation_rad = std::abs(dR.angle());
      r.error.resize(6);
      r.error << dp, w * dR.angle() * dR.axis();
      r.jacobian.resize(6, arm.dof());
      r.jacobian << J.topRows(3), w * J.bottomRows(3);
      break;
    }
  }
  return r;
}

}  // namespace

Eigen::VectorXd ClampToLimits(const ArmModel& arm, const Eigen::VectorXd& q) {
  Eigen::VectorXd clamped = q;
  for (int i = 0; i < arm.dof(); ++i) {
    const DhJoint& joint = arm.joints[static_cast<size_t>(i)];
    clamped[i] = std::clamp(q[i], joint.lower, joint.upper);
  }
  return clamped;
}

Eigen::MatrixXd TipJacobian(const ArmModel& arm, const Eigen::VectorXd& q) {
  const std::vector<Eigen::Isometry3d> frames = LinkFrames(arm, q);
  const Eigen::Vector3d p_BTip = (frames.back() * arm.X_LastTip).translation();
  Eigen::MatrixXd J(6, arm.dof());
  for (int i = 0; i < arm.dof(); ++i) {
    // In modified DH, joint i moves about (or along) the z axis of frame i, whose origin lies on
    // it.
    const Eigen::Isometry3d& X_Bi = frames[static_cast<size_t>(i)];
    const Eigen::Vector3d z = X_Bi.linear().col(2);
    if (arm.joints[static_cast<size_t>(i)].type == JointType::kRevolute) {
      J.col(i) << z.cross(p_BTip - X_Bi.translation()), z;
    } else {
      J.col(i) << z, Eigen::Vector3d::Zero();
    }
  }
  return J;
}

IkResult SolveIk(const ArmModel& arm, const Eigen::Isometry3d& X_BGoal,
                 const Eigen::VectorXd& q_seed, const IkOptions& options) {
  if (q_seed.size() != arm.dof()) {
    std::ostringstream message;
    message << "SolveIk(" << arm.name << "): seed has " << q_seed.size() << " values for "
            << arm.dof() << " joints";
    throw std::invalid_argument(message.str());
  }
  if (!X_BGoal.matrix().allFinite()) {
    throw std::invalid_argument("SolveIk(" + arm.name + "): the goal is not finite");
  }
  IkResult result;
  result.q = ClampToLimits(arm, q_seed);
  const double lambda2 = options.damping * options.damping;
  auto done = [&](const Residual& r) {
    return r.position_m <= options.position_tolerance_m &&
           (options.task == IkTask::kPosition ||
            r.orientation_rad <= options.orientation_tolerance_rad);
  };
  Residual r = Evaluate(arm, X_BGoal, result.q, options);
  for (; result.iterations < options.max_iterations && !done(r); ++result.iterations) {
    const Eigen::MatrixXd& J = r.jacobian;
    const Eigen::MatrixXd JJt =
        J * J.transpose() + lambda2 * Eigen::MatrixXd::Identity(J.rows(), J.rows());
    Eigen::VectorXd dq = J.transpose() * JJt.ldlt().solve(r.error);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) dq *= options.max_step / largest;
    result.q = ClampToLimits(arm, result.q + dq);
    r = Evaluate(arm, X_BGoal, result.q, options);
  }
  result.position_residual_m = r.position_m;
  result.orientation_residual_rad = options.task == IkTask::kPosition ? 0.0 : r.orientation_rad;
  result.converged = done(r);
  if (!result.converged) {
    std::ostringstream why;
    why << "no convergence in " << result.iterations << " iterations";
    for (int i = 0; i < arm.dof(); ++i) {
      const DhJoint& joint = arm.joints[static_cast<size_t>(i)];
      if (result.q[i] <= joint.lower || result.q[i] >= joint.upper) {
        why << "; joint " << i + 1 << " (" << joint.name << ") at its "
            << (result.q[i] <= joint.lower ? "lower" : "upper") << " limit " << result.q[i];
      }
    }
    result.why = why.str();
  }
  return result;
}

}  // namespace rigidcal::kinematics
