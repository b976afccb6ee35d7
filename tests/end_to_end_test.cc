// Simulate -> calibrate (ArUco on rendered pixels, alignment on rendered depth) -> compare with the
// simulator's ground truth: the "done when" of the end-to-end calibration (issue 4).
#include <gtest/gtest.h>

#include <numbers>

#include "calib/metrics.h"
#include "calib/test/testing.h"
#include "dataset/dataset.h"
#include "scenarios/calibrate.h"
#include "scenarios/evaluate.h"
#include "sim/config.h"
#include "sim/simulate.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

struct SimulatedRun {
  dataset::Dataset data;
  dataset::CalibrationFile calibration;
  std::vector<std::string> failures;
};

SimulatedRun SimulateAndCalibrate(const sim::SimulationConfig& config, std::uint64_t seed) {
  const fs::path staging = testing::TestTempPath("staging"), folder = testing::TestTempPath("dataset");
  fs::remove_all(staging);
  fs::remove_all(folder);
  dataset::WriteDataset(sim::SimulateDataset(config, seed, staging), folder, staging);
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

const dataset::Estimate& Get(const dataset::Named<dataset::Estimate>& named, const std::string& key) {
  const dataset::Estimate* estimate = dataset::Find(named, key);
  if (estimate == nullptr || !estimate->usable || !estimate->X) throw std::runtime_error(key + " not usable");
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
  // Arms: touches are exact, so the registration is exact up to round-off (issue 4: 0.05 mm, 0.01 deg).
  for (const auto& [arm, estimates] : run.calibration.arms) {
    for (const auto& [method, estimate] : estimates.by_method) {
      ASSERT_TRUE(estimate.usable) << arm << " " << method << ": " << estimate.reason;
      EXPECT_TRUE(testing::CompareTransforms(*estimate.X, truth.X_WB.at(arm), 0.01 * kDeg, 0.05e-3))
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
  for (int i = 0; i < run.data.board.dot_count(); ++i) p_W_targets.push_back(run.data.board.DotsInBoard().col(i));
  for (const auto& xy : config.cell.ring_locations) p_W_targets.emplace_back(xy.x(), xy.y(), 0.0);
  for (const Eigen::Vector3d& p_W : p_W_targets) {
    const Eigen::Vector3d p_C = truth.X_WC->inverse() * p_W;
    EXPECT_LT((X_WC * p_C - p_W).norm(), 0.3e-3) << "target " << p_W.transpose();
  }
  // The camera on the ECM (issue 4: 0.3 mm and 0.1 degrees).
  EXPECT_TRUE(testing::CompareTransforms(*Get(run.calibration.hand_eye, "rigidcal").X, *truth.X_KC, 0.1 * kDeg, 0.3e-3));
}

TEST(EndToEndTest, WithDefaultNoiseThePapersChainBeatsTsaiAndTheDepthBiasShowsAsPredicted) {
  const sim::SimulationConfig config = sim::DefaultSimulationConfig();
  const SimulatedRun run = SimulateAndCalibrate(config, 7);
  ASSERT_TRUE(run.failures.empty()) << run.failures.front();
  const dataset::Truth& truth = *run.data.truth;
  const TransformError paper = CompareTransforms(*Get(run.calibration.hand_eye, "rigidcal").X, *truth.X_KC);
  const TransformError colour_range =
      CompareTransforms(*Get(run.calibration.hand_eye, "rigidcal_colour_range").X, *truth.X_KC);
  const TransformError tsai = CompareTransforms(*Get(run.calibration.hand_eye, "tsai").X, *truth.X_KC);
  // Rotation: the depth plane fixes the camera's tilt far better than AX = XB over the small
  // motions an RCM allows (Tsai-Lenz's error grows as 1 / motion angle, facts.md).
  EXPECT_LT(paper.rotation_rad, tsai.rotation_rad);
  // Translation with the D435's depth scale bias (facts.md: -1.93 %, out of the box): the paper's
  // alignment puts the marker centre on the biased depth plane, so the camera moves along its ray
  // by bias x range (7.1 mm at 0.37 m). The error must be that, within the other errors' few mm.
  const double range_m = (truth.X_WC->inverse().translation()).norm();
  const double bias_error_m = std::abs(config.noise.depth_scale_bias) * range_m;
  EXPECT_NEAR(paper.translation_m, bias_error_m, 2e-3) << "range " << range_m;
  // Keeping the colour range removes the bias: then the chain beats Tsai in both.
  EXPECT_LT(colour_range.translation_m, tsai.translation_m);
  EXPECT_LT(colour_range.rotation_rad, tsai.rotation_rad);
}

}  // namespace
}  // namespace rigidcal
