#include "bench/bench.h"

#include <gtest/gtest.h>

#include "calib/test/testing.h"
#include "report/statistics.h"

namespace rigidcal::bench {
namespace {

double MaxOf(const std::vector<double>& errors_m) {
  return report::StatsOf(errors_m).max_mm * 1e-3;
}

// With every noise knob at zero the calibration of the arms is exact, and what is left of every
// benchmark's error is the camera's measurement floor. With a single-sampled depth
// pass, the board flush with the marker, the finders reading the depth unrounded when the
// quantisation knob is 0, the full zero-noise bench of seed 7 gives ring finder 0.015 mm, grasping
// 0.011 mm, moving ECM 0.015 mm, marker finder 0.026 mm, spiral 0.024 mm at most
// (docs/benchmarks.md, "The zero-noise floor"; tests/noise_free_floor_test.cc holds its means to
// 0.05 mm). The bounds here are an older renderer's floors (ring finder 0.41 mm, grasping
// 0.35 mm, moving ECM 0.43 mm; marker finder 0.76 mm, spiral 0.81 mm) with a margin of about 1.2:
// this quick run's subset must stay below what the old renderer reached, whatever the causes.
constexpr double kRingFloor_m = 0.5e-3;
constexpr double kMarkerFloor_m = 1.0e-3;  // a 6 mm sphere, partly hidden by the jaws

TEST(RunBench, WithZeroNoiseEveryErrorIsTheCamerasFloor) {
  sim::SimulationConfig config = sim::DefaultSimulationConfig();
  config.noise = sim::NoiseConfig::Zero();
  BenchOptions options = DefaultBenchOptions(config, 7, /*quick=*/true);
  const std::filesystem::path work = rigidcal::testing::TestTempPath("work");
  const BenchResult result = RunBench(options, work);
  std::filesystem::remove_all(work);
  ASSERT_FALSE(result.methods.empty());
  const Method& rigidcal = result.methods.front();
  ASSERT_EQ(rigidcal.name, "rigidcal");
  ASSERT_TRUE(rigidcal.usable) << rigidcal.reason;
  for (const scenarios::ErrorRow& row : result.calibration_errors) {
    if (row.transform.find("X_WB") != std::string::npos) {
      EXPECT_LT(row.translation_mm, 1e-6) << row.transform << " " << row.method;
    }
  }
  std::vector<double> grasp, finder, moving, dual, spiral_kc, spiral_marker;
  for (const GraspRow& row : result.grasping.rows) {
    if (row.method == "rigidcal" && row.reached) grasp.push_back(row.error_m);
  }
  for (const RingObservation& o : result.grasping.observations)
    finder.push_back(o.finder_error_m());
  for (const GraspRow& row : result.moving_ecm.rows) {
    if (row.method == "rigidcal" && row.reached) moving.push_back(row.error_m);
  }
  for (const DualArmRow& row : result.dual_arm) {
    if (row.method == "rigidcal" && row.reached) dual.push_back(row.deviation_m);
  }
  for (const SpiralRow& row : result.spiral.rows) {
    if (row.method == "rigidcal" && row.measured) spiral_kc.push_back(row.kinematic_vs_camera_m);
  }
  for (const SpiralFrame& f : result.spiral.frames) spiral_marker.push_back(f.finder_error_m());
  ASSERT_FALSE(grasp.empty());
  ASSERT_FALSE(dual.empty());
  ASSERT_FALSE(spiral_kc.empty());
  EXPECT_LT(MaxOf(dual), 1e-6);  // exact arms, exact registration: nothing but round-off
  EXPECT_LT(MaxOf(grasp), kRingFloor_m);
  EXPECT_LT(MaxOf(moving), kRingFloor_m);
  EXPECT_LT(MaxOf(finder), kRingFloor_m);
  EXPECT_LT(MaxOf(spiral_kc), kMarkerFloor_m);
  EXPECT_LT(MaxOf(spiral_marker), kMarkerFloor_m);
  // The arms are exact, so the spiral's kinematic trajectory is the truth.
  for (const SpiralRow& row : result.spiral.rows) {
    if (row.method == "rigidcal" && row.measured) {
      EXPECT_LT(row.kinematic_vs_true_m, 1e-6);
    }
  }
}

// The fast mode: one RunBench call renders nothing, writes nothing, and still measures every
// benchmark; without noise the analytic sensor keeps the depth stream's 1 mm step and the rendered
// pipeline's corner error (sim/analytic_sensor.h, present at zero noise as in the rendered mode),
// so the zero-noise camera benchmarks are within about a tenth of a millimetre of the truth.
TEST(RunBench, TheAnalyticModeRendersNothingAndMeasuresEveryBenchmark) {
  sim::SimulationConfig config = sim::DefaultSimulationConfig();
  config.noise = sim::NoiseConfig::Zero();
  BenchOptions options = DefaultBenchOptions(config, 7, /*quick=*/true);
  options.sensor = SensorMode::kAnalytic;
  const std::filesystem::path work = rigidcal::testing::TestTempPath("analytic_work_never_made");
  std::filesystem::remove_all(work);
  const BenchResult result = RunBench(options, work);
  EXPECT_FALSE(std::filesystem::exists(work));
  ASSERT_TRUE(result.calibration_failures.empty()) << result.calibration_failures.front();
  for (const BenchResult::CaptureTiming& timing : result.capture_timings) {
    EXPECT_EQ(timing.captures, 0) << timing.stage;
  }
  ASSERT_FALSE(result.methods.empty());
  const std::string paper = result.methods.front().name;
  // What is left is the 1 mm depth step's white share (0.29 mm / sqrt(N) per axis): over the board
  // region's 60 000 pixels nothing, over the ring's ~500 0.013 mm and the sphere's ~170 0.022 mm;
  // the 3-D norm of such an error stays below 4.03 sigma (chi with 3 degrees of freedom, 99.9 %):
  // 0.06 mm for the ring, 0.1 mm for the sphere. And the corner error's share in the paper's
  // camera pose (the depth alignment keeps the colour pose's in-plane position): at zero noise,
  // seeds 300..311 (docs/fast-mode.md), the camera is off by 0.047 +- 0.034 mm and the quick
  // grasping by 0.071 +- 0.049 mm (each seed's mean over its locations), so the grasping bound is
  // that mean plus 3 sd, 0.22 mm, below the rendered mode's own 0.256 mm floor.
  for (const GraspRow& row : result.grasping.rows) {
    if (row.method != paper) continue;
    ASSERT_TRUE(row.reached) << row.reason;
    EXPECT_LT(row.error_m, 0.22e-3) << "location " << row.location;
  }
  int spiral_measured = 0;
  for (const SpiralRow& row : result.spiral.rows) {
    if (row.method != paper) continue;
    ASSERT_TRUE(row.measured) << row.reason;
    EXPECT_LT(row.kinematic_vs_camera_m, 0.1e-3) << "frame " << row.frame;
    ++spiral_measured;
  }
  EXPECT_EQ(spiral_measured, options.spiral.frames);
  EXPECT_EQ(result.spiral.overlay_index, -1);  // no image to overlay
  EXPECT_FALSE(result.moving_ecm.rows.empty());
  EXPECT_FALSE(result.dual_arm.empty());
  // And a selection: the calibration alone builds no second simulator and leaves the rest empty.
  options.run_grasping = options.run_dual_arm = options.run_spiral = options.run_moving_ecm = false;
  const BenchResult calibration_only = RunBench(options, work);
  EXPECT_FALSE(calibration_only.calibration_errors.empty());
  EXPECT_TRUE(calibration_only.grasping.rows.empty());
  EXPECT_TRUE(calibration_only.dual_arm.empty());
  EXPECT_TRUE(calibration_only.spiral.rows.empty());
  EXPECT_TRUE(calibration_only.moving_ecm.rows.empty());
}

}  // namespace
}  // namespace rigidcal::bench
