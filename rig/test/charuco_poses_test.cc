#include "rig/charuco_poses.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace rigidcal::rig {
namespace {

// The default cell's geometry (models/cell.yaml): the ECM's RCM 0.25 m above W's origin, base z
// up; the camera 10 cm beside the endoscope, 12 cm behind its tip, tilted 10 degrees; the 8 x 6
// target of 25 mm squares centred on W, 3 mm above the board; the D435's colour camera.
struct Cell {
  kinematics::ArmModel ecm = kinematics::NominalEcm();
  Eigen::Isometry3d X_KC = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_BkT = Eigen::Isometry3d::Identity();
  CharucoTarget target;
  CameraIntrinsics camera;
  Cell() {
    X_KC.linear() = Eigen::AngleAxisd(-10 * std::numbers::pi / 180, Eigen::Vector3d::UnitY())
                        .toRotationMatrix();
    X_KC.translation() = Eigen::Vector3d(0.1, 0, -0.12);
    // T at the chessboard's corner, its y and z turned down (OpenCV's frame, calib/charuco_target.h).
    X_BkT.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
    X_BkT.translation() = Eigen::Vector3d(-0.1, 0.075, 0.003 - 0.25);
    camera.width = 1280;
    camera.height = 720;
    camera.fx = camera.fy = 920;
    camera.cx = 639.5;
    camera.cy = 359.5;
  }
};

double Angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(CharucoPosesTest, FifteenPosesInsideTheEnvelopeSeeTheTargetAndSpreadTheRotations) {
  const Cell cell;
  const CharucoPoseRule rule;
  const CharucoPosePlan plan = PlanCharucoPoses(cell.ecm, Eigen::Vector4d::Zero(), cell.X_KC,
                                                cell.X_BkT, cell.target, cell.camera, rule);
  ASSERT_EQ(plan.reason, "");
  ASSERT_EQ(plan.q.size(), 15u);
  EXPECT_TRUE(plan.q.front().isZero());
  double max_abs_roll = 0;
  for (const Eigen::VectorXd& q : plan.q) {
    for (int i = 0; i < 4; ++i) {
      EXPECT_GE(q[i], rule.joint_lower[i] - 1e-12);
      EXPECT_LE(q[i], rule.joint_upper[i] + 1e-12);
    }
    const Eigen::Isometry3d X_BkC = kinematics::ForwardKinematics(cell.ecm, q) * cell.X_KC;
    EXPECT_EQ(WhyTargetNotInView(cell.camera, cell.target, cell.X_BkT, X_BkC, rule.image_margin,
                                 rule.max_viewing_angle_rad),
              "");
    max_abs_roll = std::max(max_abs_roll, std::abs(q[3]));
  }
  // The roll range is used: farthest-point sampling reaches the envelope's roll limit.
  EXPECT_NEAR(max_abs_roll, 0.5, 1e-12);
  // Every pair of poses differs by a motion Tsai-Lenz can use (well above 1 degree), and the
  // rotation axes of the motions from the reference span 3-D.
  EXPECT_GT(plan.min_pairwise_angle_rad, 5 * std::numbers::pi / 180);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d R0 =
      (kinematics::ForwardKinematics(cell.ecm, plan.q[0]) * cell.X_KC).linear();
  for (size_t j = 1; j < plan.q.size(); ++j) {
    const Eigen::Matrix3d Rj =
        (kinematics::ForwardKinematics(cell.ecm, plan.q[j]) * cell.X_KC).linear();
    const Eigen::Vector3d axis = Eigen::AngleAxisd(R0.transpose() * Rj).axis();
    scatter += axis * axis.transpose();
    EXPECT_GT(Angle(R0, Rj), 5 * std::numbers::pi / 180);
  }
  const Eigen::Vector3d spread =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  EXPECT_GT(spread.minCoeff(), 0.5);  // of 14: no axis direction is missing
  // Deterministic.
  const CharucoPosePlan again = PlanCharucoPoses(cell.ecm, Eigen::Vector4d::Zero(), cell.X_KC,
                                                 cell.X_BkT, cell.target, cell.camera, rule);
  for (size_t j = 0; j < plan.q.size(); ++j) EXPECT_TRUE(plan.q[j] == again.q[j]);
}

TEST(CharucoPosesTest, ATargetOutOfViewIsAReasonNotPoses) {
  Cell cell;
  cell.X_BkT.translation().x() += 0.5;  // half a metre beside the view
  const CharucoPosePlan plan = PlanCharucoPoses(cell.ecm, Eigen::Vector4d::Zero(), cell.X_KC,
                                                cell.X_BkT, cell.target, cell.camera);
  EXPECT_TRUE(plan.q.empty());
  EXPECT_NE(plan.reason.find("reference pose"), std::string::npos) << plan.reason;
}

TEST(CharucoPosesTest, TooManyPosesForTheEnvelopeIsAReason) {
  const Cell cell;
  CharucoPoseRule rule;
  rule.joint_lower << 0, 0, 0, -0.02;  // only the roll may turn, by at most 0.02 rad: 5 poses
  rule.joint_upper << 0, 0, 0, 0.02;
  rule.roll_step_rad = 0.01;
  const CharucoPosePlan plan = PlanCharucoPoses(cell.ecm, Eigen::Vector4d::Zero(), cell.X_KC,
                                                cell.X_BkT, cell.target, cell.camera, rule);
  EXPECT_TRUE(plan.q.empty());
  EXPECT_NE(plan.reason.find("distinct ECM poses"), std::string::npos) << plan.reason;
}

}  // namespace
}  // namespace rigidcal::rig
