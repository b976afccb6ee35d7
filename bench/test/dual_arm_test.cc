#include "bench/dual_arm.h"

#include <gtest/gtest.h>

#include <numbers>

#include "bench/test/fake_cell.h"
#include "calib/test/testing.h"

namespace rigidcal::bench {
namespace {

TEST(DualArmWaypoints, CirclesInPlanesTurnedAboutZ) {
  DualArmOptions options;
  options.circle_step_deg = 10;
  const std::vector<DualArmWaypoint> w = DualArmWaypoints(options);
  ASSERT_EQ(w.size(), 4u * 18u * 36u);
  for (const DualArmWaypoint& p : w) {
    EXPECT_NEAR((p.p_W - Eigen::Vector3d(0, 0, 0.045)).norm(), p.radius_m, 1e-15);
  }
  // The first circle lies in W's x-z plane; plane 9 (90 degrees) in the y-z plane.
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(w[0].p_W, Eigen::Vector3d(0.01, 0, 0.045), 1e-15));
  EXPECT_TRUE(
      rigidcal::testing::CompareMatrices(w[9 * 36].p_W, Eigen::Vector3d(0, 0.01, 0.045), 1e-15));
  EXPECT_NEAR(w[9].sin_latitude, 1.0, 1e-15);                 // theta = 90: the top of the sphere
  EXPECT_NEAR(w[18].longitude_rad, std::numbers::pi, 1e-12);  // theta = 180: the far side
}

TEST(DeviationsFromMean, OfAKnownSet) {
  const std::vector<double> d =
      DeviationsFromMean({Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
                          Eigen::Vector3d(0, 3, 0), Eigen::Vector3d(0, -3, 0)});
  EXPECT_NEAR(d[0], 1, 1e-15);
  EXPECT_NEAR(d[2], 3, 1e-15);
}

TEST(RunDualArm, AConstantOffsetIsNoErrorAndATurnAboutTheCentreIsItsChord) {
  testing::FakeCell cell;
  cell.X_WB_true = testing::ExampleBases();
  DualArmOptions options;
  options.plane_step_deg = 30;
  options.circle_step_deg = 30;
  // Method "offset": PSM2 registered 1 mm off along x: the tips keep a constant 1 mm offset.
  auto offset_bases = cell.X_WB_true;
  offset_bases["PSM2"].translation() += Eigen::Vector3d(0.001, 0, 0);
  // Method "turned": PSM2's registration turned by alpha about the sphere's vertical axis:
  // X_WB2_est = E^-1 X_WB2_true with E p = c + Rz(alpha) (p - c). PSM2 truly goes to E p, so
  // d = p - E p = (I - Rz)(p - c), whose mean over the symmetric sphere is 0, and the deviation is
  // |(I - Rz)(p - c)| = 2 sin(alpha / 2) |(p - c)_xy|.
  const double alpha = 0.01;
  const Eigen::Vector3d c(0, 0, options.centre_height_m);
  Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
  E.linear() = Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  E.translation() = c - E.linear() * c;
  auto turned_bases = cell.X_WB_true;
  turned_bases["PSM2"] = E.inverse() * turned_bases["PSM2"];
  const std::vector<DualArmRow> rows = RunDualArm(
      cell,
      {testing::MethodWith("offset", offset_bases), testing::MethodWith("turned", turned_bases)},
      options);
  for (const DualArmRow& row : rows) {
    ASSERT_TRUE(row.reached);
    if (row.method == "offset") {
      EXPECT_NEAR(row.deviation_m, 0, 1e-15);
    } else {
      const Eigen::Vector3d r = row.waypoint.p_W - c;
      EXPECT_NEAR(row.deviation_m, 2 * std::sin(alpha / 2) * r.head<2>().norm(), 1e-12);
    }
  }
}

TEST(RunDualArm, UnreachableWaypointsAreCountedNotMeasured) {
  testing::FakeCell cell;
  cell.X_WB_true = testing::ExampleBases();
  cell.fake_rig().ideal("PSM1").reach_m = 0.12;  // the far side of the bigger spheres is out
  DualArmOptions options;
  options.plane_step_deg = 45;
  options.circle_step_deg = 45;
  const std::vector<DualArmRow> rows =
      RunDualArm(cell, {testing::MethodWith("m", cell.X_WB_true)}, options);
  int unreached = 0;
  for (const DualArmRow& row : rows) {
    if (!row.reached) {
      ++unreached;
      EXPECT_TRUE(std::isnan(row.deviation_m));
    }
  }
  EXPECT_GT(unreached, 0);
  EXPECT_LT(unreached, static_cast<int>(rows.size()));
}

}  // namespace
}  // namespace rigidcal::bench
