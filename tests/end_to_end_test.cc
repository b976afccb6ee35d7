// Simulate -> calibrate (ArUco on rendered pixels, alignment on rendered depth) -> compare with the
// simulator's ground truth: the "done when" of the end-to-end calibration.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "calib/metrics.h"
#include "calib/test/testing.h"
#include "calib/units.h"
#include "dataset/dataset.h"
#include "scenarios/calibrate.h"
#include "scenarios/evaluate.h"
#include "scenarios/simulate.h"
#include "sim/config.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;

struct SimulatedRun {
  dataset::Dataset data;
  dataset::CalibrationFile calibration;
  std::vector<std::string> failures;
};

SimulatedRun SimulateAndCalibrate(const sim::SimulationConfig& config, std::uint64_t seed) {
  // Per process and seed: ctest runs the test cases in parallel processes, and a suite's set-up has
  // no test name to tell them apart.
  const std::string unique = std::to_string(::getpid()) + "_" + std::to_string(seed);
  const fs::path staging = testing::TestTempPath("staging_" + unique);
  const fs::path folder = testing::TestTempPath("dataset_" + unique);
  fs::remove_all(staging);
  fs::remove_all(folder);
  dataset::WriteDataset(scenarios::SimulateDataset(config, seed, staging), folder, staging);
  SimulatedRun run;
  run.data = dataset::ReadDataset(folder);
  const scenarios::CalibrationOutcome outcome =
      scenarios::Calibrate(run.data, scenarios::MarkerPosesFromImages(run.data), {});
  run.calibration = outcome.file;
  run.failures = outcome.failures;
  fs::remove_all(staging);
  fs::remove_all(folder);
  return run;
}

const dataset::Estimate& Get(const dataset::Named<dataset::Estimate>& named,
                             const std::string& key) {
  const dataset::Estimate* estimate = dataset::Find(named, key);
  if (estimate == nullptr || !estimate->usable || !estimate->X)
    throw std::runtime_error(key + " not usable");
  return *estimate;
}

sim::SimulationConfig NoiseFree() {
  sim::SimulationConfig config = sim::DefaultSimulationConfig();
  config.noise = sim::NoiseConfig::Zero();
  return config;
}

TEST(EndToEndTest, NoiseFreeCellCalibratesToTheRenderersFloor) {
  const sim::SimulationConfig config = NoiseFree();
  const SimulatedRun run = SimulateAndCalibrate(config, 7);
  ASSERT_TRUE(run.failures.empty()) << run.failures.front();
  const dataset::Truth& truth = *run.data.truth;
  // Arms: touches are exact, so the registration is exact up to round-off (0.05 mm, 0.01 deg).
  for (const auto& [arm, estimates] : run.calibration.arms) {
    for (const auto& [method, estimate] : estimates.by_method) {
      ASSERT_TRUE(estimate.usable) << arm << " " << method << ": " << estimate.reason;
      EXPECT_TRUE(
          testing::CompareTransforms(*estimate.X, truth.X_WB.at(arm), 0.01 * kRadPerDeg, 0.05e-3))
          << arm << " " << method;
    }
  }
  // The camera: every dot and ring location, seen by the true camera, mapped into W by the
  // estimate, within 0.3 mm of the truth. What remains is the detector's: OpenCV's sub-pixel
  // corners sit 0.03-0.19 px inside the true ones and turn the pose by up to 0.3 degrees about the
  // marker normal (vision/test measured it); the depth alignment removes the range and tilt part,
  // the in-plane rotation stays (about 0.01 degrees here, 0.07 mm at the dots).
  const Eigen::Isometry3d X_WC = *Get(run.calibration.camera->by_method, "rigidcal").X;
  std::vector<Eigen::Vector3d> p_W_targets;
  for (int i = 0; i < run.data.board.dot_count(); ++i)
    p_W_targets.push_back(run.data.board.DotsInBoard().col(i));
  for (const auto& xy : config.cell.ring_locations) p_W_targets.emplace_back(xy.x(), xy.y(), 0.0);
  for (const Eigen::Vector3d& p_W : p_W_targets) {
    const Eigen::Vector3d p_C = truth.X_WC->inverse() * p_W;
    EXPECT_LT((X_WC * p_C - p_W).norm(), 0.3e-3) << "target " << p_W.transpose();
  }
  // The camera on the ECM (0.3 mm and 0.1 degrees).
  EXPECT_TRUE(testing::CompareTransforms(*Get(run.calibration.hand_eye, "rigidcal").X, *truth.X_KC,
                                         0.1 * kRadPerDeg, 0.3e-3));
}

