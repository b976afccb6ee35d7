#include "kinematics/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "calib/test/testing.h"

namespace rigidcal::kinematics {
namespace {

using rigidcal::testing::CompareMatrices;
using rigidcal::testing::CompareTransforms;

// Joint values uniformly inside the middle half of each joint's range, away from the limits, where
// a goal made by forward kinematics is certainly reachable.
Eigen::VectorXd RandomInnerJoints(const ArmModel& arm, std::mt19937& rng) {
  Eigen::VectorXd q(arm.dof());
  for (int i = 0; i < arm.dof(); ++i) {
    const DhJoint& joint = arm.joints[static_cast<size_t>(i)];
    const double middle = 0.5 * (joint.lower + joint.upper),
                 half = 0.25 * (joint.upper - joint.lower);
    q[i] = std::uniform_real_distribution<double>(middle - half, middle + half)(rng);
  }
  return q;
}

TEST(InverseKinematicsTest, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  for (const ArmModel& arm : {NominalPsm(), NominalEcm()}) {
    const Eigen::VectorXd q = RandomInnerJoints(arm, rng);
    const Eigen::MatrixXd J = TipJacobian(arm, q);
    const double h = 1e-6;
    for (int i = 0; i < arm.dof(); ++i) {
      Eigen::VectorXd q_plus = q, q_minus = q;
      q_plus[i] += h;
      q_minus[i] -= h;
      const Eigen::Isometry3d X_plus = ForwardKinematics(arm, q_plus);
      const Eigen::Isometry3d X_minus = ForwardKinematics(arm, q_minus);
      const Eigen::Vector3d v = (X_plus.translation() - X_minus.translation()) / (2 * h);
      const Eigen::AngleAxisd dR(X_plus.linear() * X_minus.linear().transpose());
      const Eigen::Vector3d w = dR.angle() * dR.axis() / (2 * h);
      // Central differences err by O(h^2 |d3 f|) ~ 1e-12 plus round-off ~ 1e-16 / h = 1e-10.
      EXPECT_TRUE(CompareMatrices(J.col(i).head<3>(), v, 1e-8)) << arm.name << " joint " << i + 1;
      EXPECT_TRUE(CompareMatrices(J.col(i).tail<3>(), w, 1e-8)) << arm.name << " joint " << i + 1;
    }
  }
}

TEST(InverseKinematicsTest, RecoversReachableGoalsForEveryTask) {
  std::mt19937 rng(11);
  std::normal_distribution<double> jitter(0.0, 0.05);
  for (const ArmModel& arm : {NominalPsm(), NominalEcm()}) {
    for (IkTask task : {IkTask::kPosition, IkTask::kPositionAndApproach, IkTask::kPose}) {
      for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd q_true = RandomInnerJoints(arm, rng);
        const Eigen::Isometry3d X_BGoal = ForwardKinematics(arm, q_true);
        Eigen::VectorXd q_seed = q_true;
        for (int i = 0; i < arm.dof(); ++i) q_seed[i] += jitter(rng);
        IkOptions options;
        options.task = task;
        const IkResult result = SolveIk(arm, X_BGoal, q_seed, options);
        ASSERT_TRUE(result.converged)
            << arm.name << " task " << static_cast<int>(task) << ": " << result.why;
        EXPECT_EQ(WhyOutOfLimits(arm, result.q), "");
        const Eigen::Isometry3d X_BTip = ForwardKinematics(arm, result.q);
        // The solver stops at 1e-10 m; its report is what forward kinematics says.
        EXPECT_LT((X_BTip.translation() - X_BGoal.translation()).norm(), 1e-9);
        EXPECT_NEAR(result.position_residual_m,
                    (X_BTip.translation() - X_BGoal.translation()).norm(), 1e-15);
        if (task == IkTask::kPose) {
          EXPECT_TRUE(CompareTransforms(X_BTip, X_BGoal, 1e-8, 1e-9));
        } else if (task == IkTask::kPositionAndApproach) {
          EXPECT_GT(X_BTip.linear().col(2).dot(X_BGoal.linear().col(2)), 1 - 1e-12);
        }
      }
    }
  }
}

TEST(InverseKinematicsTest, UnreachableGoalsAreReportedNotThrown) {
  const ArmModel psm = NominalPsm();
  Eigen::Isometry3d X_BGoal = Eigen::Isometry3d::Identity();
  X_BGoal.translation() = Eigen::Vector3d(0, 0, -0.5);  // insertion tops out at 0.2335 m
  IkOptions options;
  options.task = IkTask::kPosition;
  const IkResult result = SolveIk(psm, X_BGoal, Eigen::VectorXd::Zero(6), options);
  EXPECT_FALSE(result.converged);
  // The nearest reachable point along -z is the fully inserted tip, 0.5 - 0.2335 = 0.2665 m short.
  EXPECT_NEAR(result.position_residual_m, 0.5 - (0.240 - 0.4318 + 0.4162 + 0.0091), 1e-6);
  EXPECT_NE(result.why.find("outer_insertion"), std::string::npos) << result.why;
  EXPECT_EQ(WhyOutOfLimits(psm, result.q), "");
  EXPECT_THROW(SolveIk(psm, X_BGoal, Eigen::VectorXd::Zero(4)), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::kinematics
