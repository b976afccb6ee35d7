// A real budget in fast mode (the analytic sensor model, docs/fast-mode.md): grasping in the
// default cell, two sources at the ends of the range of effect.
//  - hysteresis_reach_mm (0.5 mm at a 0.1 m lever: 5 mrad of backlash in each servoed joint, which
//    the touches, made by hand, never see) is what the paper's method cannot calibrate away: a
//    reach 0.15-0.2 m from the RCM misses by about 1 mm, more than the rest of the default cell
//    together (0.45 mm of grasping error without the arm-side sources), so removing it must lower
//    the error by an interval clear of 0, and alone it must stand clear of the floor.
//  - joint_noise_m (one insertion encoder count, 1.3 um, 1 sigma) moves a tip by micrometres: the
//    paired difference "removed" must be that small. Unpaired seeds would leave the seed-to-seed
//    spread of the grasping mean (about 0.1 mm over these cells) in it, so this checks the pairing.
#include <gtest/gtest.h>

#include <cmath>

#include "budget/budget.h"
#include "calib/test/testing.h"

namespace rigidcal::budget {
namespace {

TEST(BudgetAccuracy, TheReachBacklashLimitsGraspingAndAnEncoderCountDoesNot) {
  BudgetConfig config;
  config.seed = 3;
  config.seeds = 8;
  config.benchmarks = {"grasping"};
  config.sources = {"hysteresis_reach_mm", "joint_noise_m"};
  const std::vector<TrialOutcome> outcomes =
      RunBudgetTrials(config, 2, testing::TestTempPath("budget-work"));
  const Budget budget = Summarise(config, outcomes);
  ASSERT_EQ(budget.failed_trials, 0);
  const auto& backlash = budget.effects.at("hysteresis_reach_mm").at("grasping").at("rigidcal");
  const auto& encoder = budget.effects.at("joint_noise_m").at("grasping").at("rigidcal");
  const report::MeanInterval& at_default = budget.default_error.at("grasping").at("rigidcal");
  const report::MeanInterval& floor = budget.floor_error.at("grasping").at("rigidcal");
  ASSERT_EQ(backlash.removed.count, 8);
  EXPECT_GT(backlash.removed.low, 0) << "removing the reach backlash lowers grasping's error by "
                                     << backlash.removed.mean << " mm";
  EXPECT_GT(backlash.alone_above_floor.low, 0);
  EXPECT_LT(backlash.removed_error.mean, at_default.mean);
  // A few micrometres: the tip moves by the insertion noise (1.3 um) times at most a lever of a
  // few along the tool, then through the registration's fit; 5 um is several times that.
  EXPECT_LT(std::abs(encoder.removed.mean), 0.005) << encoder.removed.mean;
  EXPECT_LT(encoder.removed.high - encoder.removed.low, 0.01);
  // Alone, an encoder count leaves the floor where it was (the floor: no noise at all).
  EXPECT_LT(std::abs(encoder.alone_above_floor.mean), 0.005);
  EXPECT_GT(at_default.mean, floor.mean);
  // The quadrature shares add up to the measured default error.
  double sum = 0;
  for (const auto& [name, share] : QuadratureShares(budget, "grasping", "rigidcal")) sum += share;
  EXPECT_NEAR(sum, at_default.mean, 1e-9);
}

}  // namespace
}  // namespace rigidcal::budget
