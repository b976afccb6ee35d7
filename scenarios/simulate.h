#pragma once
// The simulated cell's jobs for the command line (`rigidcal simulate`, `rigidcal render`):
// configuration in, files out. Library code: nothing printed, errors thrown.
//
//   sim::SimulationConfig config = sim::LoadSimulationConfig(path);  // or DefaultSimulationConfig()
//   dataset::Dataset dataset = SimulateDataset(config, seed, staging_dir);
//   dataset::WriteDataset(dataset, out_dir, staging_dir);
//   RenderCalibrationView(config, seed, out_dir);

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "calib/camera_model.h"
#include "dataset/dataset.h"
#include "kinematics/dvrk_kinematics.h"
#include "sim/analytic_sensor.h"
#include "sim/config.h"

namespace rigidcal::sim {
class Simulator;
}

namespace rigidcal::scenarios {

/// Runs the touching procedure (rig/touching.h) on the simulated cell through the rig interface:
/// PSM1, PSM2 and the ECM (with its adapter) touch dots 1..n and the point above the board, the
/// PSMs park, and the camera captures at the calibration pose and at the further ECM poses. Writes
/// each capture's images into image_dir/images/ (color_NNN.png rgb8, depth_NNN.png 16-bit
/// millimetres) and returns the dataset naming them relative to image_dir, with provenance
/// (generator, version, source revision, seed, every configuration knob with its unit) and the
/// truth from the simulator's own API (arms' X_WB, X_WC at capture 0, X_KC). The same config and
/// seed give the same bytes. Throws rig::UnreachableError (arm, target, residual) when the
/// configured cell cannot be touched, EglError without OpenGL, ConfigError, MujocoError.
/// With procedure.charuco_captures > 0 the ChArUco session follows: the target laid on
/// the board, the ECM through CharucoSessionPoses, a colour frame at each
/// (image_dir/images/charuco_NNN.png, charuco_captures.csv), then the target taken away.
dataset::Dataset SimulateDataset(const sim::SimulationConfig& config, std::uint64_t seed,
                                 const std::filesystem::path& image_dir);

/// The cell's truth: every arm's X_WB, the camera's X_KC, and X_WC with the ECM at
/// `q_ecm_capture0` (the calibration pose a recording captures first).
dataset::Truth TruthOf(const sim::Simulator& simulator, const Eigen::VectorXd& q_ecm_capture0);

/// One capture of the fast mode: where the camera truly was and what the analytic sensor model
/// measured of the marker there.
struct AnalyticCapture {
  int id = 0;
  Eigen::Isometry3d X_WC_true = Eigen::Isometry3d::Identity();
  sim::AnalyticMarkerObservation marker;
};

/// One capture of the fast mode's ChArUco session: where the camera truly was and the target's
/// corners as the analytic model saw them (all of them: the pose rule keeps the target in view).
struct AnalyticCharucoCapture {
  Eigen::Isometry3d X_WC_true = Eigen::Isometry3d::Identity();
  std::vector<int> ids;         ///< Corner ids (calib/charuco_target.h), ascending.
  Eigen::Matrix2Xd corners_px;  ///< The true corners projected, plus Gaussian noise.
};

/// The fast mode's dataset: no images; each capture's marker measurements instead.
struct AnalyticDataset {
  /// As SimulateDataset's, without image files: the same touches, ECM readings, truth and
  /// predicted.* provenance keys for the same config and seed; its generator and its
  /// "camera_measurements" key say "analytic sensor model (fast mode)". Each capture's X_CM (the
  /// captures.csv marker columns) holds the depth-plane pose, the paper's measurement, when usable.
  dataset::Dataset dataset;
  std::vector<AnalyticCapture> captures;  ///< In capture order.
  /// The ChArUco session's captures, in order (charuco_captures.csv's target columns hold each one's
  /// pose from these corners).
  std::vector<AnalyticCharucoCapture> charuco;
  sim::AnalyticSensorModel model;  ///< The model that measured them.
};

/// The ECM poses of the configured cell's ChArUco session (rig/charuco_poses.h's rule, planned on
/// the nominal ECM, the designed base placement and camera mount, and the configured X_WT, from
/// procedure.CharucoReferenceJp(); the envelope rig/ros/record.yaml's moved along the shaft to
/// that pose's insertion). Throws ConfigError naming procedure.charuco_captures when the rule
/// cannot find that many.
std::vector<Eigen::VectorXd> CharucoSessionPoses(const sim::SimulationConfig& config,
                                                 const kinematics::ArmModel& nominal_ecm,
                                                 const CameraIntrinsics& intrinsics);
/// The same for the simulator's cell (its nominal ECM and intrinsics).
std::vector<Eigen::VectorXd> CharucoSessionPoses(const sim::Simulator& simulator);

/// The fast mode of SimulateDataset: the same simulator and touching procedure, but the
/// captures render nothing; the marker measurements come from the analytic sensor model
/// (sim/analytic_sensor.h, a stand-in for rendering and the vision pipeline) on the camera's true
/// pose, drawn from the seed's RandomStream::kAnalyticCamera. Writes no file; needs no OpenGL.
/// Throws rig::UnreachableError, ConfigError, MujocoError as SimulateDataset.
AnalyticDataset SimulateDatasetAnalytic(const sim::SimulationConfig& config, std::uint64_t seed);

/// Renders the calibration pose (PSMs parked, ECM at procedure.ecm_calibration_jp) into out_dir:
/// color.png (rgb8 as PNG), depth.png (16-bit millimetres, 0 = no data), camera.yaml (ROS
/// camera_calibration), truth.yaml (camera.X_WC, camera.X_KC, arms.*.X_WB); for the stereo
/// endoscope right.png and camera_right.yaml (the right eye) instead of depth.png. Creates out_dir.
void RenderCalibrationView(const sim::SimulationConfig& config, std::uint64_t seed,
                           const std::filesystem::path& out_dir);

}  // namespace rigidcal::scenarios
