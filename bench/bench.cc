#include "bench/bench.h"

#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>

#include "bench/simulated_cell.h"
#include "calib/frames.h"
#include "calib/version.h"
#include "scenarios/calibrate.h"
#include "scenarios/simulate.h"
#include "scenarios/stereo_calibrate.h"
#include "sim/simulator.h"

namespace rigidcal::bench {
namespace {

class Stopwatch {
 public:
  double Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

Eigen::VectorXd Joints(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) q[i++] = v;
  return q;
}

}  // namespace

std::vector<Eigen::VectorXd> DefaultMovingEcmPoses(const sim::SimulationConfig& config) {
  const Eigen::VectorXd& calibration_jp = config.procedure.ecm_calibration_jp;
  if (calibration_jp.size() != 4)
    throw std::invalid_argument("DefaultMovingEcmPoses: the ECM has 4 joints, not " +
                                std::to_string(calibration_jp.size()));
  // The stereo endoscope sees 149 x 119 mm from 120 mm: the D435's turns would take the outer
  // grasping locations (50 mm from the centre) out of its view, so it turns a third as far and
  // backs out 10-20 mm instead of going in (measured: with half the turns and the D435's rolls,
  // rings at locations 1 and 7 were cut by an image's border).
  std::vector<Eigen::VectorXd> poses =
      config.camera.stereo() ? std::vector<Eigen::VectorXd>{Joints({0.035, 0.025, -0.015, -0.15}),
                                                            Joints({-0.04, 0.015, -0.02, 0.2}),
                                                            Joints({0.015, -0.035, -0.01, 0.10})}
                             : std::vector<Eigen::VectorXd>{Joints({0.10, 0.08, 0.01, -0.25}),
                                                            Joints({-0.12, 0.05, 0.0, 0.35}),
                                                            Joints({0.05, -0.10, 0.015, 0.10})};
  for (Eigen::VectorXd& q : poses) q += calibration_jp;
  return poses;
}

BenchOptions DefaultBenchOptions(const sim::SimulationConfig& config, std::uint64_t seed,
                                 bool quick) {
  BenchOptions options;
  options.config = config;
  options.seed = seed;
  options.quick = quick;
  options.grasping.ecm_jp = {config.procedure.ecm_calibration_jp};
  options.grasping.park_jp = config.procedure.park_jp;
  options.moving_ecm.ecm_jp = DefaultMovingEcmPoses(config);
  options.moving_ecm.park_jp = config.procedure.park_jp;
  options.moving_ecm.reaches_per_location = 3;
  options.grasping.ready_jp = options.moving_ecm.ready_jp = options.dual_arm.ready_jp =
      DefaultReadyJp();
  // The stereo endoscope sees 149 x 119 mm from its calibration pose's 120 mm: the D435's spiral
  // (10-50 mm out and up) leaves that view by its last turn, so it is drawn at half the scale.
  if (config.camera.stereo()) options.spiral.k_m = 0.005;
  if (quick) {
    options.grasping.locations = {1, 5, 9};
    options.grasping.reaches_per_location = 2;
    options.moving_ecm.locations = {1, 5, 9};
    options.moving_ecm.reaches_per_location = 1;
    options.moving_ecm.ecm_jp.resize(1);
    options.dual_arm.plane_step_deg = 30;
    options.dual_arm.circle_step_deg = 30;
    options.spiral.frames = 12;
  }
  return options;
}

BenchResult RunBench(const BenchOptions& options, const std::filesystem::path& work_dir,
                     const ProgressFn& progress) {
  BenchResult result;
  result.options = options;
  result.version = Version();
  result.source_revision = SourceRevision();
  Stopwatch clock;

  if (progress) progress("simulate", 0, 1);
  std::optional<scenarios::AnalyticDataset> analytic;
  if (options.sensor == SensorMode::kAnalytic) {
    analytic = scenarios::SimulateDatasetAnalytic(options.config, options.seed);
    result.dataset = analytic->dataset;
  } else {
    std::filesystem::create_directories(work_dir);
    result.dataset = scenarios::SimulateDataset(options.config, options.seed, work_dir);
    result.dataset.folder = work_dir;
  }
  result.timings_s.emplace_back("simulate", clock.Lap());
  if (progress) progress("simulate", 1, 1);

  if (progress) progress("calibrate", 0, 1);
  const scenarios::MarkerPoses poses = analytic ? MarkerPosesFromAnalytic(*analytic)
                                                : scenarios::MarkerPosesFromImages(result.dataset);
  scenarios::CalibrateOptions calibrate;
  calibrate.camera_method = scenarios::DefaultCameraMethod(result.dataset);
  scenarios::CalibrationOutcome outcome = scenarios::Calibrate(result.dataset, poses, calibrate);
  result.calibration = std::move(outcome.file);
  result.calibration_failures = std::move(outcome.failures);
  result.calibration_errors = scenarios::EvaluateCalibration(
      result.calibration, result.dataset.truth.value(), result.dataset.board,
      scenarios::StatedNoiseModelOf(result.dataset.provenance));
  result.methods = MethodsOf(result.calibration);
  result.camera = result.dataset.camera.value_or(CameraIntrinsics{});
  result.timings_s.emplace_back("calibrate", clock.Lap());
  if (progress) progress("calibrate", 1, 1);
  if (!options.run_grasping && !options.run_dual_arm && !options.run_spiral &&
      !options.run_moving_ecm) {
    return result;
  }

  // The same true cell (config and seed), with reading noise independent of the dataset's.
  sim::Simulator simulator(options.config, options.seed);
  simulator.SeedReadingNoise(1);
  SimulatedCell cell(simulator);
  result.camera = simulator.intrinsics();
  std::unique_ptr<CameraMeasurements> measured;
  if (analytic) {
    measured = std::make_unique<AnalyticMeasurements>(
        analytic->model, sim::MakeRandom(options.seed, sim::RandomStream::kAnalyticCamera, 1),
        sim::MakeRandom(options.seed, sim::RandomStream::kDepthDrift, 1));
  } else if (result.dataset.camera_right) {
    measured =
        std::make_unique<StereoImageMeasurements>(scenarios::RectifiedStereoOf(result.dataset));
  } else {
    measured = std::make_unique<ImageMeasurements>();
  }
  CameraMeasurements& measurements = *measured;
  int captures_before = 0;
  double seconds_before = 0;
  const auto note_captures = [&](const std::string& stage) {
    result.capture_timings.push_back(
        {stage, cell.capture_count() - captures_before, cell.capture_seconds() - seconds_before});
    captures_before = cell.capture_count();
    seconds_before = cell.capture_seconds();
  };

  if (options.run_grasping) {
    result.grasping =
        RunGrasping(cell, measurements, result.methods, options.grasping, "grasping", progress);
    result.timings_s.emplace_back("grasping", clock.Lap());
    note_captures("grasping");
  }

  if (options.run_dual_arm) {
    result.dual_arm = RunDualArm(cell, result.methods, options.dual_arm, progress);
    result.timings_s.emplace_back("dual_arm", clock.Lap());
    note_captures("dual_arm");
  }

  if (options.run_spiral) {
    const std::string psm2(kPsm2);
    const auto park = options.config.procedure.park_jp.find(psm2);
    const Eigen::VectorXd park_psm2 =
        park != options.config.procedure.park_jp.end() ? park->second : Eigen::VectorXd::Zero(6);
    for (const auto& [arm, q] : options.config.procedure.park_jp) simulator.arm(arm).move_jp(q);
    simulator.arm(kEcm).move_jp(options.config.procedure.ecm_calibration_jp);
    result.spiral = RunSpiral(cell, measurements, result.methods, options.spiral, park_psm2,
                              DefaultReadyJp().at(std::string(kPsm1)), progress);
    result.timings_s.emplace_back("spiral", clock.Lap());
    note_captures("spiral");
  }

  if (options.run_moving_ecm) {
    result.moving_ecm =
        RunGrasping(cell, measurements, result.methods, options.moving_ecm, "moving_ecm", progress);
    result.timings_s.emplace_back("moving_ecm", clock.Lap());
    note_captures("moving_ecm");
  }
  return result;
}

}  // namespace rigidcal::bench
