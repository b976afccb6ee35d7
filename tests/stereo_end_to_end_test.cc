// The stereo endoscope end to end: `rigidcal simulate --config models/cell_endoscope.yaml` (the
// rendered rectified pair, no depth), then calibrate with the stereo camera method (the marker's
// corners triangulated, calib/stereo_marker.h), against the simulator's ground truth.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "calib/metrics.h"
#include "calib/test/testing.h"
#include "calib/units.h"
#include "dataset/dataset.h"
#include "scenarios/calibrate.h"
#include "scenarios/simulate.h"
#include "scenarios/stereo_calibrate.h"
#include "sim/config.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;

// models/cell_endoscope.yaml without its ChArUco session: the AX = XB baseline's 15 rendered pairs
// (7 s a simulation here) change none of the camera methods these tests measure (the session runs
// after the touching procedure, from its own draws). The program's test below keeps it.
sim::SimulationConfig EndoscopeCell() {
  sim::SimulationConfig config =
      sim::LoadSimulationConfig(sim::DefaultConfigPath().parent_path() / "cell_endoscope.yaml");
  config.procedure.charuco_captures = 0;
  return config;
}

// The same cell on a board whose centre carries a ChArUco patch (calib/board.h) in place of the
// single marker: 30 x 30 mm, 6 x 6 squares of 5 mm (43 px in the left eye at 119.3 mm), markers of
// 3.75 mm (32 px, 5.4 px a cell of DICT_4X4_50's 6), 25 chessboard corners, inside the dots'
// circle (its half diagonal 21 mm, the dots' inner edges 33.5 mm from the centre).
sim::SimulationConfig EndoscopePatchCell() {
  sim::SimulationConfig config = EndoscopeCell();
  Board& board = config.cell.board;
  board.pattern = BoardPattern::kCharuco;
  board.marker_size_m = 0.03;
  board.charuco_squares = 6;
  board.charuco_marker_size_m = 0.00375;
  return config;
}

struct StereoRun {
  dataset::Dataset data;
  scenarios::CalibrationOutcome outcome;
};

StereoRun SimulateAndCalibrate(const sim::SimulationConfig& config, std::uint64_t seed) {
  const std::string unique = std::to_string(::getpid()) + "_" + std::to_string(seed);
  const fs::path staging = testing::TestTempPath("stereo_staging_" + unique);
  const fs::path folder = testing::TestTempPath("stereo_dataset_" + unique);
  fs::remove_all(staging);
  fs::remove_all(folder);
  dataset::WriteDataset(scenarios::SimulateDataset(config, seed, staging), folder, staging);
  StereoRun run;
  run.data = dataset::ReadDataset(folder);
  scenarios::CalibrateOptions options;
  options.camera_method = scenarios::DefaultCameraMethod(run.data);
  run.outcome = scenarios::Calibrate(run.data, scenarios::MarkerPosesFromImages(run.data), options);
  fs::remove_all(staging);
  fs::remove_all(folder);
  return run;
}

double Diagnostic(const dataset::Estimate& estimate, const std::string& key) {
  for (const auto& [name, value] : estimate.diagnostics) {
    if (name == key) return std::get<double>(value);
  }
  throw std::runtime_error("no diagnostic " + key);
}

// The RMS over the board's dots and the point above of the distance between where the estimate
// X_WC and the truth put a point the true camera sees there: the camera registration's error at
// what Step 1 uses.
double DotsError(const Eigen::Isometry3d& X_WC, const Eigen::Isometry3d& X_WC_true,
                 const Board& board) {
  double sum = 0;
  const Eigen::Matrix3Xd dots = board.DotsInBoard();
  for (int i = 0; i <= board.dot_count(); ++i) {
    const Eigen::Vector3d p_W =
        i < board.dot_count() ? Eigen::Vector3d(dots.col(i)) : board.AboveInBoard();
    sum += (X_WC * (X_WC_true.inverse() * p_W) - p_W).squaredNorm();
  }
  return std::sqrt(sum / (board.dot_count() + 1));
}

// The stereo camera registration's error at the dots, what it predicted, and the chain's X_KC.
struct StereoErrors {
  double dots_m = 0, predicted_dots_m = 0, predicted_centre_m = 0, corner_sigma_from_rows_px = 0;
  Eigen::Vector3d centre_error_C =
      Eigen::Vector3d::Zero();  ///< The estimated camera in the true C.
  TransformError camera, hand_eye;
};

