#include "calib/opencv/opencv_hand_eye.h"

#include <gtest/gtest.h>

#include <map>
#include <numbers>

#include "calib/metrics.h"
#include "calib/test/testing.h"
#include "calib/transform.h"
#include "calib/units.h"

namespace rigidcal {
namespace {

// Exact captures with arbitrary poses of the ECM tip (large rotations, up to 180 degrees between
// captures): harder than an RCM allows, and where OpenCV 4.6's known faults show.
HandEyeMotions ArbitraryMotions(std::mt19937& rng, const Eigen::Isometry3d& X_KC, int m) {
  const Eigen::Isometry3d X_BkM = testing::RandomTransform(rng, 0.3);
  HandEyeMotions motions;
  for (int j = 0; j < m; ++j) {
    const Eigen::Isometry3d X_BkK = testing::RandomTransform(rng, 0.3);
    motions.X_BkK.push_back(X_BkK);
    motions.X_CM.push_back((X_BkK * X_KC).inverse() * X_BkM);
  }
  return motions;
}

class OpenCvHandEyeTest : public ::testing::TestWithParam<OpenCvHandEyeMethod> {};

// Whatever OpenCV returns, the wrapper never passes on a wrong answer: every estimate it calls
// usable is the truth to 1e-6 on exact data (OpenCV's solvers are linear least squares; 1e-6 leaves
// room for their conditioning on 180-degree motions, and a wrong answer is off by far more).
TEST_P(OpenCvHandEyeTest, NoUsableEstimateIsWrongOnArbitraryMotions) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Isometry3d X_KC = testing::RandomTransform(rng, 0.1);
    const HandEyeEstimate estimate = SolveHandEyeOpenCv(ArbitraryMotions(rng, X_KC, 5), GetParam());
    if (estimate.summary.usable) {
      EXPECT_TRUE(testing::CompareTransforms(estimate.X_KC, X_KC, 1e-6, 1e-6)) << trial;
    } else {
      EXPECT_FALSE(estimate.summary.reason.empty());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, OpenCvHandEyeTest, ::testing::ValuesIn(AllOpenCvHandEyeMethods()),
                         [](const auto& param_info) {
                           return std::string(OpenCvHandEyeKey(param_info.param));
                         });

// Motions as an ECM makes them: rotations of up to 30 degrees about the RCM. Five of the seven
// OpenCV solvers recover the truth to 1e-9 here; Andreff and Li throw inside OpenCV 4.6
// ("Rotation normalization issue: determinant(R) is null") and must come back unusable with the
// reason. This pins the behaviour of the installed OpenCV: if a newer one fixes them, this test
// says so and the table can be updated.
TEST(OpenCvHandEyeRcmTest, RcmMotionsAreSolvedByFiveMethodsAndRefusedByAndreffAndLi) {
  std::mt19937 rng(11);
  std::map<OpenCvHandEyeMethod, int> usable;
  const int trials = 50;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::Isometry3d X_KC = testing::RandomTransform(rng, 0.1);
    const HandEyeMotions motions = testing::MakeHandEyeMotions(
        rng, 5, X_KC, testing::RandomTransform(rng, 0.3), 30 * kRadPerDeg);
    for (OpenCvHandEyeMethod method : AllOpenCvHandEyeMethods()) {
      const HandEyeEstimate estimate = SolveHandEyeOpenCv(motions, method);
      if (!estimate.summary.usable) {
        EXPECT_NE(estimate.summary.reason.find("OpenCV"), std::string::npos)
            << estimate.summary.reason;
        continue;
      }
      ++usable[method];
      EXPECT_TRUE(testing::CompareTransforms(estimate.X_KC, X_KC, 1e-9, 1e-9))
          << OpenCvHandEyeKey(method);
    }
  }
  for (OpenCvHandEyeMethod method :
       {OpenCvHandEyeMethod::kTsai, OpenCvHandEyeMethod::kPark, OpenCvHandEyeMethod::kHoraud,
        OpenCvHandEyeMethod::kDaniilidis, OpenCvHandEyeMethod::kShah}) {
    EXPECT_EQ(usable[method], trials) << OpenCvHandEyeKey(method);
  }
  EXPECT_EQ(usable[OpenCvHandEyeMethod::kAndreff], 0);
  EXPECT_EQ(usable[OpenCvHandEyeMethod::kLi], 0);
}

// OpenCV 4.6's Tsai goes wrong on large rotations between captures (the fault fixed upstream in
// 2024); the project's own Tsai-Lenz does not. On the same exact data: ours is always right, and
// OpenCV's is refused at least once (it is, in most of these trials) rather than passed on.
TEST(OpenCvHandEyeLargeMotionTest, OpenCvTsaiIsRefusedWhereTheProjectsTsaiIsRight) {
  std::mt19937 rng(13);
  int opencv_refused = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Isometry3d X_KC = testing::RandomTransform(rng, 0.1);
    const HandEyeMotions motions = ArbitraryMotions(rng, X_KC, 5);
    const HandEyeEstimate ours = SolveHandEyeTsaiLenz(motions);
    ASSERT_TRUE(ours.summary.usable) << ours.summary.reason;
    EXPECT_TRUE(testing::CompareTransforms(ours.X_KC, X_KC, 1e-9, 1e-9));
    if (!SolveHandEyeOpenCv(motions, OpenCvHandEyeMethod::kTsai).summary.usable) ++opencv_refused;
  }
  EXPECT_GT(opencv_refused, 0);
}

TEST(OpenCvHandEyeDegenerateTest, DegenerateMotionsAreRefusedBeforeOpenCvRuns) {
  std::mt19937 rng(17);
  const HandEyeMotions two =
      testing::MakeHandEyeMotions(rng, 2, testing::RandomTransform(rng, 0.1),
                                  testing::RandomTransform(rng, 0.3), 20 * kRadPerDeg);
  for (OpenCvHandEyeMethod method : AllOpenCvHandEyeMethods()) {
    const HandEyeEstimate estimate = SolveHandEyeOpenCv(two, method);
    EXPECT_FALSE(estimate.summary.usable);
    EXPECT_NE(estimate.summary.reason.find("at least 3 captures"), std::string::npos);
  }
}

}  // namespace
}  // namespace rigidcal
