#pragma once
// `rigidcal bench`: the published validation replayed in the simulated cell, for every calibration
// method, against ground truth (../shared/method.md, Benchmarks; docs/benchmarks.md).
//
//   simulate a dataset (scenarios::SimulateDataset, config and seed)
//   -> calibrate it with every method (scenarios::Calibrate on the images' marker poses)
//   -> a fresh simulator of the same config and seed (the same true cell: arms, bases, adapter;
//      fresh reading noise, Simulator::SeedReadingNoise(1)) runs, through the rig interface,
//      grasping (1), dual-arm (2), spiral (3) and the moving endoscope (4) for every method.
//
// Library code: it reports progress through a callback and returns the measurements; report.h
// writes them.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bench/camera_measurements.h"
#include "bench/cell.h"
#include "bench/dual_arm.h"
#include "bench/grasping.h"
#include "bench/methods.h"
#include "bench/spiral.h"
#include "calib/camera_model.h"
#include "dataset/calibration_file.h"
#include "dataset/dataset.h"
#include "scenarios/evaluate.h"
#include "sim/config.h"

namespace rigidcal::bench {

struct BenchOptions {
  sim::SimulationConfig config;
  std::uint64_t seed = 7;
  bool quick = false;
  /// Where the camera's measurements come from (bench/camera_measurements.h): rendered images
  /// through the pipeline and the finders, or the fast mode's analytic sensor model, which renders
  /// nothing and writes no file.
  SensorMode sensor = SensorMode::kRendered;
  /// Which benchmarks run; one that does not leaves its result empty. With none of them, RunBench
  /// is simulate + calibrate + evaluate (one sweep trial of the calibration alone) and builds no
  /// second simulator.
  bool run_grasping = true, run_dual_arm = true, run_spiral = true, run_moving_ecm = true;
  GraspingOptions grasping;    ///< ecm_jp: the calibration pose.
  GraspingOptions moving_ecm;  ///< ecm_jp: poses the ECM never had during calibration.
  DualArmOptions dual_arm;
  SpiralOptions spiral;
};

/// The default benchmark on `config`: 9 locations x 10 reaches; dual-arm at r = 10..40 mm, planes
/// every 10 degrees, waypoints every 15 degrees; an 80-frame spiral; 3 new ECM poses x 9
/// locations x 3 reaches. `quick` (for tests and a first look): 3 locations x 2 reaches, planes
/// every 30 degrees and waypoints every 30 degrees, 12 spiral frames, 1 new ECM pose x 3 locations
/// x 1 reach. With the stereo endoscope (camera.model stereo_endoscope) the spiral is at half the
/// scale (k = 5 mm: 5-25 mm out and up), inside its close view.
BenchOptions DefaultBenchOptions(const sim::SimulationConfig& config, std::uint64_t seed,
                                 bool quick);

/// The ECM poses of benchmark 4 (yaw rad, pitch rad, insertion m, roll rad): the cell's
/// calibration pose (procedure.ecm_calibration_jp) moved so that they stay within the joint
/// limits, away from it, and at the camera's working distance with every grasping location in
/// view. The D435 (calibrated at insertion 0, about 0.35 m from the board): yaw and pitch by
/// 0.05-0.12 rad, insertion 0-15 mm in, roll up to 0.35 rad. The stereo endoscope (insertion
/// 0.1 m, 120 mm; a view of 149 x 119 mm that the outer locations, 50 mm from the centre, nearly
/// fill): yaw and pitch by 0.015-0.04 rad, roll 0.1-0.2 rad, and 10-20 mm out (130-140 mm from
/// the board; the D435's turns put rings across the image's border). Throws
/// std::invalid_argument for a calibration pose of other than 4 joints.
std::vector<Eigen::VectorXd> DefaultMovingEcmPoses(const sim::SimulationConfig& config);

struct BenchResult {
  BenchOptions options;
  /// The seeds whose rows this result holds when it pools several (bench/seeds.h); empty for one
  /// seed's result (options.seed).
  std::vector<std::uint64_t> seeds;
  std::string version, source_revision;
  CameraIntrinsics camera;
  dataset::Dataset dataset;  ///< Its truth is the true cell's.
  dataset::CalibrationFile calibration;
  std::vector<std::string> calibration_failures;
  std::vector<scenarios::ErrorRow> calibration_errors;
  std::vector<Method> methods;
  GraspingResult grasping, moving_ecm;
  std::vector<DualArmRow> dual_arm;
  SpiralResult spiral;
  /// Wall-clock seconds per stage: simulate, calibrate, then each benchmark that ran (grasping,
  /// dual_arm, spiral, moving_ecm; a second simulator's construction counts to the first of them)
  /// (report.h adds report).
  std::vector<std::pair<std::string, double>> timings_s;
  /// Per stage: the captures rendered and the seconds spent in capture() (rendering and noise),
  /// to tell where the time goes.
  struct CaptureTiming {
    std::string stage;
    int captures = 0;
    double seconds = 0;
  };
  std::vector<CaptureTiming> capture_timings;
};

/// Runs everything that `options` selects. `work_dir` holds the simulated dataset's images in the
/// rendered mode (created; the caller removes it; the analytic mode leaves it alone). Safe to run
/// in several threads at once, each with its own options and work_dir (each builds its own
/// simulators; the rendered mode one OpenGL context per simulator, current in its thread). Throws what the stages throw (rig::UnreachableError for an unreachable touch, EglError
/// without OpenGL, ...); a method that fails is a row with its reason, never an exception.
BenchResult RunBench(const BenchOptions& options, const std::filesystem::path& work_dir,
                     const ProgressFn& progress = {});

}  // namespace rigidcal::bench