// The dataset's triangulating method: stereo_aruco, or stereo_charuco on a board with the patch.
StereoErrors ErrorsOf(const StereoRun& run) {
  const dataset::Truth& truth = *run.data.truth;
  const dataset::Estimate* camera =
      dataset::Find(run.outcome.file.camera->by_method, scenarios::DefaultCameraMethod(run.data));
  if (camera == nullptr || !camera->usable)
    throw std::runtime_error("stereo camera not usable: " + (camera ? camera->reason : ""));
  const dataset::Estimate* chain =
      dataset::Find(run.outcome.file.hand_eye, std::string("rigidcal"));
  if (chain == nullptr || !chain->usable) throw std::runtime_error("the paper's chain not usable");
  StereoErrors e;
  e.dots_m = DotsError(*camera->X, *truth.X_WC, run.data.board);
  e.predicted_dots_m = Diagnostic(*camera, "predicted_dots_mm") * 1e-3;
  e.predicted_centre_m = Diagnostic(*camera, "predicted_centre_mm") * 1e-3;
  e.corner_sigma_from_rows_px = Diagnostic(*camera, "stereo_corner_sigma_from_rows_px");
  e.camera = CompareTransforms(*camera->X, *truth.X_WC);
  e.centre_error_C = truth.X_WC->inverse() * camera->X->translation();
  e.hand_eye = CompareTransforms(*chain->X, *truth.X_KC);
  std::printf(
      "camera: dots %.3f mm (predicted %.3f), X_WC %.3f mm %.3f deg; corner sigma from rows "
      "%.3f px; X_KC %.3f mm %.3f deg\n",
      e.dots_m * 1e3, e.predicted_dots_m * 1e3, e.camera.translation_m * 1e3,
      e.camera.rotation_rad * kDegPerRad, e.corner_sigma_from_rows_px,
      e.hand_eye.translation_m * 1e3, e.hand_eye.rotation_rad * kDegPerRad);
  return e;
}

// A camera method with a chain of its own and a predicted error, from the same runs: the left eye
// alone (stereo_left, calib/marker_pose_error.h) or the joint fit to both eyes' corners
// (stereo_joint, calib/stereo_pose.h). The camera's error at the dots and in orientation, what it
// predicted for its corners, and its chain's X_KC.
struct PoseMethodErrors {
  double dots_m = 0, predicted_dots_m = 0;
  double ambiguity_ratio = 0;  ///< stereo_left's: IPPE's mirror solution's residual over its own.
  TransformError camera, hand_eye;
};

PoseMethodErrors PoseMethodErrorsOf(const StereoRun& run, const std::string& method) {
  const dataset::Estimate* camera = dataset::Find(run.outcome.file.camera->by_method, method);
  if (camera == nullptr || !camera->usable)
    throw std::runtime_error(method + " not usable: " + (camera ? camera->reason : ""));
  const dataset::Estimate* chain = dataset::Find(run.outcome.file.hand_eye, method);
  if (chain == nullptr || !chain->usable) throw std::runtime_error(method + "'s chain unusable");
  PoseMethodErrors e;
  e.dots_m = DotsError(*camera->X, *run.data.truth->X_WC, run.data.board);
  e.predicted_dots_m = Diagnostic(*camera, "predicted_dots_mm") * 1e-3;
  if (method == scenarios::kCameraMethodStereoLeft &&
      run.data.board.pattern == BoardPattern::kAruco)
    e.ambiguity_ratio = Diagnostic(*camera, "ambiguity_ratio");
  e.camera = CompareTransforms(*camera->X, *run.data.truth->X_WC);
  e.hand_eye = CompareTransforms(*chain->X, *run.data.truth->X_KC);
  std::printf("%s: dots %.3f mm (predicted %.3f), X_WC %.3f mm %.3f deg; X_KC %.3f mm\n",
              method.c_str(), e.dots_m * 1e3, e.predicted_dots_m * 1e3,
              e.camera.translation_m * 1e3, e.camera.rotation_rad * kDegPerRad,
              e.hand_eye.translation_m * 1e3);
  return e;
}

const std::string kLeft = scenarios::kCameraMethodStereoLeft;
const std::string kJoint = scenarios::kCameraMethodStereoJoint;

