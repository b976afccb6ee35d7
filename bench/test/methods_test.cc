#include "bench/methods.h"

#include <gtest/gtest.h>

#include "bench/test/fake_cell.h"
#include "calib/test/testing.h"

namespace rigidcal::bench {
namespace {

dataset::Estimate Usable(const Eigen::Isometry3d& X) {
  dataset::Estimate e;
  e.usable = true;
  e.X = X;
  return e;
}

dataset::CalibrationFile ExampleFile() {
  dataset::CalibrationFile file;
  const auto bases = testing::ExampleBases();
  for (const auto& [arm, X] : bases) {
    dataset::EstimatesByMethod a;
    a.method = "rigidcal";
    a.by_method.emplace_back("rigidcal", Usable(X));
    Eigen::Isometry3d shifted = X;
    shifted.translation().x() += 0.001;
    a.by_method.emplace_back("rigidcal_procrustes", Usable(shifted));
    file.arms.emplace_back(arm, a);
  }
  Eigen::Isometry3d X_KC = Eigen::Isometry3d::Identity();
  X_KC.translation() = Eigen::Vector3d(0.1, 0, -0.12);
  file.hand_eye.emplace_back("rigidcal", Usable(X_KC));
  file.hand_eye.emplace_back("rigidcal_procrustes", Usable(X_KC));
  file.hand_eye.emplace_back("tsai", Usable(X_KC));
  dataset::Estimate failed;
  failed.reason = "degenerate motions";
  file.hand_eye.emplace_back("opencv_andreff", failed);
  return file;
}

TEST(MethodsOf, PairsEachHandEyeWithItsArmMethodAndKeepsTheUnusable) {
  const std::vector<Method> methods = MethodsOf(ExampleFile());
  ASSERT_EQ(methods.size(), 4u);
  EXPECT_EQ(methods[0].arm_method, "rigidcal");
  EXPECT_EQ(methods[1].arm_method, "rigidcal_procrustes");
  EXPECT_NEAR(
      methods[1].X_WB.at("PSM1").translation().x() - methods[0].X_WB.at("PSM1").translation().x(),
      0.001, 1e-15);
  EXPECT_EQ(methods[2].arm_method, "rigidcal");  // AX = XB: the default touch registration
  EXPECT_TRUE(methods[2].usable);
  EXPECT_FALSE(methods[3].usable);
  EXPECT_NE(methods[3].reason.find("degenerate motions"), std::string::npos);
}

TEST(MethodsOf, AnUnusableArmRegistrationMakesTheMethodUnusable) {
  dataset::CalibrationFile file = ExampleFile();
  file.arms[1].second.by_method[1].second.usable = false;  // PSM2 by procrustes
  file.arms[1].second.by_method[1].second.reason = "collinear";
  const std::vector<Method> methods = MethodsOf(file);
  EXPECT_TRUE(methods[0].usable);
  EXPECT_FALSE(methods[1].usable);
  EXPECT_NE(methods[1].reason.find("collinear"), std::string::npos);
}

TEST(Method, TheChainOfStep3) {
  const Method method = MethodsOf(ExampleFile())[0];
  Eigen::Isometry3d X_BkK = Eigen::Isometry3d::Identity();
  X_BkK.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X_BkK.translation() = Eigen::Vector3d(0.01, 0.02, 0.03);
  const Eigen::Vector3d p_C(0.01, -0.02, 0.35);
  const Eigen::Vector3d expected = method.X_WB.at("ECM") * (X_BkK * (method.X_KC * p_C));
  EXPECT_TRUE(
      rigidcal::testing::CompareMatrices(method.CameraPointInW(X_BkK, p_C), expected, 1e-15));
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(method.WorldPointInBase("PSM1", expected),
                                                 method.X_WB.at("PSM1").inverse() * expected,
                                                 1e-15));
}

TEST(ReachGoal, PositionInTheBaseAndApproachHalfWayDown) {
  const Method method = MethodsOf(ExampleFile())[0];
  const Eigen::Vector3d p_W(0.02, 0.01, 0.005);
  const rig::CartesianGoal goal = ReachGoal(method, "PSM1", p_W);
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(method.X_WB.at("PSM1") * goal.X_BTip.translation(),
                                                 p_W, 1e-15));
  EXPECT_EQ(goal.constraint, rig::GoalConstraint::kPositionAndApproach);
  const Eigen::Vector3d approach_W = method.X_WB.at("PSM1").linear() * goal.X_BTip.linear().col(2);
  EXPECT_LT(approach_W.z(), 0);  // pointing down, towards the board
}

}  // namespace
}  // namespace rigidcal::bench