TEST(EndToEndTest, WithAnUntaredCameraThePapersChainBeatsTsaiAndTheDepthBiasShowsAsPredicted) {
  // The default noise with the untared D435's bias (models/untared_d435.yaml, -1.93 %): the
  // default's tared -0.2 % moves the camera by 0.7 mm, within the other errors' few mm, where the
  // bias's share could not be told apart.
  sim::SimulationConfig config = sim::DefaultSimulationConfig();
  config.noise.depth_scale_bias = -0.0193;
  const SimulatedRun run = SimulateAndCalibrate(config, 7);
  ASSERT_TRUE(run.failures.empty()) << run.failures.front();
  const dataset::Truth& truth = *run.data.truth;
  const TransformError paper =
      CompareTransforms(*Get(run.calibration.hand_eye, "rigidcal").X, *truth.X_KC);
  const TransformError colour_range =
      CompareTransforms(*Get(run.calibration.hand_eye, "rigidcal_colour_range").X, *truth.X_KC);
  const TransformError tsai =
      CompareTransforms(*Get(run.calibration.hand_eye, "tsai").X, *truth.X_KC);
  // Rotation: the depth plane fixes the camera's tilt far better than AX = XB over the small
  // motions an RCM allows (Tsai-Lenz's error grows as 1 / motion angle, facts.md).
  EXPECT_LT(paper.rotation_rad, tsai.rotation_rad);
  // Translation with the D435's depth scale bias (facts.md: -1.93 %, untared): the paper's
  // alignment puts the marker centre on the biased depth plane, so the camera moves along its ray
  // by bias x range (7.1 mm at 0.37 m). The error must be that, within the other errors' few mm.
  const double range_m = (truth.X_WC->inverse().translation()).norm();
  const double bias_error_m = std::abs(config.noise.depth_scale_bias) * range_m;
  EXPECT_NEAR(paper.translation_m, bias_error_m, 2e-3) << "range " << range_m;
  // Keeping the colour range removes the bias: then the chain beats Tsai in both.
  EXPECT_LT(colour_range.translation_m, tsai.translation_m);
  EXPECT_LT(colour_range.rotation_rad, tsai.rotation_rad);
}

// Accuracy regression over seeds: each method's ground-truth error against the bound the error theory
// and the noise settings give (scenarios/evaluate.h states the predictions), not against what the
// code reaches today. 8 seeds of the rendered cell with the default noise, about 15 s.
class AccuracyRegressionTest : public ::testing::Test {
 protected:
  static constexpr int kSeeds = 8;
  static void SetUpTestSuite() {
    // The arm-side sources that the predictions do not model yet (backlash, servo repeatability,
    // the touch bias, the print scale: sim/simulator.h) at zero; the rest at their defaults.
    sim::SimulationConfig config = sim::DefaultSimulationConfig();
    for (const char* knob : {"hysteresis_touch_mm", "hysteresis_reach_mm", "servo_repeatability_mm",
                             "touch_bias_mm", "board_print_scale"}) {
      config.noise.*sim::FindNoiseKnob(knob)->member = 0;
    }
    for (int k = 0; k < kSeeds; ++k)
      runs_.push_back(SimulateAndCalibrate(config, 100 + static_cast<std::uint64_t>(k)));
  }
  static void TearDownTestSuite() { runs_.clear(); }

  // (measured board-point RMS error, predicted) of one transform and method over every seed, mm.
  static std::vector<std::pair<double, double>> Errors(const std::string& transform,
                                                       const std::string& method) {
    std::vector<std::pair<double, double>> errors;
    for (const SimulatedRun& run : runs_) {
      EXPECT_TRUE(run.failures.empty());
      const auto rows =
          scenarios::EvaluateCalibration(run.calibration, *run.data.truth, run.data.board,
                                         scenarios::StatedNoiseModelOf(run.data.provenance));
      for (const scenarios::ErrorRow& row : rows) {
        if (row.transform.find(transform) == std::string::npos || row.method != method) continue;
        EXPECT_TRUE(row.usable) << row.transform << " " << method << ": " << row.reason;
        errors.emplace_back(row.board_points_rms_mm, row.predicted_board_points_rms_mm);
      }
    }
    return errors;
  }

  static std::vector<SimulatedRun> runs_;
};
std::vector<SimulatedRun> AccuracyRegressionTest::runs_;