// With every noise knob at 0 the stereo registration is exact but for the renderer's and the
// detector's sub-pixel floor. The stereo methods' corners are the outline fit's
// (vision/corner_edge_fit.h: 0.00 +- 0.03 px on MuJoCo's frames, where cornerSubPix leaves
// 0.12 +- 0.09 px inward and 0.18 px sd along the outline). Measured at ECM insertions 0.100,
// 0.103, 0.107 m (seed 7, depth 117-124 mm): the triangulated camera is off only along its
// optical axis (C's z), by 0.17, 0.71 and 0.34 mm, exact across it to 3 um and in orientation to
// 0.001 degrees. Those depth errors are disparity errors of 0.06-0.23 px (Z^2 / (f B) =
// 3.07 mm per px), several times what four corners of 0.03 px explain; their cause is not known
// (with cornerSubPix's corners they were 0.20-0.88 mm). A misplaced right eye (another baseline, a
// vertical offset, a turn) would show as a scale of the depth at every pose, a lateral offset or
// a tilt: the bounds are the measured floor with about 15 % margin.
TEST(StereoEndToEndTest, NoiseFreeCellIsExactToTheRenderersFloor) {
  sim::SimulationConfig config = EndoscopeCell();
  config.noise = sim::NoiseConfig::Zero();
  int refused = 0;  // views where the left eye alone refused the pose as a coin flip of tilts
  for (double insertion_m : {0.1, 0.103, 0.107}) {
    config.procedure.ecm_calibration_jp[2] = insertion_m;
    const StereoRun run = SimulateAndCalibrate(config, 7);
    ASSERT_TRUE(run.outcome.failures.empty()) << run.outcome.failures.front();
    const StereoErrors e = ErrorsOf(run);
    const Eigen::Vector3d p_C = e.centre_error_C;
    EXPECT_LT(std::hypot(p_C.x(), p_C.y()), 5e-6) << "insertion " << insertion_m;
    EXPECT_LT(std::abs(p_C.z()), 0.82e-3) << "insertion " << insertion_m;
    EXPECT_LT(e.camera.rotation_rad, 0.01 * kRadPerDeg) << "insertion " << insertion_m;
    // The arms' touches are exact: the chain's X_KC carries the camera's error alone.
    EXPECT_NEAR(e.hand_eye.translation_m, e.camera.translation_m, 1e-5);
    // The left eye alone (stereo_left) and the joint fit to both eyes' corners (stereo_joint) on
    // the same images. The joint fit, started from the left eye's pose and the triangulated one:
    // 0.016, 0.034, 0.081 mm at the dots and under 0.001 degrees; bounded with about 15 % margin.
    const PoseMethodErrors joint = PoseMethodErrorsOf(run, kJoint);
    EXPECT_LT(joint.dots_m, 0.095e-3) << "insertion " << insertion_m;
    EXPECT_LT(joint.camera.rotation_rad, 0.01 * kRadPerDeg) << "insertion " << insertion_m;
    EXPECT_NEAR(joint.hand_eye.translation_m, joint.camera.translation_m, 1e-5);
    // The left eye alone: nearly face-on one image hardly tells the tilt from its mirror's. These
    // three views are 0.84-1.07 degrees from face-on, where 0.1 px corners would turn the pose
    // past face-on with a 5-11 % chance (calib/marker_pose_error.h): stereo_left must refuse
    // them, saying so (before it did, at 0.103 m it took the mirror tilt, 2.1 mm at the dots and
    // 4.9 degrees, from a bad IPPE start). The joint fit, whose second eye and disparity tell the
    // tilts apart, measures them all (above). Any pose stereo_left does give must be right.
    const dataset::Estimate* left_camera = dataset::Find(run.outcome.file.camera->by_method, kLeft);
    ASSERT_NE(left_camera, nullptr);
    if (!left_camera->usable) {
      ++refused;
      EXPECT_NE(left_camera->reason.find("cannot tell the marker's tilt from its mirror's"),
                std::string::npos)
          << left_camera->reason;
      EXPECT_GT(Diagnostic(*left_camera, "mirror_tilt_chance"), scenarios::kMaxMirrorTiltChance);
      continue;
    }
    const PoseMethodErrors left = PoseMethodErrorsOf(run, kLeft);
    EXPECT_NEAR(left.hand_eye.translation_m, left.camera.translation_m, 1e-5);
    // 0.084 and 0.127 mm at the dots, 0.195 and 0.181 degrees (the camera frame's orientation;
    // at the dots its lever arm is 35 mm) where it took the right tilt; bounded with about 15 %
    // margin.
    EXPECT_LT(left.dots_m, 0.15e-3) << "insertion " << insertion_m;
    EXPECT_LT(left.camera.rotation_rad, 0.23 * kRadPerDeg) << "insertion " << insertion_m;
  }
  std::printf("stereo_left refused %d of 3 views\n", refused);
  EXPECT_EQ(refused, 3);
}

// With the default noise (models/cell_endoscope.yaml: the arms' and the colour noise of
// cell.yaml, the image warp's corners of about 0.07 px, the stereo calibration's 0.1 px row error,
// the board's 0.1 % print scale) the camera's error at the dots over seeds against the method's
// predicted error (predicted_dots_mm: 0.1 px per corner coordinate, facts.md's figure for real
// sub-pixel corners, propagated to first order, calib/stereo_marker.h). That error is the tilt's:
// were the corners' errors Gaussian at 0.1 px, the mean square over 4 seeds would be about chi^2
// with 8 degrees of freedom over 8 times the predicted one, below 1/16 or above 4 with probability
// under 1e-4 each. The corners here are somewhat better than 0.1 px and the row error and print
// scale add what the prediction leaves out, so the bounds [0.25, 2] on the RMS ratio guard
// against a prediction off by a factor of 4 or more, or an error the corners do not explain (a
// misplaced eye, a wrong baseline); RealSizedCornersGiveThePredictedErrors below is the tight
// test. Measured over seeds 1-4: stereo_aruco 0.555 mm against 1.039 predicted, stereo_left 0.274
// against 0.298, stereo_joint 0.265 against 0.206.
TEST(StereoEndToEndTest, DefaultNoiseWithinThePredictedError) {
  double error = 0, predicted = 0;
  std::map<std::string, double> own_error, own_predicted;  // By method: sums of squares.
  constexpr int kSeeds = 4;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const StereoRun run = SimulateAndCalibrate(EndoscopeCell(), static_cast<std::uint64_t>(seed));
    ASSERT_TRUE(run.outcome.failures.empty()) << run.outcome.failures.front();
    const StereoErrors e = ErrorsOf(run);
    error += e.dots_m * e.dots_m;
    predicted += e.predicted_dots_m * e.predicted_dots_m;
    for (const std::string& method : {kLeft, kJoint}) {
      const PoseMethodErrors own = PoseMethodErrorsOf(run, method);
      own_error[method] += own.dots_m * own.dots_m;
      own_predicted[method] += own.predicted_dots_m * own.predicted_dots_m;
    }
  }
  const double ratio = std::sqrt(error / predicted);
  std::printf("RMS error at the dots over %d seeds: %.3f mm, predicted %.3f mm\n", kSeeds,
              std::sqrt(error / kSeeds) * 1e3, std::sqrt(predicted / kSeeds) * 1e3);
  EXPECT_GT(ratio, 0.25);
  EXPECT_LT(ratio, 2.0);
  // The left eye alone (stereo_left) and the joint fit (stereo_joint) on the same runs, each
  // against its own prediction (the pose's first-order covariance for the same 0.1 px,
  // calib/marker_pose_error.h, calib/stereo_pose.h), with the same bounds.
  for (const std::string& method : {kLeft, kJoint}) {
    const double own_ratio = std::sqrt(own_error[method] / own_predicted[method]);
    std::printf("%s: RMS error at the dots over %d seeds: %.3f mm, predicted %.3f mm\n",
                method.c_str(), kSeeds, std::sqrt(own_error[method] / kSeeds) * 1e3,
                std::sqrt(own_predicted[method] / kSeeds) * 1e3);
    EXPECT_GT(own_ratio, 0.25) << method;
    EXPECT_LT(own_ratio, 2.0) << method;
  }
}

