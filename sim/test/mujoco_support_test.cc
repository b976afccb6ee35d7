#include "sim/mujoco_support.h"

#include <gtest/gtest.h>

#include <numbers>

#include "calib/test/testing.h"
#include "sim/test/mujoco_fixture.h"

namespace rigidcal::sim {
namespace {

using rigidcal::testing::CompareMatrices;
using testing::MujocoTest;

class MujocoSupportTest : public MujocoTest {};

TEST_F(MujocoSupportTest, PosesConvertFromMujocosConventions) {
  // A body turned by 90 deg about z (quaternion w-first) at (1, 2, 3): its point (1, 0, 0) is at
  // (1, 3, 3) in the world, through the quaternion and through MuJoCo's row-major xmat alike.
  const mjModel& model = Load(
      "<mujoco><worldbody><body name='b' pos='1 2 3' quat='0.70710678118654752 0 0 "
      "0.70710678118654752'><geom size='0.1'/></body></worldbody></mujoco>");
  const int b = mj_name2id(&model, mjOBJ_BODY, "b");
  const Eigen::Vector3d expected(1, 3, 3);
  EXPECT_TRUE(CompareMatrices(
      PoseFromMujoco(model.body_pos + 3 * b, model.body_quat + 4 * b) * Eigen::Vector3d(1, 0, 0),
      expected, 1e-12));
  EXPECT_TRUE(CompareMatrices(
      PoseFromMujocoFrame(data().xpos + 3 * b, data().xmat + 9 * b) * Eigen::Vector3d(1, 0, 0),
      expected, 1e-12));
}

TEST_F(MujocoSupportTest, PoseAttributesRoundTripToRoundOff) {
  std::mt19937 rng(3);
  const Eigen::Isometry3d X = rigidcal::testing::RandomTransform(rng, 0.5);
  const mjModel& model = Load("<mujoco><worldbody><body name='b' " + MjcfPoseAttributes(X) +
                              "><geom size='0.1'/></body></worldbody></mujoco>");
  // 17 significant digits reproduce every double; MuJoCo renormalises the quaternion (1e-16).
  EXPECT_TRUE(CompareMatrices(PoseFromMujocoFrame(data().xpos + 3, data().xmat + 9).matrix(),
                              X.matrix(), 1e-14));
  (void)model;
}

TEST_F(MujocoSupportTest, ErrorsAndWarningsBecomeExceptions) {
  EXPECT_THROW(LoadModelFromXml("<mujoco><worldbody><geom type='nonsense'/></worldbody></mujoco>"),
               MujocoError);
  try {
    LoadModelFromXml("<mujoco><worldbody><bad/></worldbody></mujoco>");
    FAIL() << "a bad element loaded";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("bad"), std::string::npos) << e.what();
  }
  EXPECT_THROW(mju_warning("a test warning"), MujocoError);
  EXPECT_THROW(mju_error("a test error"), MujocoError);
}

}  // namespace
}  // namespace rigidcal::sim