TEST_F(AccuracyRegressionTest, ArmRegistrationsStayWithinTheTheorysBounds) {
  // Each arm's board-point error e is, to first order, a zero-mean Gaussian error of predicted RMS
  // p (Fitzpatrick-West or the dot-one derivation for the random part, the kinematic error as a
  // common offset in quadrature), so sum(e^2) / sum(p^2) over 3 arms x 8 seeds is about
  // chi-square with some 70 degrees of freedom over 70: its 99.9 % quantile is 1.6 and its 0.1 %
  // quantile 0.55. The upper bound catches a registration that got worse; the lower one, loosened
  // to 0.3 for the offset model's approximation, catches noise that is no longer applied (beating
  // the theory is a bug, facts.md).
  for (const char* method : {"rigidcal", "rigidcal_procrustes"}) {
    double measured = 0, predicted = 0;
    for (const auto& [e, p] : Errors(".X_WB", method)) {
      ASSERT_TRUE(std::isfinite(p)) << "the simulator states its noise model";
      measured += e * e;
      predicted += p * p;
    }
    EXPECT_LT(measured / predicted, 1.6) << method;
    EXPECT_GT(measured / predicted, 0.3) << method;
  }
}

TEST_F(AccuracyRegressionTest, PapersCameraIsOffByItsPredictedError) {
  // The paper's camera registration is off by what the depth scale bias and the camera unit's
  // systematic errors (ripple, drift, colour-to-depth extrinsic, intrinsics) predict
  // (calib/error_theory.h; the simulator states p, the RMS over units at the seed's geometry).
  // Each seed is one unit's draw, so its error e scatters about p: over 8 seeds the mean of
  // e^2 / p^2 fell between 0.29 and 2.32 in 5000 groups of 8 units of the fast mode's model
  // (CameraErrorTheoryTest, which also checks each term; FastModeAgreementTest pairs the two
  // modes seed by seed). Everything else (the in-plane rotation from four corners, 0.01 mm at the
  // dots; the depth white noise over 60 000 points, under 0.02 mm) adds to p's 1.5-2 mm well
  // under 1 % in mean square. A regression of the alignment (a tilt, a wrong ray) moves e by
  // millimetres; a source no longer applied takes the ratio below the bound.
  double ratio = 0;
  const auto errors = Errors("camera.X_WC", "rigidcal");
  ASSERT_EQ(errors.size(), static_cast<size_t>(kSeeds));
  for (const auto& [e, p] : errors) {
    ASSERT_TRUE(std::isfinite(p));
    std::cout << "camera error " << e << " mm, predicted RMS " << p << " mm\n";
    ratio += e * e / (p * p) / static_cast<double>(errors.size());
  }
  EXPECT_GT(ratio, 0.29);
  EXPECT_LT(ratio, 2.32);
}

TEST_F(AccuracyRegressionTest, PapersHandEyeStaysWithinItsPredictedBound) {
  // The chain X_KC = inverse(X_WK) inverse(X_CW) adds the ECM registration's and the camera's
  // errors; their predictions in quadrature are an upper estimate (the two may partly cancel).
  // Each is an RMS over draws, so the bound is on the mean of e^2 / p^2 over the 8 seeds: the
  // camera's upper bound above (2.32), which the ECM's share, with more degrees of freedom
  // (ArmRegistrationsStayWithinTheTheorysBounds: 1.6), only lowers. A worse chain fails.
  for (const char* method : {"rigidcal", "rigidcal_procrustes"}) {
    double ratio = 0;
    const auto errors = Errors("hand_eye.X_KC", method);
    for (const auto& [e, p] : errors) ratio += e * e / (p * p) / static_cast<double>(errors.size());
    EXPECT_LT(ratio, 2.32) << method;
  }
}

TEST_F(AccuracyRegressionTest, PapersChainRotatesBetterThanTsaiOnEverySeed) {
  // No closed form bounds AX = XB here; facts.md says its rotation error grows as 1 / motion angle,
  // and the RCM keeps the ECM's motions small: on every seed the depth-aligned chain must turn less
  // wrongly than Tsai-Lenz. (The comparison, not a number: a change that breaks either shows.)
  for (const SimulatedRun& run : runs_) {
    const TransformError paper =
        CompareTransforms(*Get(run.calibration.hand_eye, "rigidcal").X, *run.data.truth->X_KC);
    const TransformError tsai =
        CompareTransforms(*Get(run.calibration.hand_eye, "tsai").X, *run.data.truth->X_KC);
    EXPECT_LT(paper.rotation_rad, tsai.rotation_rad);
  }
}

}  // namespace
}  // namespace rigidcal
