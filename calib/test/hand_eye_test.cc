#include "calib/hand_eye.h"

#include <gtest/gtest.h>

#include <numbers>

#include "calib/test/testing.h"
#include "calib/transform.h"
#include "calib/units.h"

namespace rigidcal {
namespace {

TEST(TsaiLenzTest, ExactMotionsRecoverTheCameraPose) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Isometry3d X_KC = testing::RandomTransform(rng, 0.1);
    const Eigen::Isometry3d X_BkM = testing::RandomTransform(rng, 0.3);
    const HandEyeMotions motions =
        testing::MakeHandEyeMotions(rng, 5, X_KC, X_BkM, 30 * kRadPerDeg);
    const HandEyeEstimate estimate = SolveHandEyeTsaiLenz(motions);
    ASSERT_TRUE(estimate.summary.usable) << estimate.summary.reason;
    EXPECT_TRUE(testing::CompareTransforms(estimate.X_KC, X_KC, 1e-9, 1e-9));
    EXPECT_LT(estimate.summary.rotation_residual_rad, 1e-9);
    EXPECT_LT(estimate.summary.translation_residual_m, 1e-9);
    EXPECT_EQ(estimate.summary.pairs_used, 10);
  }
}

TEST(TsaiLenzTest, SmallRcmMotionsStillRecoverExactly) {
  // The ECM's RCM allows only small motions (facts.md); exact data must still come back.
  std::mt19937 rng(8);
  const Eigen::Isometry3d X_KC = testing::RandomTransform(rng, 0.1);
  const Eigen::Isometry3d X_BkM = testing::RandomTransform(rng, 0.3);
  const HandEyeMotions motions = testing::MakeHandEyeMotions(rng, 4, X_KC, X_BkM, 5 * kRadPerDeg);
  const HandEyeEstimate estimate = SolveHandEyeTsaiLenz(motions);
  ASSERT_TRUE(estimate.summary.usable) << estimate.summary.reason;
  EXPECT_TRUE(testing::CompareTransforms(estimate.X_KC, X_KC, 1e-9, 1e-9));
}

TEST(TsaiLenzTest, FewerThanTwoMotionsIsUnusable) {
  std::mt19937 rng(9);
  const HandEyeMotions motions =
      testing::MakeHandEyeMotions(rng, 2, testing::RandomTransform(rng, 0.1),
                                  testing::RandomTransform(rng, 0.3), 20 * kRadPerDeg);
  const HandEyeEstimate estimate = SolveHandEyeTsaiLenz(motions);
  EXPECT_FALSE(estimate.summary.usable);
  EXPECT_NE(estimate.summary.reason.find("at least 3 captures"), std::string::npos);
}

TEST(TsaiLenzTest, ParallelRotationAxesAreUnusable) {
  std::mt19937 rng(10);
  const Eigen::Isometry3d X_KC = testing::RandomTransform(rng, 0.1);
  const Eigen::Isometry3d X_BkM = testing::RandomTransform(rng, 0.3);
  HandEyeMotions motions;
  for (double angle : {0.0, 0.2, 0.4, -0.3}) {
    const Eigen::Isometry3d X_BkK =
        MakeTransform(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                      {0.01 * angle, 0, -0.1});
    motions.X_BkK.push_back(X_BkK);
    motions.X_CM.push_back((X_BkK * X_KC).inverse() * X_BkM);
  }
  const HandEyeEstimate estimate = SolveHandEyeTsaiLenz(motions);
  EXPECT_FALSE(estimate.summary.usable);
  EXPECT_NE(estimate.summary.reason.find("parallel axes"), std::string::npos)
      << estimate.summary.reason;
}

TEST(TsaiLenzTest, NoRotationIsUnusable) {
  HandEyeMotions motions;
  for (int j = 0; j < 4; ++j) {
    motions.X_BkK.push_back(MakeTransform(Eigen::Matrix3d::Identity(), {0.01 * j, 0, 0}));
    motions.X_CM.push_back(MakeTransform(Eigen::Matrix3d::Identity(), {-0.01 * j, 0, 0.3}));
  }
  const HandEyeEstimate estimate = SolveHandEyeTsaiLenz(motions);
  EXPECT_FALSE(estimate.summary.usable);
  EXPECT_NE(estimate.summary.reason.find("hardly rotates"), std::string::npos);
}

TEST(TsaiLenzTest, NonFinitePosesThrow) {
  std::mt19937 rng(12);
  HandEyeMotions motions =
      testing::MakeHandEyeMotions(rng, 4, testing::RandomTransform(rng, 0.1),
                                  testing::RandomTransform(rng, 0.3), 20 * kRadPerDeg);
  motions.X_CM[2].translation().x() = NAN;
  EXPECT_THROW(SolveHandEyeTsaiLenz(motions), std::invalid_argument);
  motions.X_CM.pop_back();
  EXPECT_THROW(SolveHandEyeTsaiLenz(motions), std::invalid_argument);
}

TEST(TsaiLenzTest, NoisyMarkerPosesGiveErrorsThatShrinkWithLargerMotions) {
  // Tsai-Lenz's rotation error grows as 1 / motion angle (facts.md). Over seeded trials, the mean
  // rotation error with 30-degree motions must be well below that with 5-degree motions; the ratio
  // expected from 1 / angle is 6, and 2 leaves room for the Monte-Carlo spread of 200 trials.
  auto mean_error = [](double max_angle_rad) {
    std::mt19937 rng(13);
    std::normal_distribution<double> noise(0.0, 1.0);
    double sum = 0;
    const int trials = 200;
    for (int t = 0; t < trials; ++t) {
      const Eigen::Isometry3d X_KC = testing::RandomTransform(rng, 0.1);
      HandEyeMotions motions = testing::MakeHandEyeMotions(
          rng, 6, X_KC, testing::RandomTransform(rng, 0.3), max_angle_rad);
      for (auto& X_CM : motions.X_CM) {
        const Eigen::Vector3d dtheta = 1e-3 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        X_CM.linear() = Eigen::AngleAxisd(dtheta.norm(), dtheta.normalized()).toRotationMatrix() *
                        X_CM.linear();
        X_CM.translation() += 0.5e-3 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      }
      const HandEyeEstimate estimate = SolveHandEyeTsaiLenz(motions);
      EXPECT_TRUE(estimate.summary.usable) << estimate.summary.reason;
      sum += Eigen::AngleAxisd(estimate.X_KC.linear().transpose() * X_KC.linear()).angle();
    }
    return sum / trials;
  };
  EXPECT_GT(mean_error(5 * kRadPerDeg), 2.0 * mean_error(30 * kRadPerDeg));
}

}  // namespace
}  // namespace rigidcal
