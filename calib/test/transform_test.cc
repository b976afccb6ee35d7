#include "calib/transform.h"

#include <gtest/gtest.h>

#include <cmath>

#include "calib/test/testing.h"

namespace rigidcal {
namespace {

TEST(TransformTest, RosQuaternionOrderIsXyzw) {
  // 90 degrees about z: (x, y, z, w) = (0, 0, sin 45, cos 45) maps x onto y.
  const double s = std::sqrt(0.5);
  const Eigen::Isometry3d X_AB = TransformFromXyzw({1, 2, 3}, {0, 0, s, s});
  EXPECT_TRUE(
      testing::CompareMatrices(X_AB * Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 3, 3), 1e-12));
  EXPECT_TRUE(
      testing::CompareMatrices(XyzwFromTransform(X_AB), Eigen::Vector4d(0, 0, s, s), 1e-12));
}

TEST(TransformTest, XyzwRoundTripKeepsWPositive) {
  std::mt19937 rng(11);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Isometry3d X = testing::RandomTransform(rng, 1.0);
    const Eigen::Vector4d q = XyzwFromTransform(X);
    EXPECT_GE(q[3], 0.0);
    EXPECT_TRUE(testing::CompareTransforms(TransformFromXyzw(X.translation(), q), X, 1e-12, 1e-15));
  }
}

TEST(TransformTest, RejectsNonUnitAndNonFiniteQuaternions) {
  EXPECT_THROW(TransformFromXyzw({0, 0, 0}, {0, 0, 0, 1.1}), std::invalid_argument);
  EXPECT_THROW(TransformFromXyzw({0, 0, 0}, {0, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(TransformFromXyzw({0, 0, 0}, {NAN, 0, 0, 1}), std::invalid_argument);
  EXPECT_THROW(TransformFromXyzw({INFINITY, 0, 0}, {0, 0, 0, 1}), std::invalid_argument);
  EXPECT_NO_THROW(TransformFromXyzw({0, 0, 0}, {0, 0, 0, 1 + 1e-9}));
}

TEST(TransformTest, WhyNotRigidNamesTheProblem) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  EXPECT_EQ(WhyNotRigid(M), "");
  M(3, 0) = 1;
  EXPECT_NE(WhyNotRigid(M).find("last row"), std::string::npos);
  M = Eigen::Matrix4d::Identity();
  M(0, 0) = 2;
  EXPECT_NE(WhyNotRigid(M).find("orthonormal"), std::string::npos);
  M = Eigen::Matrix4d::Identity();
  M(2, 2) = -1;
  EXPECT_NE(WhyNotRigid(M).find("reflection"), std::string::npos);
  M(0, 3) = NAN;
  EXPECT_NE(WhyNotRigid(M).find("finite"), std::string::npos);
  EXPECT_THROW(TransformFromMatrix(M), std::invalid_argument);
}

TEST(TransformTest, NearestRotationOfARotationIsItself) {
  std::mt19937 rng(3);
  const Eigen::Matrix3d R = testing::RandomRotation(rng);
  EXPECT_TRUE(testing::CompareMatrices(NearestRotation(R), R, 1e-14));
  EXPECT_TRUE(testing::CompareMatrices(NearestRotation(1.001 * R), R, 1e-12));
}

TEST(TransformTest, SkewIsTheCrossProduct) {
  const Eigen::Vector3d a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_TRUE(testing::CompareMatrices(Skew(a) * b, a.cross(b), 1e-15));
}

}  // namespace
}  // namespace rigidcal
