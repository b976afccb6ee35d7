// The stereo endoscope's benchmark finders (vision/stereo_object_finders.h, through
// StereoImageMeasurements) on MuJoCo's rendered pairs of models/cell_endoscope.yaml, noise-free,
// against the simulator's truth: the ring at each of its nine locations from three distances, and
// the ring and PSM1's tip sphere through a quick run of the benchmarks.
#include <gtest/gtest.h>

#include <cstdio>

#include "bench/bench.h"
#include "bench/camera_measurements.h"
#include "bench/simulated_cell.h"
#include "calib/frames.h"
#include "sim/simulator.h"

namespace rigidcal::bench {
namespace {

sim::SimulationConfig NoiseFreeEndoscopeCell() {
  sim::SimulationConfig config =
      sim::LoadSimulationConfig(sim::DefaultConfigPath().parent_path() / "cell_endoscope.yaml");
  config.noise = sim::NoiseConfig::Zero();
  return config;
}

// The finder's error in C (mm) at each ring location, the ECM at `insertion_m`.
std::vector<Eigen::Vector3d> RingErrorsInC(const sim::SimulationConfig& config,
                                           double insertion_m) {
  sim::Simulator simulator(config, 7);
  for (const auto& [arm, q] : config.procedure.park_jp) simulator.arm(arm).move_jp(q);
  Eigen::VectorXd ecm_jp = config.procedure.ecm_calibration_jp;
  ecm_jp[2] = insertion_m;
  simulator.arm(kEcm).move_jp(ecm_jp);
  SimulatedCell cell(simulator);
  RectifiedStereo stereo;
  stereo.left = simulator.intrinsics();
  stereo.right_cx_px = stereo.left.cx;
  stereo.baseline_m = config.camera.baseline_m;
  StereoImageMeasurements measurements(stereo);
  std::vector<Eigen::Vector3d> errors;
  for (int location = 1; location <= cell.ring_location_count(); ++location) {
    cell.PlaceRing(location);
    const vision::RingDetection ring = measurements.MeasureRing(cell);
    EXPECT_TRUE(ring.found) << "location " << location << ": " << ring.reason;
    if (!ring.found) continue;
    const Eigen::Vector3d truth_C = cell.TrueCameraInW().inverse() * cell.TrueRingCentreInW();
    errors.push_back((ring.p_C - truth_C) * 1e3);
    std::printf("insertion %.2f m, ring %d at z %.1f mm: error in C (%+.3f, %+.3f, %+.3f) mm\n",
                insertion_m, location, truth_C.z() * 1e3, errors.back().x(), errors.back().y(),
                errors.back().z());
  }
  return errors;
}

// Measured (vision/stereo_object_finders.h): across the line of sight within 0.085 mm, along it
// 0.17-0.46 mm nearer the camera at 88-168 mm. The bounds leave a margin of about a third over
// what was measured, so that a finder that gets worse (the thresholded centroid moved the ring
// by up to 0.75 mm along the line of sight and 0.17 mm across it) fails.
TEST(StereoMeasurements, TheRingIsFoundAtEveryLocationAndDistanceNearItsTrueCentre) {
  const sim::SimulationConfig config = NoiseFreeEndoscopeCell();
  for (double insertion_m : {0.05, 0.10, 0.13}) {
    const std::vector<Eigen::Vector3d> errors = RingErrorsInC(config, insertion_m);
    ASSERT_EQ(errors.size(), 9u);
    for (const Eigen::Vector3d& e : errors) {
      EXPECT_LT(e.head<2>().norm(), 0.12);
      EXPECT_LT(e.z(), 0.0);
      EXPECT_GT(e.z(), -0.6);
    }
  }
}

// The benchmarks on the stereo cell (noise-free, quick): every ring found, within the bound
// above, and the spiral's sphere in every frame. The instrument hides a part of the sphere in
// most frames and its limb is fitted where it shows: measured within 0.47 mm (across the line of
// sight 0.08 mm, along it -0.47 to +0.05 mm, nearer the camera as the ring); the bound, 0.65 mm,
// leaves a third over that, and the silhouette's centroid (0.8-1.2 mm off) or the limb fit that
// kept the pixels next to the hidden part (0.75 mm) would fail it.
TEST(StereoMeasurements, TheBenchmarksFindTheRingAndTheSphereInEveryFrame) {
  BenchOptions options = DefaultBenchOptions(NoiseFreeEndoscopeCell(), 7, /*quick=*/true);
  options.run_dual_arm = false;
  const std::filesystem::path work =
      std::filesystem::temp_directory_path() / "rigidcal_stereo_measurements_test";
  std::filesystem::remove_all(work);
  const BenchResult result = RunBench(options, work);
  std::filesystem::remove_all(work);
  for (const GraspingResult* grasping : {&result.grasping, &result.moving_ecm}) {
    ASSERT_FALSE(grasping->observations.empty());
    for (const RingObservation& o : grasping->observations) {
      EXPECT_TRUE(o.ring.found) << "location " << o.location << ": " << o.ring.reason;
      if (o.ring.found) {
        EXPECT_LT(o.finder_error_m(), 0.6e-3) << "location " << o.location;
      }
    }
  }
  ASSERT_FALSE(result.spiral.frames.empty());
  for (const SpiralFrame& frame : result.spiral.frames) {
    if (!frame.reached) continue;
    EXPECT_TRUE(frame.marker.found) << "frame " << frame.index << ": " << frame.marker.reason;
    if (!frame.marker.found) continue;
    const Eigen::Vector3d truth_C = frame.X_WC_true.inverse() * frame.p_W_true;
    const Eigen::Vector3d error_C = (frame.marker.p_C - truth_C) * 1e3;
    std::printf("spiral frame %d at z %.1f mm: sphere finder error in C (%+.3f, %+.3f, %+.3f) mm\n",
                frame.index, truth_C.z() * 1e3, error_C.x(), error_C.y(), error_C.z());
    EXPECT_LT(frame.finder_error_m(), 0.65e-3) << "frame " << frame.index;
  }
}

}  // namespace
}  // namespace rigidcal::bench