// With corners of a real camera's size (noise.image_warp_px 0.14: 0.09 px per corner coordinate,
// facts.md's 0.05-0.1 px) each corner method's error at the dots against its prediction at the
// corner noise the images show (the rows' disagreement between the eyes over sqrt(2), RMS over the
// seeds: the predictions are for 0.1 px and scale with it). The stereo calibration's row error and
// the board's print scale are 0 here: neither is in the corners' predictions (the print scale
// moves a one-marker pose's depth by its share: 0.12 mm at 120 mm). Measured over seeds 1-8:
// stereo_aruco 1.16 of its prediction, stereo_left 1.38, stereo_joint 1.18 (all above 1: the
// predictions take the corners as independent, where the outline fit shares each edge between two
// corners, and the renderer's own error adds; which it is was not measured). Were the corner
// errors independent and Gaussian, each mean square over 8 seeds would be at least chi^2 with 8
// degrees of freedom over 8 times the predicted one, within [0.34, 2.0] with 98 % probability, and
// the measured corner noise (32 row differences) is itself within 12 % (1 sigma): the bounds
// [0.5, 1.6] on the RMS ratio allow both. They fail on a prediction off by 1.6 or more: a wrong
// Jacobian, eye or baseline, or a corner error that the rows do not show.
TEST(StereoEndToEndTest, RealSizedCornersGiveThePredictedErrors) {
  sim::SimulationConfig config = EndoscopeCell();
  config.noise.image_warp_px = 0.14;
  config.noise.stereo_epipolar_px = 0;
  config.noise.board_print_scale = 0;
  constexpr int kSeeds = 8;
  const std::string triangulated = scenarios::kCameraMethodStereo;
  double sigma_squares = 0;
  std::map<std::string, double> error, predicted;  // By method: sums of squares.
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const StereoRun run = SimulateAndCalibrate(config, static_cast<std::uint64_t>(seed));
    ASSERT_TRUE(run.outcome.failures.empty()) << run.outcome.failures.front();
    const StereoErrors pair = ErrorsOf(run);
    sigma_squares += std::pow(pair.corner_sigma_from_rows_px, 2);
    error[triangulated] += std::pow(pair.dots_m, 2);
    predicted[triangulated] += std::pow(pair.predicted_dots_m, 2);
    for (const std::string& method : {kLeft, kJoint}) {
      const PoseMethodErrors own = PoseMethodErrorsOf(run, method);
      error[method] += own.dots_m * own.dots_m;
      predicted[method] += own.predicted_dots_m * own.predicted_dots_m;
    }
  }
  const double sigma_px = std::sqrt(sigma_squares / kSeeds);
  std::printf("corner noise from the rows: %.3f px (the predictions' 0.1 px)\n", sigma_px);
  EXPECT_GT(sigma_px, 0.05);  // the warp makes corners of a real camera's size
  EXPECT_LT(sigma_px, 0.13);
  for (const auto& [method, squares] : error) {
    const double ratio = std::sqrt(squares / predicted[method]) / (sigma_px / 0.1);
    std::printf("%s: RMS error at the dots %.3f mm, predicted at %.3f px %.3f mm: %.2f of it\n",
                method.c_str(), std::sqrt(squares / kSeeds) * 1e3, sigma_px,
                std::sqrt(predicted[method] / kSeeds) * 1e3 * sigma_px / 0.1, ratio);
    EXPECT_GT(ratio, 0.5) << method;
    EXPECT_LT(ratio, 1.6) << method;
  }
}

// The dense method, stereo_sgbm (vision/stereo_depth.h), from the same runs: the camera's error
// at the dots and in orientation, and its depth image's plane residual against the noise model
// the alignment's thresholds assume (1 px of disparity).
struct DenseErrors {
  double dots_m = 0, plane_rms_m = 0, expected_rms_m = 0, valid_fraction = 0;
  TransformError camera;
};

