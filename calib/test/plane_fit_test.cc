#include "calib/plane_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calib/test/testing.h"
#include "calib/transform.h"

namespace rigidcal {
namespace {

TEST(PlaneFitTest, RecoversAnExactPlane) {
  std::mt19937 rng(5);
  const Eigen::Isometry3d X_FP = testing::RandomTransform(rng, 0.5);
  Eigen::Matrix3Xd p_P(3, 5);
  p_P << 0.1, -0.2, 0.3, 0.0, -0.1, 0.05, 0.1, -0.2, 0.3, -0.15, 0, 0, 0, 0, 0;
  p_P.colwise() -= p_P.rowwise().mean();
  const PlaneFit fit = FitPlane(X_FP * p_P);
  EXPECT_NEAR(std::abs(fit.normal.dot(X_FP.linear().col(2))), 1.0, 1e-12);
  EXPECT_TRUE(testing::CompareMatrices(fit.centroid, X_FP.translation(), 1e-12));
  EXPECT_LT(fit.rms_m, 1e-12);
  EXPECT_GE(fit.singular_values[0], fit.singular_values[1]);
}

TEST(PlaneFitTest, LargeCloudPathAgreesWithSvdPath) {
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0, 1e-3);
  std::uniform_real_distribution<double> uniform(-0.1, 0.1);
  Eigen::Matrix3Xd points(3, 500);
  for (int i = 0; i < points.cols(); ++i) {
    points.col(i) << uniform(rng), uniform(rng), 0.2 * uniform(rng) + noise(rng);
  }
  // 500 points take the scatter-matrix path; it must agree with the SVD of the same points.
  const PlaneFit big = FitPlane(points);
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(points.colwise() - points.rowwise().mean(),
                                               Eigen::ComputeFullU);
  EXPECT_NEAR(std::abs(big.normal.dot(svd.matrixU().col(2))), 1.0, 1e-12);
  EXPECT_TRUE(testing::CompareMatrices(big.singular_values, svd.singularValues(), 1e-10));
}

TEST(PlaneFitTest, RmsIsTheDistanceFromThePlane) {
  // Four points alternately 1 mm above and below z = 0: RMS distance exactly 1 mm.
  Eigen::Matrix3Xd points(3, 4);
  points << 1, -1, 1, -1, 1, 1, -1, -1, 0.001, -0.001, -0.001, 0.001;
  EXPECT_NEAR(FitPlane(points).rms_m, 0.001, 1e-15);
}

TEST(PlaneFitTest, RejectsTooFewOrNonFinitePoints) {
  EXPECT_THROW(FitPlane(Eigen::Matrix3Xd::Zero(3, 2)), std::invalid_argument);
  Eigen::Matrix3Xd points = Eigen::Matrix3Xd::Identity(3, 3);
  points(0, 0) = NAN;
  EXPECT_THROW(FitPlane(points), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal
