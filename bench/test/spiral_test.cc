#include "bench/spiral.h"

#include <gtest/gtest.h>

#include "bench/test/fake_cell.h"
#include "calib/test/testing.h"

namespace rigidcal::bench {
namespace {

TEST(SpiralWaypoints, FollowTheSpiralOfMethodMd) {
  SpiralOptions options;
  options.frames = 5;
  const std::vector<Eigen::Vector3d> w = SpiralWaypoints(options);
  ASSERT_EQ(w.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const double t = options.t_start + (options.t_end - options.t_start) * i / 4.0;
    const double kt = options.k_m * t;
    EXPECT_TRUE(rigidcal::testing::CompareMatrices(
        w[static_cast<size_t>(i)],
        Eigen::Vector3d(kt * std::cos(options.w_rad * t), kt * std::sin(options.w_rad * t), kt),
        1e-15));
  }
}

SpiralFrame ExactFrame(const Method& truth, const Eigen::Vector3d& p_W) {
  SpiralFrame frame;
  frame.reached = true;
  frame.p_W_true = p_W;
  Eigen::Isometry3d X_BkK = Eigen::Isometry3d::Identity();
  X_BkK.translation() = Eigen::Vector3d(0.0, 0.01, -0.1);
  frame.X_BkK = X_BkK;
  frame.X_B1E1.translation() = truth.X_WB.at("PSM1").inverse() * p_W;
  frame.marker.found = true;
  frame.marker.p_C = truth.CameraPoseInW(X_BkK).inverse() * p_W;
  return frame;
}

TEST(SpiralErrors, ExactCalibrationHasNoError) {
  const Method truth = testing::MethodWith("truth", testing::ExampleBases());
  const SpiralRow row = SpiralErrors(truth, ExactFrame(truth, Eigen::Vector3d(0.01, 0.02, 0.03)));
  EXPECT_TRUE(row.measured);
  EXPECT_NEAR(row.kinematic_vs_camera_m, 0, 1e-15);
  EXPECT_NEAR(row.kinematic_vs_true_m, 0, 1e-15);
  EXPECT_NEAR(row.camera_vs_true_m, 0, 1e-15);
}

TEST(SpiralErrors, AKnownOffsetOfEachSide) {
  const Method truth = testing::MethodWith("truth", testing::ExampleBases());
  const SpiralFrame frame = ExactFrame(truth, Eigen::Vector3d(0.01, 0.02, 0.03));
  // PSM1 registered 2 mm off along y: the kinematic trajectory is off by 2 mm, the camera's not.
  auto bases = truth.X_WB;
  bases["PSM1"].translation() += Eigen::Vector3d(0, 0.002, 0);
  SpiralRow row = SpiralErrors(testing::MethodWith("arm", bases), frame);
  EXPECT_NEAR(row.kinematic_vs_true_m, 0.002, 1e-12);
  EXPECT_NEAR(row.camera_vs_true_m, 0, 1e-15);
  EXPECT_NEAR(row.kinematic_vs_camera_m, 0.002, 1e-12);
  // The ECM registered 3 mm off along z: the camera trajectory is off by 3 mm, the arm's not.
  bases = truth.X_WB;
  bases["ECM"].translation() += Eigen::Vector3d(0, 0, 0.003);
  row = SpiralErrors(testing::MethodWith("camera", bases), frame);
  EXPECT_NEAR(row.kinematic_vs_true_m, 0, 1e-15);
  EXPECT_NEAR(row.camera_vs_true_m, 0.003, 1e-12);
  EXPECT_NEAR(row.kinematic_vs_camera_m, 0.003, 1e-12);
}

TEST(SpiralErrors, AMissedMarkerKeepsTheKinematicError) {
  const Method truth = testing::MethodWith("truth", testing::ExampleBases());
  SpiralFrame frame = ExactFrame(truth, Eigen::Vector3d(0.01, 0.02, 0.03));
  frame.marker.found = false;
  frame.marker.reason = "the marker is not in view";
  const SpiralRow row = SpiralErrors(truth, frame);
  EXPECT_FALSE(row.measured);
  EXPECT_NEAR(row.kinematic_vs_true_m, 0, 1e-15);
  EXPECT_TRUE(std::isnan(row.camera_vs_true_m));
  EXPECT_NE(row.reason.find("not in view"), std::string::npos);
}

TEST(SpiralErrors, TheCentroidRowsUseTheCentroidFindersMeasurement) {
  const Method truth = testing::MethodWith("truth", testing::ExampleBases());
  SpiralFrame frame = ExactFrame(truth, Eigen::Vector3d(0.01, 0.02, 0.03));
  // The centroid finder 1 mm off along C's z; the sphere fit exact.
  frame.marker_at_centroid = frame.marker;
  frame.marker_at_centroid.p_C.z() += 0.001;
  EXPECT_NEAR(SpiralErrors(truth, frame, SpiralFinder::kSphereFit).camera_vs_true_m, 0, 1e-15);
  const SpiralRow row = SpiralErrors(truth, frame, SpiralFinder::kCentroid);
  EXPECT_TRUE(row.measured);
  EXPECT_NEAR(row.camera_vs_true_m, 0.001, 1e-12);
  frame.marker_at_centroid.found = false;
  frame.marker_at_centroid.reason = "not modelled by the fast mode";
  EXPECT_FALSE(SpiralErrors(truth, frame, SpiralFinder::kCentroid).measured);
}

}  // namespace
}  // namespace rigidcal::bench
