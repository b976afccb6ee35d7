#include "kinematics/dvrk_kinematics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>

#include "calib/test/testing.h"

namespace rigidcal::kinematics {
namespace {

TEST(DvrkKinematicsTest, PsmAtZeroPointsTheToolDownThroughTheRcm) {
  // With yaw, pitch and the wrist at zero the shaft runs along the base's -z through the RCM, and
  // the tip's distance below the RCM is q3 - 0.4318 (insertion offset) + 0.4162 (tool length)
  // + 0.0091 (the wrist link, straight at zero).
  const ArmModel psm = NominalPsm();
  const Eigen::Isometry3d X_BE = ForwardKinematics(psm, Eigen::VectorXd::Zero(6));
  // Inserting by dq moves the tip by dq along the shaft direction, away from the RCM.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[2] = 0.1;
  const Eigen::Isometry3d X_BE_inserted = ForwardKinematics(psm, q);
  const Eigen::Vector3d shaft = (X_BE_inserted.translation() - X_BE.translation()) / 0.1;
  EXPECT_NEAR(shaft.norm(), 1.0, 1e-12);
  EXPECT_NEAR(shaft.z(), -1.0, 1e-12) << "insertion goes along the base's -z at q = 0";
  // The tip lies on the shaft line through the RCM (base origin), at distance q3 - 0.4318 + 0.4162
  // plus the wrist's 9.1 mm, measured along the shaft.
  EXPECT_NEAR(X_BE_inserted.translation().head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(-X_BE_inserted.translation().z(), 0.1 - 0.4318 + 0.4162 + 0.0091, 1e-12);
}

TEST(DvrkKinematicsTest, OuterYawAndPitchRotateAboutTheRcm) {
  const ArmModel psm = NominalPsm();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q << 0.3, -0.2, 0.15, 0.0, 0.0, 0.0;
  const double distance = ForwardKinematics(psm, q).translation().norm();
  q[0] = -0.5;
  q[1] = 0.4;
  EXPECT_NEAR(ForwardKinematics(psm, q).translation().norm(), distance, 1e-12)
      << "with the wrist straight, the tip's distance from the RCM depends on insertion alone";
}

TEST(DvrkKinematicsTest, EcmTipDistanceIsInsertionPlusOffsets) {
  const ArmModel ecm = NominalEcm();
  Eigen::VectorXd q(4);
  q << 0.2, 0.3, 0.1, 0.4;
  EXPECT_NEAR(ForwardKinematics(ecm, q).translation().norm(), 0.1 - 0.3822 + 0.3829, 1e-12);
}

// set_endoscope_type (sawIntuitiveResearchKit): a 30 degree scope turns the tip frame about its x
// axis at the same point, -30 degrees for UP, +30 for DOWN.
TEST(DvrkKinematicsTest, EndoscopeTypeTurnsTheEcmTipAboutItsX) {
  Eigen::VectorXd q(4);
  q << 0.2, -0.3, 0.1, 0.4;
  const Eigen::Isometry3d X_BK0 = ForwardKinematics(NominalEcm(), q);
  for (const auto& [type, angle_deg] :
       {std::pair{EndoscopeType::kUp30, -30.0}, std::pair{EndoscopeType::kDown30, 30.0}}) {
    const Eigen::Isometry3d X_BK = ForwardKinematics(NominalEcm(type), q);
    EXPECT_TRUE(testing::CompareMatrices(X_BK.translation(), X_BK0.translation(), 1e-15))
        << "the same point";
    const Eigen::Matrix3d R_K0K = X_BK0.linear().transpose() * X_BK.linear();
    const Eigen::AngleAxisd turn(R_K0K);
    EXPECT_NEAR(turn.angle() * (turn.axis().x() > 0 ? 1 : -1) * 180 / std::numbers::pi, angle_deg,
                1e-12);
    EXPECT_NEAR(std::abs(turn.axis().x()), 1.0, 1e-12) << "about x";
    EXPECT_EQ(EndoscopeTypeFromName(EndoscopeTypeName(type)), type);
  }
  EXPECT_TRUE(testing::CompareTransforms(ForwardKinematics(NominalEcm(EndoscopeType::kStraight), q),
                                         X_BK0, 0, 0));
  EXPECT_EQ(EndoscopeTypeFromName("SCOPE_Classic_HD_UP"), EndoscopeType::kUp30);
  EXPECT_EQ(EndoscopeTypeFromName("SCOPE_Si_HD_STRAIGHT"), EndoscopeType::kStraight);
  EXPECT_EQ(EndoscopeTypeFromName("sideways"), std::nullopt);
}

TEST(DvrkKinematicsTest, LimitsAndSizesAreChecked) {
  const ArmModel ecm = NominalEcm();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  EXPECT_EQ(WhyOutOfLimits(ecm, q), "");
  q[1] = 1.2;
  EXPECT_NE(WhyOutOfLimits(ecm, q).find("pitch"), std::string::npos);
  EXPECT_THROW(ForwardKinematics(ecm, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

// The reach bound is an upper bound over the whole joint box (seeded samples, the corners of the
// box included by drawing each joint at a limit half of the time) and is attained: at full
// insertion with the wrist straight for both arms (the figures of facts.md's DH table).
TEST(DvrkKinematicsTest, MaxTipDistanceBoundsEveryReachableTipAndIsAttained) {
  std::mt19937 rng(19);
  for (const ArmModel& arm : {NominalPsm(), NominalEcm()}) {
    const double bound_m = MaxTipDistance_m(arm);
    double largest_m = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      Eigen::VectorXd q(arm.dof());
      for (int i = 0; i < arm.dof(); ++i) {
        const DhJoint& joint = arm.joints[static_cast<size_t>(i)];
        const double u = std::uniform_real_distribution<double>(0, 1)(rng);
        q[i] = u < 0.25  ? joint.lower
               : u < 0.5 ? joint.upper
                         : joint.lower + (u - 0.5) * 2 * (joint.upper - joint.lower);
      }
      largest_m = std::max(largest_m, ForwardKinematics(arm, q).translation().norm());
    }
    EXPECT_LE(largest_m, bound_m + 1e-12) << arm.name;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(arm.dof());
    q[2] = arm.joints[2].upper;
    EXPECT_NEAR(ForwardKinematics(arm, q).translation().norm(), bound_m, 1e-12) << arm.name;
  }
  EXPECT_NEAR(MaxTipDistance_m(NominalPsm()), 0.240 - 0.4318 + 0.4162 + 0.0091, 1e-15);
  EXPECT_NEAR(MaxTipDistance_m(NominalEcm()), 0.255 - 0.3822 + 0.3829, 1e-15);
}

}  // namespace
}  // namespace rigidcal::kinematics
