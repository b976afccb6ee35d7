#include "sim/arm_error.h"

#include <gtest/gtest.h>

#include "calib/frames.h"
#include "calib/test/testing.h"
#include "rig/reach.h"
#include "sim/config.h"

namespace rigidcal::sim {
namespace {

TEST(ArmErrorTest, ZeroErrorGivesTheNominalArm) {
  std::mt19937_64 rng(1);
  const kinematics::ArmModel psm = kinematics::NominalPsm();
  const SimulationConfig config = DefaultSimulationConfig();
  const TrueArm truth = DrawTrueArm(psm, DesignedBasePose(config.cell.arms.at("PSM1")), 0.0, rng);
  Eigen::VectorXd q(6);
  q << 0.1, -0.2, 0.12, 0.3, 0.2, -0.1;
  EXPECT_EQ(kinematics::ForwardKinematics(truth.model, q).matrix(),
            kinematics::ForwardKinematics(psm, q).matrix());
}

TEST(ArmErrorTest, DefaultPerturbationGivesTheConfiguredMeanTipErrorOnFreshSamples) {
  const SimulationConfig config = DefaultSimulationConfig();
  const double target_m = config.noise.kinematic_error_mean_mm * 1e-3;
  for (const std::string arm : {"PSM1", "PSM2", "ECM"}) {
    const kinematics::ArmModel nominal =
        arm == "ECM" ? kinematics::NominalEcm() : kinematics::NominalPsm(arm);
    const Eigen::Isometry3d X_WB = DesignedBasePose(config.cell.arms.at(arm));
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      std::mt19937_64 rng(seed);
      const TrueArm truth = DrawTrueArm(nominal, X_WB, target_m, rng);
      EXPECT_NEAR(truth.mean_tip_error_m, target_m, 1e-3 * target_m) << "scaled on its own samples";
      // On 200 fresh reachable poses the mean differs only by sampling: the tip error varies by
      // tens of per cent over the workspace, so the mean of 64 is within a few per cent; the
      // issue's 20 % is the bound.
      std::mt19937_64 fresh(1000 + seed);
      const double mean =
          MeanTipError(nominal, truth.model, WorkspaceSamples(nominal, X_WB, 200, fresh));
      EXPECT_NEAR(mean, target_m, 0.2 * target_m) << arm << " seed " << seed;
    }
  }
}

TEST(ArmErrorTest, ReachGoalAimsTheTipBetweenTheShaftAndDown) {
  const SimulationConfig config = DefaultSimulationConfig();
  const Eigen::Isometry3d X_WB = DesignedBasePose(config.cell.arms.at("PSM1"));
  const Eigen::Isometry3d X_BGoal = rig::ReachPoseInBase(X_WB, Eigen::Vector3d(0.05, 0, 0));
  EXPECT_LT((X_WB * X_BGoal.translation() - Eigen::Vector3d(0.05, 0, 0)).norm(), 1e-12);
  const Eigen::Vector3d approach_W = X_WB.linear() * X_BGoal.linear().col(2);
  const Eigen::Vector3d shaft_W = (Eigen::Vector3d(0.05, 0, 0) - X_WB.translation()).normalized();
  EXPECT_NEAR(approach_W.dot(-Eigen::Vector3d::UnitZ()), approach_W.dot(shaft_W), 1e-12)
      << "half-way: equal angles to down and to the shaft";
}

}  // namespace
}  // namespace rigidcal::sim