DenseErrors DenseErrorsOf(const StereoRun& run) {
  const dataset::Estimate* camera = dataset::Find(run.outcome.file.camera->by_method,
                                                  std::string(scenarios::kCameraMethodStereoDense));
  if (camera == nullptr || !camera->usable)
    throw std::runtime_error("stereo_sgbm not usable: " + (camera ? camera->reason : ""));
  DenseErrors e;
  e.dots_m = DotsError(*camera->X, *run.data.truth->X_WC, run.data.board);
  e.camera = CompareTransforms(*camera->X, *run.data.truth->X_WC);
  e.plane_rms_m = Diagnostic(*camera, "depth_plane_rms_mm") * 1e-3;
  e.expected_rms_m = Diagnostic(*camera, "expected_depth_rms_mm") * 1e-3;
  e.valid_fraction = Diagnostic(*camera, "depth_valid_fraction");
  std::printf(
      "stereo_sgbm: dots %.3f mm, X_WC %.3f mm %.3f deg; depth valid %.2f, plane RMS %.3f mm "
      "(noise model %.3f mm)\n",
      e.dots_m * 1e3, e.camera.translation_m * 1e3, e.camera.rotation_rad * kDegPerRad,
      e.valid_fraction, e.plane_rms_m * 1e3, e.expected_rms_m * 1e3);
  return e;
}

// Noise-free, the dense method's floor is the matching's on a textureless board: the white's
// depth comes from SGBM's smoothness terms between the dots' and the marker's edges. Measured
// over the insertions of NoiseFreeCellIsExactToTheRenderersFloor (seed 7): 0.53-1.12 mm at the
// dots, 0.06-0.12 degrees, 94 % of the region with depth. The bounds are that floor with about
// 15 % margin; a wrong disparity offset or baseline would scale the depth by percents (mm at
// 120 mm), a wrong row or a turned eye would tilt the plane.
TEST(StereoEndToEndTest, DenseMethodNoiseFreeIsWithinTheMatchingsFloor) {
  sim::SimulationConfig config = EndoscopeCell();
  config.noise = sim::NoiseConfig::Zero();
  for (double insertion_m : {0.1, 0.103, 0.107}) {
    config.procedure.ecm_calibration_jp[2] = insertion_m;
    const DenseErrors e = DenseErrorsOf(SimulateAndCalibrate(config, 7));
    EXPECT_LT(e.dots_m, 1.3e-3) << "insertion " << insertion_m;
    EXPECT_LT(e.camera.rotation_rad, 0.14 * kRadPerDeg) << "insertion " << insertion_m;
    EXPECT_GT(e.valid_fraction, 0.9) << "insertion " << insertion_m;
  }
}

// With the default noise (2 levels of colour noise per eye), seeds 1-4: the dense matching's
// residual about the fitted plane stays below the noise model's 1 px of disparity (measured
// 2.3-2.8 mm against 2.6-3.6 mm), so the alignment's thresholds, scaled by that model, hold; and
// the camera's RMS error at the dots over the seeds is bounded. That bound is measured, not a
// prediction (the matches' errors are spatially correlated, so a plane fit's first-order error
// from independent readings would be far too small): 0.71 mm over seeds 1-4 (stereo_aruco's on
// the same runs: 1.07 mm), bounded at 1.5 mm to allow for another platform's OpenCV.
TEST(StereoEndToEndTest, DenseMethodDefaultNoiseWithinItsNoiseModel) {
  double error = 0;
  constexpr int kSeeds = 4;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const DenseErrors e =
        DenseErrorsOf(SimulateAndCalibrate(EndoscopeCell(), static_cast<std::uint64_t>(seed)));
    EXPECT_LT(e.plane_rms_m, e.expected_rms_m) << "seed " << seed;
    EXPECT_GT(e.valid_fraction, 0.25) << "seed " << seed;
    error += e.dots_m * e.dots_m;
  }
  const double rms = std::sqrt(error / kSeeds);
  std::printf("stereo_sgbm: RMS error at the dots over %d seeds: %.3f mm\n", kSeeds, rms * 1e3);
  EXPECT_LT(rms, 1.5e-3);
}

TEST(StereoEndToEndTest, DatasetIsAStereoOne) {
  sim::SimulationConfig config = EndoscopeCell();
  const StereoRun run = SimulateAndCalibrate(config, 7);
  ASSERT_TRUE(run.data.camera_right);
  EXPECT_EQ(run.data.camera_right->baseline_m, 0.0043);
  EXPECT_NEAR(run.data.camera->fx, 1035, 1e-3);  // fovy 52.641915 deg at 1024 rows
  for (const dataset::Capture& capture : run.data.captures) {
    EXPECT_FALSE(capture.right_file.empty());
    EXPECT_TRUE(capture.depth_file.empty());
  }
}

