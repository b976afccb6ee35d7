// The harness's floor: with every noise knob at zero (models/noise_free.yaml)
// the arms are exact, the rendered camera is the only thing left between the paper's chain and the
// truth, and a method that is exact on exact data must come out exact to the harness's floor:
// under 0.05 mm mean in every camera benchmark and X_WC within 0.05 mm / 0.01 deg. The full
// rendered bench of seed 7 (rigidcal bench --config models/noise_free.yaml).
//
// Why 0.05 mm: a tenth of the 0.5 mm that the paper's chain reaches with a tared camera's noise
// (docs/benchmarks.md), so that the harness resolves the methods' errors and not its own.
// Measured (docs/benchmarks.md, "The zero-noise floor"): grasping 0.008 mm, moving ECM 0.009 mm,
// spiral 0.019 mm, X_WC 0.046 mm / 0.0059 deg (the rotation, 0.0059 deg at the 0.37 m range, is
// 0.038 mm of it: the colour pose's in-plane turn, which the depth alignment keeps; the ArUco
// corners' error there is cornerSubPix's own on any pixel-integrating camera,
// vision/test/aruco_detection_test.cc). An older renderer gave 0.233, 0.221, 0.330 mm
// and 0.107 mm / 0.0115 deg: the multisampled depth read (-1/8, -3/8) px off the pixel centre
// (now a single-sampled depth pass, sim/renderer.h), the board's top 50 um below the marker (now
// flush, sim/mjcf.h) and the 16UC1 stream's 1 mm steps, which no knob removed (the finders now
// read the depth as the quantisation knob leaves it, rig::RgbdFrame::depth_m). Each of the three
// alone keeps a benchmark above the bound.
#include <gtest/gtest.h>

#include <filesystem>

#include "bench/bench.h"
#include "calib/test/testing.h"
#include "report/statistics.h"
#include "sim/config.h"

namespace rigidcal {
namespace {

constexpr double kFloor_mm = 0.05;
constexpr double kFloor_deg = 0.01;

double MeanMm(const std::vector<double>& errors_m) { return report::StatsOf(errors_m).mean_mm; }

TEST(NoiseFreeFloorTest, ThePapersChainIsExactToTheHarnesssFloorInEveryCameraBenchmark) {
  sim::SimulationConfig config = sim::DefaultSimulationConfig();
  config.noise = sim::NoiseConfig::Zero();  // models/noise_free.yaml
  const bench::BenchOptions options = bench::DefaultBenchOptions(config, 7, /*quick=*/false);
  const std::filesystem::path work = testing::TestTempPath("noise_free_floor");
  const bench::BenchResult result = bench::RunBench(options, work);
  std::filesystem::remove_all(work);
  ASSERT_TRUE(result.calibration_failures.empty()) << result.calibration_failures.front();

  bool camera_checked = false;
  for (const scenarios::ErrorRow& row : result.calibration_errors) {
    if (row.transform != "camera.X_WC" || row.method != "rigidcal") continue;
    ASSERT_TRUE(row.usable) << row.reason;
    EXPECT_LT(row.translation_mm, kFloor_mm);
    EXPECT_LT(row.rotation_deg, kFloor_deg);
    camera_checked = true;
  }
  EXPECT_TRUE(camera_checked) << "no camera.X_WC row for rigidcal";

  // The practitioner's baseline: the reprojection refinement on the ChArUco
  // session is exact on exact data (calib/test/hand_eye_refinement_test.cc), so with the arms
  // exact it must come out within the same floor on rendered corners: 0.05 mm / 0.01 deg on X_KC,
  // what the paper's X_WC must meet (the camera 0.37 m from the target, as X_WC's range).
  // Measured, seed 7: 0.033 mm and 0.0048 degrees (15 captures, about 500 rendered corners; the
  // single views' poses err by up to 0.10 mm and 0.064 degrees, sim/test/charuco_session_test.cc,
  // and the refinement over all of them averages that down). Before the second cornerSubPix on
  // OpenCV 4.6's ChArUco corners (vision/charuco_detection.cc) their common +0.5 px offset alone
  // moved each view by 0.3 mm.
  bool refined_checked = false;
  for (const scenarios::ErrorRow& row : result.calibration_errors) {
    if (row.transform != "hand_eye.X_KC" || row.method != "refined_charuco") continue;
    ASSERT_TRUE(row.usable) << row.reason;
    EXPECT_LT(row.translation_mm, kFloor_mm);
    EXPECT_LT(row.rotation_deg, kFloor_deg);
    std::printf("noise-free floor: refined_charuco X_KC %.4f mm, %.5f deg\n", row.translation_mm,
                row.rotation_deg);
    refined_checked = true;
  }
  EXPECT_TRUE(refined_checked) << "no hand_eye.X_KC row for refined_charuco";

  std::vector<double> grasping, moving, spiral;
  for (const bench::GraspRow& row : result.grasping.rows) {
    if (row.method == "rigidcal" && row.reached) grasping.push_back(row.error_m);
  }
  for (const bench::GraspRow& row : result.moving_ecm.rows) {
    if (row.method == "rigidcal" && row.reached) moving.push_back(row.error_m);
  }
  for (const bench::SpiralRow& row : result.spiral.rows) {
    if (row.method == "rigidcal" && row.measured) spiral.push_back(row.kinematic_vs_camera_m);
  }
  // Every reach and frame of the full bench, none lost: both PSMs reach each of 9 x 10 and of
  // 9 x 3 x 3 ring placements; 80 spiral frames.
  EXPECT_EQ(grasping.size(), 180u);
  EXPECT_EQ(moving.size(), 162u);
  EXPECT_EQ(spiral.size(), 80u);
  EXPECT_LT(MeanMm(grasping), kFloor_mm);
  EXPECT_LT(MeanMm(moving), kFloor_mm);
  EXPECT_LT(MeanMm(spiral), kFloor_mm);
  std::printf("noise-free floor: grasping %.4f mm, moving ECM %.4f mm, spiral %.4f mm\n",
              MeanMm(grasping), MeanMm(moving), MeanMm(spiral));

  // The paper's observables. The known-location score goes through the same
  // exact chain, so the same floor holds.
  std::vector<double> known, centroid;
  for (const bench::GraspRow& row : result.grasping.rows) {
    if (row.method == "rigidcal" && row.reached) known.push_back(row.known_location_error_m);
  }
  for (const bench::SpiralRow& row : result.spiral.centroid_rows) {
    if (row.method == "rigidcal" && row.measured) centroid.push_back(row.kinematic_vs_camera_m);
  }
  EXPECT_EQ(known.size(), 180u);
  EXPECT_EQ(centroid.size(), 80u);
  EXPECT_LT(MeanMm(known), kFloor_mm);
  // The centroid finder is not exact on exact images, and the row exists to show it: PSM1's jaws
  // and shaft (coming from W's -y) hide part of the sphere, and the centroid of what is left moves
  // away from them (measured: 1.16 mm mean, all of it along +y; docs/benchmarks.md). What holds
  // on any image is the geometry: the visible part's centroid lies on the sphere's disc, so the
  // point is off by less than one radius (3 mm) in every frame.
  EXPECT_LT(report::StatsOf(centroid).max_mm, 3.0);
  std::printf(
      "noise-free floor: grasping vs known location %.4f mm, spiral (centroid) %.4f mm "
      "mean, %.4f max\n",
      MeanMm(known), MeanMm(centroid), report::StatsOf(centroid).max_mm);
}

}  // namespace
}  // namespace rigidcal
