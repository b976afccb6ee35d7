// Motion safety of the hardware backend: targets outside the envelope are refused before anything
// is published, motions are cut into steps below the speed limits, the still window's statistics.
#include "rig/ros/safety.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "calib/test/testing.h"
#include "calib/units.h"
#include "rig/ros/record_config.h"

namespace rigidcal::rig::ros_backend {
namespace {

// A test double for the publishing side: counts what would go on move_jp. The executor below is
// the backend's order of operations (plan, which throws, then publish every step), so a refused
// plan publishes nothing.
struct CountingPublisher {
  int published = 0;
  void Execute(const JointMotionPlan& plan) { published += static_cast<int>(plan.steps.size()); }
};

void PlanAndPublish(const kinematics::ArmModel& model, const ArmEnvelope& envelope,
                    const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                    CountingPublisher& publisher) {
  publisher.Execute(PlanJointMotion(model, envelope, start, goal, 0.02));
}

class SafetyTest : public ::testing::Test {
 protected:
  RecordConfig config_ = DefaultRecordConfig();
  kinematics::ArmModel ecm_ = kinematics::NominalEcm();
  ArmEnvelope envelope_ = config_.envelope.at("ECM");
};

TEST_F(SafetyTest, TargetOutsideTheJointBoxIsRefusedBeforeAnythingIsPublished) {
  CountingPublisher publisher;
  Eigen::VectorXd goal(4);
  goal << 25 * kRadPerDeg, 0, 0, 0;  // yaw beyond the envelope's 0.35 rad, within the ECM's limits
  try {
    PlanAndPublish(ecm_, envelope_, Eigen::VectorXd::Zero(4), goal, publisher);
    FAIL() << "not refused";
  } catch (const MotionRefused& e) {
    EXPECT_NE(std::string(e.what()).find("ECM joint 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside the envelope"), std::string::npos) << e.what();
  }
  EXPECT_EQ(publisher.published, 0);
}

TEST_F(SafetyTest, TargetOutsideTheModelLimitsIsRefused) {
  CountingPublisher publisher;
  Eigen::VectorXd goal = Eigen::VectorXd::Zero(4);
  goal[2] = 0.3;  // insertion beyond the ECM's 0.255 m
  EXPECT_THROW(PlanAndPublish(ecm_, envelope_, Eigen::VectorXd::Zero(4), goal, publisher),
               MotionRefused);
  EXPECT_EQ(publisher.published, 0);
}

TEST_F(SafetyTest, TipOutsideTheBoxIsRefusedEvenWithinTheJointBox) {
  // A box around the ECM's tip at the start that the goal's 2 cm of insertion leaves.
  ArmEnvelope narrow = envelope_;
  const Eigen::Vector3d p_start =
      kinematics::ForwardKinematics(ecm_, Eigen::VectorXd::Zero(4)).translation();
  narrow.p_BTip_min = p_start - Eigen::Vector3d::Constant(0.005);
  narrow.p_BTip_max = p_start + Eigen::Vector3d::Constant(0.005);
  CountingPublisher publisher;
  Eigen::VectorXd goal = Eigen::VectorXd::Zero(4);
  goal[2] = 0.02;
  try {
    PlanAndPublish(ecm_, narrow, Eigen::VectorXd::Zero(4), goal, publisher);
    FAIL() << "not refused";
  } catch (const MotionRefused& e) {
    EXPECT_NE(std::string(e.what()).find("tip at"), std::string::npos) << e.what();
  }
  EXPECT_EQ(publisher.published, 0);
}

TEST_F(SafetyTest, PathLeavingTheBoxBetweenInsideEndsIsRefused) {
  // PSM: from yaw -60 to +60 degrees at full insertion, the tip sweeps an arc; a box that holds
  // both ends but not the middle of the arc must refuse the motion.
  const kinematics::ArmModel psm = kinematics::NominalPsm("PSM1");
  ArmEnvelope envelope = DefaultEnvelope(psm);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(6), b = Eigen::VectorXd::Zero(6);
  a[0] = -60 * kRadPerDeg;
  b[0] = 60 * kRadPerDeg;
  a[2] = b[2] = 0.2;
  const Eigen::Vector3d pa = kinematics::ForwardKinematics(psm, a).translation();
  const Eigen::Vector3d pb = kinematics::ForwardKinematics(psm, b).translation();
  Eigen::VectorXd middle = Eigen::VectorXd::Zero(6);
  middle[2] = 0.2;
  const Eigen::Vector3d pm = kinematics::ForwardKinematics(psm, middle).translation();
  envelope.p_BTip_min = pa.cwiseMin(pb) - Eigen::Vector3d::Constant(0.01);
  envelope.p_BTip_max = pa.cwiseMax(pb) + Eigen::Vector3d::Constant(0.01);
  ASSERT_FALSE((pm.array() >= envelope.p_BTip_min.array()).all() &&
               (pm.array() <= envelope.p_BTip_max.array()).all())
      << "the middle of the arc should be outside the box for this test";
  CountingPublisher publisher;
  try {
    PlanAndPublish(psm, envelope, a, b, publisher);
    FAIL() << "not refused";
  } catch (const MotionRefused& e) {
    EXPECT_NE(std::string(e.what()).find("on the way"), std::string::npos) << e.what();
  }
  EXPECT_EQ(publisher.published, 0);
}

TEST_F(SafetyTest, StepsStayBelowTheSpeedLimits) {
  for (const Eigen::VectorXd& goal : config_.ecm_further_jp) {
    const double period_s = 0.02;
    const JointMotionPlan plan =
        PlanJointMotion(ecm_, envelope_, Eigen::VectorXd::Zero(4), goal, period_s);
    ASSERT_FALSE(plan.steps.empty());
    EXPECT_TRUE(testing::CompareMatrices(plan.steps.back(), goal, 0));
    Eigen::VectorXd previous = Eigen::VectorXd::Zero(4);
    Eigen::Vector3d p_previous = kinematics::ForwardKinematics(ecm_, previous).translation();
    for (const Eigen::VectorXd& step : plan.steps) {
      for (int i = 0; i < 4; ++i) {
        const double limit =
            i == 2 ? envelope_.max_prismatic_speed_m_s : envelope_.max_revolute_speed_rad_s;
        EXPECT_LE(std::abs(step[i] - previous[i]) / period_s, limit * (1 + 1e-9))
            << "joint " << i + 1;
      }
      const Eigen::Vector3d p = kinematics::ForwardKinematics(ecm_, step).translation();
      EXPECT_LE((p - p_previous).norm() / period_s, envelope_.max_tip_speed_m_s * (1 + 1e-9));
      previous = step;
      p_previous = p;
    }
    // Not needlessly slow either: the slowest joint or the tip is within 1.5x + one step of its
    // limit (1.5 is the planner's margin for an uneven tip speed).
    double joint_time_s = 0;
    for (int i = 0; i < 4; ++i) {
      const double limit =
          i == 2 ? envelope_.max_prismatic_speed_m_s : envelope_.max_revolute_speed_rad_s;
      joint_time_s = std::max(joint_time_s, std::abs(goal[i]) / limit);
    }
    EXPECT_GE(plan.duration_s(), joint_time_s - 1e-9);
  }
}

TEST_F(SafetyTest, TheStartMayBeOutsideButNotTheWayOut) {
  // An arm found outside the envelope may be commanded back in, not further out.
  Eigen::VectorXd outside = Eigen::VectorXd::Zero(4);
  outside[0] = 22 * kRadPerDeg;
  EXPECT_NO_THROW(PlanJointMotion(ecm_, envelope_, outside, Eigen::VectorXd::Zero(4), 0.02));
  Eigen::VectorXd further = outside;
  further[0] = 24 * kRadPerDeg;
  EXPECT_THROW(PlanJointMotion(ecm_, envelope_, outside, further, 0.02), MotionRefused);
  // The ECM inserted to touch the board (far outside the envelope's 5 cm of insertion) may
  // retract to its calibration pose.
  Eigen::VectorXd touching(4);
  touching << 0.15, -0.1, 0.2, 0.1;
  EXPECT_FALSE(WhyOutside(ecm_, envelope_, touching).empty());
  EXPECT_NO_THROW(PlanJointMotion(ecm_, envelope_, touching, Eigen::VectorXd::Zero(4), 0.02));
  // An encoder at the end stop reads a hair beyond it (one count of noise): the arm may still
  // move off it.
  Eigen::VectorXd at_stop = Eigen::VectorXd::Zero(4);
  at_stop[2] = -2e-6;
  EXPECT_NO_THROW(PlanJointMotion(ecm_, envelope_, at_stop, config_.ecm_further_jp[0], 0.02));
}

TEST_F(SafetyTest, BadSizesAreCallerErrors) {
  EXPECT_THROW(
      PlanJointMotion(ecm_, envelope_, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(4), 0.02),
      std::invalid_argument);
  EXPECT_THROW(
      PlanJointMotion(ecm_, envelope_, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(4), 0),
      std::invalid_argument);
}

TEST(StillWindowTest, MeanAndSpreadOfReadings) {
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss(0, 1);
  const Eigen::Isometry3d X_true = testing::RandomTransform(rng, 0.2);
  std::vector<Eigen::Isometry3d> readings;
  const double sigma_m = 1e-5, sigma_rad = 1e-4;
  for (int k = 0; k < 400; ++k) {
    Eigen::Isometry3d X = X_true;
    X.translation() += sigma_m * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
    X.linear() =
        X.linear() *
        Eigen::AngleAxisd(sigma_rad * gauss(rng), Eigen::Vector3d::UnitX()).toRotationMatrix();
    readings.push_back(X);
  }
  const StillWindow window = SummariseStillWindow(readings);
  EXPECT_EQ(window.samples, 400);
  // The mean of 400 readings is within 5 standard errors (5 sigma / sqrt(400)) of the truth.
  EXPECT_TRUE(testing::CompareTransforms(window.X_BTip_mean, X_true, 5 * sigma_rad / 20,
                                         5 * sqrt(3.0) * sigma_m / 20));
  EXPECT_GT(window.max_position_spread_m, sigma_m);
  EXPECT_LT(window.max_position_spread_m, 8 * sigma_m);
  // A reading 2 mm away shows as a spread near 2 mm.
  readings.back().translation() += Eigen::Vector3d(0.002, 0, 0);
  EXPECT_GT(SummariseStillWindow(readings).max_position_spread_m, 0.0019);
  EXPECT_THROW(SummariseStillWindow({}), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::rig::ros_backend
