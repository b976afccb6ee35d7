#include "calib/metrics.h"

#include <gtest/gtest.h>

#include <numbers>

#include "calib/transform.h"

namespace rigidcal {
namespace {

TEST(MetricsTest, RotationAngleIsGeodesicAndAccurateWhenSmall) {
  for (double angle : {1e-9, 1e-4, 0.3, 2.0, std::numbers::pi - 1e-6}) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    EXPECT_NEAR(RotationAngleBetween(Eigen::Matrix3d::Identity(), R), angle,
                1e-12 * std::max(1.0, angle))
        << angle;
  }
}

TEST(MetricsTest, TranslationErrorIsEuclidean) {
  const Eigen::Isometry3d a = MakeTransform(Eigen::Matrix3d::Identity(), {0.003, 0.004, 0});
  const TransformError error = CompareTransforms(a, Eigen::Isometry3d::Identity());
  EXPECT_NEAR(error.translation_m, 0.005, 1e-15);
  EXPECT_NEAR(error.rotation_rad, 0.0, 1e-15);
}

}  // namespace
}  // namespace rigidcal
