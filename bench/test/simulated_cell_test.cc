#include "bench/simulated_cell.h"

#include <gtest/gtest.h>

#include "calib/test/testing.h"

namespace rigidcal::bench {
namespace {

TEST(SimulatedCell, TruthComesFromTheSimulatorsOwnAccessors) {
  sim::SimulationConfig config = sim::DefaultSimulationConfig();
  sim::Simulator simulator(config, 7);
  SimulatedCell cell(simulator);
  EXPECT_EQ(cell.ring_location_count(), 9);
  cell.PlaceRing(3);
  const Eigen::Vector2d& xy = config.cell.ring_locations[2];
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(
      cell.TrueRingCentreInW(),
      Eigen::Vector3d(xy.x(), xy.y(), config.cell.ring_tube_diameter_m / 2), 1e-15));
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(cell.TrueTipInW("PSM1"),
                                                 simulator.true_X_WTip("PSM1").translation(), 0));
  EXPECT_DOUBLE_EQ(cell.tip_marker_radius_m(), config.cell.psm1_marker_diameter_m / 2);
  // The rig is the simulator's; its captures are counted and timed.
  const rig::RgbdFrame frame = cell.rig().camera().capture();
  EXPECT_EQ(frame.camera.width, config.camera.width);
  EXPECT_EQ(cell.capture_count(), 1);
  EXPECT_GT(cell.capture_seconds(), 0);
}

TEST(SimulatedCell, ReseededReadingNoiseKeepsTheTrueCell) {
  const sim::SimulationConfig config = sim::DefaultSimulationConfig();
  sim::Simulator first(config, 7), second(config, 7);
  second.SeedReadingNoise(1);
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(first.true_X_WB("PSM2").matrix(),
                                                 second.true_X_WB("PSM2").matrix(), 0));
  const Eigen::VectorXd a = first.arm("PSM1").measured_js().position;
  const Eigen::VectorXd b = second.arm("PSM1").measured_js().position;
  EXPECT_GT((a - b).norm(), 0);  // fresh noise
}

}  // namespace
}  // namespace rigidcal::bench
