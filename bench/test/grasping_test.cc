#include "bench/grasping.h"

#include <gtest/gtest.h>

#include <numbers>

#include "bench/test/fake_cell.h"

namespace rigidcal::bench {
namespace {

// The ring seen by a perfect camera: p_C from the true camera chain, so that every error comes
// from the arms' registration.
RingObservation Seen(const testing::FakeCell& cell, const Method& truth,
                     const Eigen::Isometry3d& X_BkK) {
  RingObservation o;
  o.location = 1;
  o.ring.found = true;
  o.X_BkK = X_BkK;
  o.p_W_ring_true = cell.ring_centre_W;
  o.p_W_ring_known = cell.ring_centre_W;
  o.ring.p_C = truth.CameraPoseInW(X_BkK).inverse() * cell.ring_centre_W;
  return o;
}

TEST(ReachObservedRing, PerfectCalibrationReachesTheRingExactly) {
  testing::FakeCell cell;
  cell.X_WB_true = testing::ExampleBases();
  cell.ring_centre_W = Eigen::Vector3d(0.07, -0.07, 0.0015);
  const Method truth = testing::MethodWith("truth", cell.X_WB_true);
  const std::vector<GraspRow> rows = ReachObservedRing(
      cell, {truth}, Seen(cell, truth, Eigen::Isometry3d::Identity()), {"PSM1", "PSM2"});
  ASSERT_EQ(rows.size(), 2u);
  for (const GraspRow& row : rows) {
    EXPECT_TRUE(row.reached);
    EXPECT_NEAR(row.error_m, 0, 1e-15);
  }
}

TEST(ReachObservedRing, AMisCalibratedArmGetsItsExactlyComputedError) {
  testing::FakeCell cell;
  cell.X_WB_true = testing::ExampleBases();
  cell.ring_centre_W = Eigen::Vector3d(-0.07, 0.07, 0.0015);
  const Method truth = testing::MethodWith("truth", cell.X_WB_true);
  // PSM1's registration off by 1 mm along x and 1 degree about W's y through W's origin:
  // X_WB1_est = D * X_WB1_true. The arm goes to inverse(X_WB1_est) p in B1, truly at
  // X_WB1_true inverse(X_WB1_est) p = inverse(D) p in W: the error is |inverse(D) p - p|.
  Eigen::Isometry3d D = Eigen::Isometry3d::Identity();
  D.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  D.translation() = Eigen::Vector3d(0.001, 0, 0);
  auto bases = cell.X_WB_true;
  bases["PSM1"] = D * bases["PSM1"];
  const Method wrong = testing::MethodWith("wrong", bases);
  // The camera chain runs through the ECM's registration, which is right, so the ring is seen
  // where it is: only PSM1's registration errs.
  const std::vector<GraspRow> rows = ReachObservedRing(
      cell, {wrong}, Seen(cell, truth, Eigen::Isometry3d::Identity()), {"PSM1", "PSM2"});
  const Eigen::Vector3d p = cell.ring_centre_W;
  const double expected = (D.inverse() * p - p).norm();
  EXPECT_GT(expected, 0.5e-3);  // a test that could fail: the two errors do not cancel here
  EXPECT_NEAR(rows[0].error_m, expected, 1e-12);
  EXPECT_NEAR(rows[1].error_m, 0, 1e-15);
  // Scored against the known location through the method's own X_WB1, the arm's registration
  // error is invisible: the wrong X_WB1 maps the goal in and the reported tip back out.
  EXPECT_NEAR(rows[0].known_location_error_m, 0, 1e-12);
}

TEST(ReachObservedRing, AWrongHandEyeMovesBothArmsByTheSameCameraError) {
  testing::FakeCell cell;
  cell.X_WB_true = testing::ExampleBases();
  cell.ring_centre_W = Eigen::Vector3d(0, 0, 0.0015);
  Eigen::Isometry3d X_KC = Eigen::Isometry3d::Identity();
  X_KC.translation() = Eigen::Vector3d(0.1, 0, -0.12);
  const Method truth = testing::MethodWith("truth", cell.X_WB_true, X_KC);
  Eigen::Isometry3d X_KC_wrong = X_KC;
  X_KC_wrong.translation() += Eigen::Vector3d(0, 0.002, 0);
  const Method wrong = testing::MethodWith("wrong", cell.X_WB_true, X_KC_wrong);
  const std::vector<GraspRow> rows = ReachObservedRing(
      cell, {wrong}, Seen(cell, truth, Eigen::Isometry3d::Identity()), {"PSM1", "PSM2"});
  // p_W = X_WBk X_KC' p_C = p + X_WBk (X_KC' - X_KC) p_C: a 2 mm shift turned by R_WBk.
  EXPECT_NEAR(rows[0].error_m, 0.002, 1e-12);
  EXPECT_NEAR(rows[1].error_m, 0.002, 1e-12);
  // The camera chain's error is what the known-location score sees, in full.
  EXPECT_NEAR(rows[0].known_location_error_m, 0.002, 1e-12);
  EXPECT_NEAR(rows[1].known_location_error_m, 0.002, 1e-12);
}

TEST(ReachObservedRing, UnusableMethodsUnfoundRingsAndUnreachableGoalsAreRowsWithReasons) {
  testing::FakeCell cell;
  cell.X_WB_true = testing::ExampleBases();
  cell.ring_centre_W = Eigen::Vector3d(0.07, 0.07, 0.0015);
  const Method truth = testing::MethodWith("truth", cell.X_WB_true);
  Method unusable;
  unusable.name = "broken";
  unusable.reason = "hand-eye unusable: degenerate";
  RingObservation seen = Seen(cell, truth, Eigen::Isometry3d::Identity());
  cell.fake_rig().ideal("PSM2").reach_m = 0.01;
  std::vector<GraspRow> rows = ReachObservedRing(cell, {unusable, truth}, seen, {"PSM1", "PSM2"});
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_FALSE(rows[0].reached);
  EXPECT_NE(rows[0].reason.find("degenerate"), std::string::npos);
  EXPECT_TRUE(rows[2].reached);
  EXPECT_FALSE(rows[3].reached);
  EXPECT_EQ(rows[3].reason.rfind("unreachable", 0), 0u);
  EXPECT_TRUE(std::isnan(rows[3].error_m));
  seen.ring.found = false;
  seen.ring.reason = "no ring in view";
  rows = ReachObservedRing(cell, {truth}, seen, {"PSM1"});
  EXPECT_NE(rows[0].reason.find("no ring in view"), std::string::npos);
}

}  // namespace
}  // namespace rigidcal::bench