// The program: `simulate --config models/cell_endoscope.yaml`, then `calibrate`, whose camera
// method for a stereo dataset is stereo_aruco unless one is named; naming a depth method is bad
// usage (exit 2) that says why.
TEST(StereoEndToEndTest, TheProgramCalibratesAStereoDataset) {
  const fs::path folder = testing::TestTempPath("program");
  fs::remove_all(folder);
  fs::create_directories(folder);
  const std::string program = RIGIDCAL_BINARY;
  const std::string config =
      (sim::DefaultConfigPath().parent_path() / "cell_endoscope.yaml").string();
  const std::string dataset = (folder / "dataset").string();
  ASSERT_EQ(std::system((program + " simulate --config " + config + " --out " + dataset +
                         " --seed 3 > /dev/null")
                            .c_str()),
            0);
  const std::string calibration = (folder / "calibration.yaml").string();
  ASSERT_EQ(std::system((program + " calibrate " + dataset + " -o " + calibration + " -q").c_str()),
            0);
  std::stringstream text;
  text << std::ifstream(calibration).rdbuf();
  EXPECT_NE(text.str().find("method: stereo_aruco"), std::string::npos);
  // evaluate shows the stereo registrations' own predicted errors beside their measured ones, and
  // the left eye's chain its prediction through the paper's ECM registration.
  const std::string table = (folder / "evaluate.txt").string();
  ASSERT_EQ(
      std::system((program + " evaluate " + calibration + " --truth " + dataset +
                   "/truth.yaml --json " + (folder / "evaluation.json").string() + " > " + table)
                      .c_str()),
      0);
  std::stringstream rows;
  rows << std::ifstream(table).rdbuf();
  const std::string all = rows.str();
  for (const std::string method : {"camera.X_WC     stereo_aruco", "camera.X_WC     stereo_left",
                                   "hand_eye.X_KC   stereo_left", "camera.X_WC     stereo_joint",
                                   "hand_eye.X_KC   stereo_joint"}) {
    const size_t row = all.find(method);
    ASSERT_NE(row, std::string::npos) << method << "\n" << all;
    const std::string line = all.substr(row, all.find('\n', row) - row);
    EXPECT_NE(line.back(), '-') << line;
  }
  // The practitioner's ChArUco baseline on the left eye's frames of the cell's session (no theory
  // here: its rows have no prediction), usable.
  for (const std::string method :
       {"hand_eye.X_KC   tsai_charuco", "hand_eye.X_KC   refined_charuco"}) {
    const size_t row = all.find(method);
    ASSERT_NE(row, std::string::npos) << method << "\n" << all;
    const std::string line = all.substr(row, all.find('\n', row) - row);
    EXPECT_EQ(line.find("unusable"), std::string::npos) << line;
  }
  // The dVRK export relative to the camera, in the dVRK's ISI camera axes (x left, y up): each
  // PSM's base frame in the left eye (C, the calibration's camera frame: the selected X_WC),
  // turned by X_CI = diag(-1, -1, 1), exactly: X_IB = X_CI^-1 X_WC^-1 X_WB of the calibration.
  // Against the truth it is off by the calibration's own errors, mostly stereo_aruco's tilt
  // (seed 3, the default cell's image warp on: camera 0.6 degrees and 1.3 mm off): 1.1 and 1.4 mm,
  // 0.7 and 0.3 degrees, printed. The exact check fails the OpenCV axes written for the ISI ones
  // (a half turn about z) or the ISI turn applied on the wrong side.
  const std::string exported = (folder / "arms_in_camera.json").string();
  ASSERT_EQ(std::system((program + " export " + calibration +
                         " --format dvrk-2.4 --relative-to camera -o " + exported)
                            .c_str()),
            0);
  std::stringstream exported_text;
  exported_text << std::ifstream(exported).rdbuf();
  const nlohmann::json arms = nlohmann::json::parse(exported_text.str())["arms"];
  const dataset::CalibrationFile file = dataset::ReadCalibrationFile(calibration);
  const dataset::Truth truth = dataset::ReadTruth(fs::path(dataset) / "truth.yaml");
  const Eigen::Isometry3d X_WC = *file.camera->Selected()->X;
  Eigen::Isometry3d X_CI = Eigen::Isometry3d::Identity();
  X_CI.linear() = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  int psms = 0;
  for (const nlohmann::json& arm : arms) {
    const std::string name = arm["name"].get<std::string>();
    if (name.rfind("PSM", 0) != 0) continue;
    ++psms;
    EXPECT_EQ(arm["base_frame"]["reference_frame"].get<std::string>(), "camera");
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) M(r, c) = arm["base_frame"]["transform"][r][c].get<double>();
    Eigen::Isometry3d X_IB_exported;
    X_IB_exported.matrix() = M;
    const Eigen::Isometry3d X_WB = *dataset::Find(file.arms, name)->Selected()->X;
    const TransformError exact =
        CompareTransforms(X_IB_exported, X_CI.inverse() * X_WC.inverse() * X_WB);
    EXPECT_LT(exact.translation_m, 1e-9) << name;
    EXPECT_LT(exact.rotation_rad, 1e-9) << name;
    const TransformError error = CompareTransforms(
        X_IB_exported, X_CI.inverse() * truth.X_WC->inverse() * truth.X_WB.at(name));
    std::printf("%s in the camera (ISI axes): %.3f mm, %.3f degrees off the truth\n", name.c_str(),
                error.translation_m * 1e3, error.rotation_rad * kDegPerRad);
  }
  EXPECT_EQ(psms, 2);

  const std::string log = (folder / "refused.txt").string();
  const int status =
      std::system((program + " calibrate " + dataset + " -o " + (folder / "other.yaml").string() +
                   " --camera-method rigidcal 2> " + log)
                      .c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status;
  std::stringstream refused;
  refused << std::ifstream(log).rdbuf();
  EXPECT_NE(refused.str().find("needs depth images: this is a stereo dataset"), std::string::npos)
      << refused.str();
  EXPECT_FALSE(fs::exists(folder / "other.yaml"));
  fs::remove_all(folder);
}

