#pragma once
// The true cell, drawn once from a configuration and a seed and never changed after: what MuJoCo's
// mjModel is to its mjData (the cell's state, cell_state.h). The arms' DH perturbation, the bases
// off their design by the setup-joint jitter, the adapter's manufacturing error, the MJCF made of
// them and MuJoCo's model of it, and where in that model each arm's joints, tip, the camera, the
// ring and the ChArUco target are.
//
// Ground truth is reachable only through this class (and CellState), never through rig::Rig.
//
// Determinism: every random quantity comes from its own std::mt19937_64 stream, seeded by
// (seed, stream, index) through std::seed_seq (MakeRandom), so the same seed gives the same cell,
// and one stream's use never shifts another.

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "calib/camera_model.h"
#include "kinematics/dvrk_kinematics.h"
#include "sim/arm_error.h"
#include "sim/camera_error.h"
#include "sim/config.h"
#include "sim/mujoco_support.h"

namespace rigidcal::sim {

/// The random streams of a simulation.
enum class RandomStream : std::uint32_t {
  kKinematicError = 1,
  kBasePlacement,
  kAdapter,
  kJointReading,
  kTouchPlacement,
  kDepth,
  kColor,
  /// The fast mode's camera measurements (sim/analytic_sensor.h), instead of kDepth and kColor.
  kAnalyticCamera,
  /// Where each servoed move truly leaves the tip (NoiseConfig::servo_repeatability_mm).
  kServoRepeatability,
  /// The camera unit's systematic errors (sim/camera_error.h), drawn once per cell; and the depth
  /// drift, drawn per capture (index: the run, as kDepth's). Numbered apart from the streams
  /// above so that streams added there do not renumber these.
  kCameraUnit = 20,
  kDepthDrift = 21,
};

/// A generator for one stream of a seed.
std::mt19937_64 MakeRandom(std::uint64_t seed, RandomStream stream, std::uint32_t index = 0);

class TrueCell {
 public:
  /// Draws the true cell and builds MuJoCo's model of it. Throws ConfigError for an inconsistent
  /// configuration, MujocoError when MuJoCo refuses the model.
  TrueCell(const SimulationConfig& config, std::uint64_t seed);

  const SimulationConfig& config() const { return config_; }
  std::uint64_t seed() const { return seed_; }
  /// "PSM1", "PSM2", "ECM".
  std::vector<std::string> arm_names() const;
  /// What the arm's controller believes: the dVRK's nominal kinematics. Throws
  /// std::invalid_argument for an arm the cell lacks.
  const kinematics::ArmModel& nominal_arm(const std::string& arm) const;
  const TrueArm& true_arm(const std::string& arm) const;
  Eigen::Isometry3d true_X_WB(const std::string& arm) const;
  /// The true adapter tip on the ECM tip (design X_KA plus its manufacturing error).
  Eigen::Isometry3d true_X_KA() const { return X_KA_true_; }
  /// The board as printed: the configured (nominal) board, which the calibration is given, with
  /// its dot radius and marker side scaled by (1 + board_print_scale). The dots and the marker
  /// of the model, the operator's targets and the fast mode's marker are this board's.
  const Board& true_board() const { return true_board_; }
  /// The camera on the ECM tip (the mount's design).
  Eigen::Isometry3d true_X_KC() const { return config_.cell.X_KC; }
  /// Where the ChArUco target's frame T truly is in W while placed (the configured X_WT).
  Eigen::Isometry3d true_X_WT() const { return config_.cell.X_WT; }
  /// The camera's true pose were the ECM's joints at `q_ecm` (true kinematics, X_KC).
  Eigen::Isometry3d TrueCameraPoseAt(const Eigen::VectorXd& q_ecm) const;
  /// camera.yaml's intrinsics: the nominal pinhole MuJoCo renders.
  CameraIntrinsics intrinsics() const;
  /// The camera unit's systematic errors (sim/camera_error.h): the true intrinsics, the
  /// colour-to-depth extrinsic's error, the depth ripple.
  const CameraUnitError& camera_error() const { return camera_error_; }

  const mjModel& model() const { return *model_; }
  const std::string& mjcf() const { return mjcf_; }
  /// Addresses in model(): an arm's joints in qpos (in its DH order), its tip site, the camera, the
  /// ring's and the ChArUco target's mocap bodies.
  const std::vector<int>& qpos_address(const std::string& arm) const;
  int tip_site(const std::string& arm) const;
  int camera_id() const { return camera_id_; }
  /// The stereo endoscope's right eye (camera.model stereo_endoscope; camera_id() is its left,
  /// C); -1 for the RGB-D camera.
  int right_camera_id() const { return right_camera_id_; }
  int ring_mocap() const { return ring_mocap_; }
  int charuco_mocap() const { return charuco_mocap_; }

 private:
  SimulationConfig config_;
  std::uint64_t seed_;
  std::map<std::string, kinematics::ArmModel> nominal_;
  std::map<std::string, TrueArm> true_;
  std::map<std::string, Eigen::Isometry3d> X_WB_true_;
  Eigen::Isometry3d X_KA_true_ = Eigen::Isometry3d::Identity();
  Board true_board_;
  std::string mjcf_;
  ModelPtr model_;
  std::map<std::string, std::vector<int>> qpos_address_;
  std::map<std::string, int> tip_site_;
  int camera_id_ = -1, right_camera_id_ = -1, ring_mocap_ = -1, charuco_mocap_ = -1;
  CameraUnitError camera_error_;
};

}  // namespace rigidcal::sim
