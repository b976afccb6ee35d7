#include "rig/rig.h"

#include <gtest/gtest.h>

namespace rigidcal::rig {
namespace {

TEST(RigTest, UnreachableErrorNamesArmTargetAndResidual) {
  const UnreachableError error("PSM2", "dot 3", 0.0125, 0.0, "joint 2 at its limit");
  const std::string what = error.what();
  EXPECT_NE(what.find("PSM2"), std::string::npos) << what;
  EXPECT_NE(what.find("dot 3"), std::string::npos) << what;
  EXPECT_NE(what.find("12.5 mm"), std::string::npos) << what;
  EXPECT_NE(what.find("joint 2 at its limit"), std::string::npos) << what;
  EXPECT_EQ(error.arm(), "PSM2");
  EXPECT_DOUBLE_EQ(error.position_residual_m(), 0.0125);
}

TEST(RigTest, TouchTargetLabels) {
  EXPECT_EQ(TouchTarget{3}.label(), "dot 3");
  EXPECT_EQ(TouchTarget{0}.label(), "above");
  EXPECT_TRUE(TouchTarget{0}.is_above());
}

}  // namespace
}  // namespace rigidcal::rig