// The ChArUco variant, noise-free (EndoscopePatchCell: the patch's 25 chessboard corners, found by
// vision/charuco_detection.h, 0.001-0.002 px apart in rows between the eyes). Measured at
// NoiseFreeCellIsExactToTheRenderersFloor's insertions 0.100, 0.103, 0.107 m (seed 7):
//   stereo_charuco  off along C's z by -0.043, -0.086, +0.380 mm, across it by 2 um at most, in
//                   orientation by 0.001 degrees: the single marker's depth floor (0.17, 0.71,
//                   0.34 mm above) with 25 saddles in place of 4 outline-fitted corners, so it is
//                   neither detector's; a disparity error of 0.01-0.12 px common to the patch,
//                   cause unknown (the rows agree to 0.002 px)
//   stereo_joint    0.002, 0.000, 0.049 mm at the dots, under 0.001 degrees
//   stereo_left     0.054, 0.116, 0.071 mm at the dots, 0.13, 0.27, 0.04 degrees (the left eye's
//                   solvePnP on corners that fit the joint pose to 0.002 px: its own floor, near
//                   face-on, where one image's tilt is weakly determined)
//   tsai            on the left eye's patch poses of the paper's 5 captures: 0.15, 0.23, 0.14 mm
// The bounds are those with about 15 % margin. A patch printed turned or mirrored (X_MT wrong),
// a corner matched to another's id, or a misplaced eye shows as millimetres.
TEST(StereoEndToEndTest, CharucoPatchNoiseFreeIsExactToTheRenderersFloor) {
  sim::SimulationConfig config = EndoscopePatchCell();
  config.noise = sim::NoiseConfig::Zero();
  for (double insertion_m : {0.1, 0.103, 0.107}) {
    config.procedure.ecm_calibration_jp[2] = insertion_m;
    const StereoRun run = SimulateAndCalibrate(config, 7);
    ASSERT_TRUE(run.outcome.failures.empty()) << run.outcome.failures.front();
    const StereoErrors e = ErrorsOf(run);
    const Eigen::Vector3d p_C = e.centre_error_C;
    EXPECT_LT(std::hypot(p_C.x(), p_C.y()), 5e-6) << "insertion " << insertion_m;
    EXPECT_LT(std::abs(p_C.z()), 0.44e-3) << "insertion " << insertion_m;
    EXPECT_LT(e.camera.rotation_rad, 0.01 * kRadPerDeg) << "insertion " << insertion_m;
    EXPECT_NEAR(e.hand_eye.translation_m, e.camera.translation_m, 1e-5);
    const PoseMethodErrors joint = PoseMethodErrorsOf(run, kJoint);
    EXPECT_LT(joint.dots_m, 0.057e-3) << "insertion " << insertion_m;
    EXPECT_LT(joint.camera.rotation_rad, 0.01 * kRadPerDeg) << "insertion " << insertion_m;
    EXPECT_NEAR(joint.hand_eye.translation_m, joint.camera.translation_m, 1e-5);
    const PoseMethodErrors left = PoseMethodErrorsOf(run, kLeft);
    EXPECT_LT(left.dots_m, 0.135e-3) << "insertion " << insertion_m;
    EXPECT_LT(left.camera.rotation_rad, 0.32 * kRadPerDeg) << "insertion " << insertion_m;
    EXPECT_NEAR(left.hand_eye.translation_m, left.camera.translation_m, 1e-5);
    // The dense method's alignment reads the single marker: refused, saying why.
    const dataset::Estimate* dense = dataset::Find(
        run.outcome.file.camera->by_method, std::string(scenarios::kCameraMethodStereoDense));
    ASSERT_NE(dense, nullptr);
    EXPECT_FALSE(dense->usable);
    EXPECT_NE(dense->reason.find("ChArUco patch"), std::string::npos) << dense->reason;
    // The AX = XB baseline takes the left eye's pose of the patch from every capture.
    const dataset::Estimate* tsai = dataset::Find(run.outcome.file.hand_eye, std::string("tsai"));
    ASSERT_NE(tsai, nullptr);
    ASSERT_TRUE(tsai->usable) << tsai->reason;
    const TransformError t = CompareTransforms(*tsai->X, *run.data.truth->X_KC);
    std::printf("tsai on the patch's left-eye poses: %.3f mm %.3f deg\n", t.translation_m * 1e3,
                t.rotation_rad * kDegPerRad);
    EXPECT_LT(t.translation_m, 0.26e-3) << "insertion " << insertion_m;
  }
}

