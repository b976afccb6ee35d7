#include "sim/urdf_arm.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "calib/test/testing.h"

namespace rigidcal::sim {
namespace {

using rigidcal::testing::CompareTransforms;

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(UrdfArmTest, CheckedInModelsAreTheGeneratorsOutput) {
  EXPECT_EQ(ReadText(ModelsDirectory() / "psm.urdf"), ArmUrdf(kinematics::NominalPsm("PSM")))
      << "models/psm.urdf is stale: run build/sim/rigidcal_write_models";
  EXPECT_EQ(ReadText(ModelsDirectory() / "ecm.urdf"), ArmUrdf(kinematics::NominalEcm()))
      << "models/ecm.urdf is stale: run build/sim/rigidcal_write_models";
}

TEST(UrdfArmTest, UrdfKinematicsEqualTheDhTable) {
  std::mt19937 rng(5);
  for (const auto& [file, dh] : {std::pair{"psm.urdf", kinematics::NominalPsm("PSM")},
                                 std::pair{"ecm.urdf", kinematics::NominalEcm()}}) {
    const UrdfArm urdf = ReadArmUrdf(ModelsDirectory() / file);
    ASSERT_EQ(static_cast<int>(urdf.joints.size()), dh.dof());
    for (int i = 0; i < dh.dof(); ++i) {
      EXPECT_EQ(urdf.joints[static_cast<size_t>(i)].lower, dh.joints[static_cast<size_t>(i)].lower);
      EXPECT_EQ(urdf.joints[static_cast<size_t>(i)].upper, dh.joints[static_cast<size_t>(i)].upper);
    }
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::VectorXd q(dh.dof());
      for (int i = 0; i < dh.dof(); ++i) {
        const auto& joint = dh.joints[static_cast<size_t>(i)];
        q[i] = std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng);
      }
      // rpy written to 17 digits and converted back: round-off only, ~1e-15 per joint.
      EXPECT_TRUE(CompareTransforms(UrdfForwardKinematics(urdf, q),
                                    kinematics::ForwardKinematics(dh, q), 1e-12, 1e-12))
          << file;
    }
    EXPECT_FALSE(urdf.links[4].visuals.empty()) << "the shaft / endoscope has geometry";
  }
}

TEST(UrdfArmTest, MalformedOrNonSerialUrdfIsRefused) {
  EXPECT_THROW(ParseArmUrdf("<robot name='x'><link name='a'/>"), std::runtime_error);
  EXPECT_THROW(ParseArmUrdf("<robot name='x'><link name='a'/></robot>"), std::runtime_error);
  EXPECT_THROW(ReadArmUrdf("/nonexistent.urdf"), std::runtime_error);
}

}  // namespace
}  // namespace rigidcal::sim