// A camera method for the other pattern is bad usage that names the board's own method.
TEST(StereoEndToEndTest, TheCameraMethodMustReadTheBoardsPattern) {
  sim::SimulationConfig patch_config = EndoscopePatchCell();
  patch_config.noise = sim::NoiseConfig::Zero();
  for (const bool patch : {true, false}) {
    const fs::path folder = testing::TestTempPath(patch ? "pattern_patch" : "pattern_marker");
    fs::remove_all(folder);
    const sim::SimulationConfig config = patch ? patch_config : EndoscopeCell();
    dataset::WriteDataset(scenarios::SimulateDataset(config, 7, folder / "staging"),
                          folder / "dataset", folder / "staging");
    const dataset::Dataset data = dataset::ReadDataset(folder / "dataset");
    EXPECT_EQ(data.board.pattern, config.cell.board.pattern);
    EXPECT_EQ(scenarios::DefaultCameraMethod(data),
              patch ? scenarios::kCameraMethodStereoCharuco : scenarios::kCameraMethodStereo);
    scenarios::CalibrateOptions options;
    options.camera_method =
        patch ? scenarios::kCameraMethodStereo : scenarios::kCameraMethodStereoCharuco;
    try {
      scenarios::Calibrate(data, scenarios::MarkerPosesFromImages(data), options);
      ADD_FAILURE() << options.camera_method << " accepted";
    } catch (const std::invalid_argument& e) {
      const std::string why = e.what();
      EXPECT_NE(why.find(patch ? "stereo_charuco" : "needs a board with a ChArUco patch"),
                std::string::npos)
          << why;
    }
    fs::remove_all(folder);
  }
}

// The corners' errors against the predictions, as RealSizedCornersGiveThePredictedErrors (the
// same noise: the image warp's real-sized corners, no row error or print scale) on the patch.
// Measured over seeds 1-8 (corners 0.096 px from the rows): RMS error at the dots
//   stereo_charuco 0.585 mm (1.41 of its prediction), stereo_left 0.167 mm (1.62),
//   stereo_joint 0.083 mm (1.15),
// against the single marker's 1.111, 0.364 and 0.219 mm on the same seeds (above).
// Each error adds, in quadrature, its noise-free floor (CharucoPatchNoiseFreeIsExact...: RMS over
// its three views 0.225, 0.085 and 0.028 mm at the dots) to the corners' error, so the ratio to
// expect is sqrt(1 + floor^2 / predicted^2): 1.14, 1.31 and 1.07 at the predictions' 0.414, 0.103
// and 0.072 mm. The bounds on the ratio over that are RealSizedCornersGiveThePredictedErrors's
// [0.5, 1.6] (chi^2 with 8 degrees of freedom and the corner noise's own uncertainty); they fail
// on a prediction off by 1.6 or more.
TEST(StereoEndToEndTest, CharucoPatchGivesThePredictedErrors) {
  sim::SimulationConfig config = EndoscopePatchCell();
  config.noise.image_warp_px = 0.14;
  config.noise.stereo_epipolar_px = 0;
  config.noise.board_print_scale = 0;
  constexpr int kSeeds = 8;
  const std::string triangulated = scenarios::kCameraMethodStereoCharuco;
  const std::map<std::string, double> floor_m = {
      {triangulated, 0.225e-3}, {kLeft, 0.085e-3}, {kJoint, 0.028e-3}};
  double sigma_squares = 0;
  std::map<std::string, double> error, predicted;  // By method: sums of squares.
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const StereoRun run = SimulateAndCalibrate(config, static_cast<std::uint64_t>(seed));
    ASSERT_TRUE(run.outcome.failures.empty()) << run.outcome.failures.front();
    const StereoErrors pair = ErrorsOf(run);
    sigma_squares += std::pow(pair.corner_sigma_from_rows_px, 2);
    error[triangulated] += std::pow(pair.dots_m, 2);
    predicted[triangulated] += std::pow(pair.predicted_dots_m, 2);
    for (const std::string& method : {kLeft, kJoint}) {
      const PoseMethodErrors own = PoseMethodErrorsOf(run, method);
      error[method] += own.dots_m * own.dots_m;
      predicted[method] += own.predicted_dots_m * own.predicted_dots_m;
    }
  }
  const double sigma_px = std::sqrt(sigma_squares / kSeeds);
  std::printf("patch corners from the rows: %.3f px\n", sigma_px);
  EXPECT_GT(sigma_px, 0.05);
  EXPECT_LT(sigma_px, 0.13);
  for (const auto& [method, squares] : error) {
    const double predicted_rms = std::sqrt(predicted[method] / kSeeds) * sigma_px / 0.1;
    const double ratio = std::sqrt(squares / kSeeds) / predicted_rms;
    const double expected = std::sqrt(1 + std::pow(floor_m.at(method) / predicted_rms, 2));
    std::printf(
        "%s: RMS error at the dots %.3f mm, predicted at %.3f px %.3f mm: %.2f of it "
        "(%.2f expected with the floor)\n",
        method.c_str(), std::sqrt(squares / kSeeds) * 1e3, sigma_px, predicted_rms * 1e3, ratio,
        expected);
    EXPECT_GT(ratio / expected, 0.5) << method;
    EXPECT_LT(ratio / expected, 1.6) << method;
  }
  // The patch's worth at the dots, against the single marker's on the same seeds (above): each
  // method at least halves its error (measured: 1.9, 2.2 and 2.6 times).
  EXPECT_LT(std::sqrt(error[triangulated] / kSeeds), 1.111e-3 / 1.5);
  EXPECT_LT(std::sqrt(error[kLeft] / kSeeds), 0.364e-3 / 1.5);
  EXPECT_LT(std::sqrt(error[kJoint] / kSeeds), 0.219e-3 / 1.5);
}

}  // namespace
}  // namespace rigidcal
