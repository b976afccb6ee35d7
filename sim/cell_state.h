#pragma once
// The state of a true cell (true_cell.h): MuJoCo's mjData of its model (the arms' joints, where the
// ring and the ChArUco target lie), the simulated clock, and the streams the readings' noise is
// drawn from (the joint encoders, the camera's depth and colour). Many states can share one cell.

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <random>
#include <string>

#include "sim/mujoco_support.h"
#include "sim/true_cell.h"

namespace rigidcal::sim {

class CellState {
 public:
  /// The cell at rest as the procedure starts: the PSMs parked and the ECM at the calibration pose
  /// where the configuration plans them, the ring and the target where the model puts them, the
  /// clock at 0, the reading noise as run 0 of the seed. `cell` must outlive the state.
  explicit CellState(const TrueCell& cell);

  const TrueCell& cell() const { return cell_; }
  const mjData& data() const { return *data_; }
  /// The same for MuJoCo's functions that take a non-const mjData without changing the state
  /// (mjv_updateScene, through Renderer::Render).
  mjData& data_for_rendering() { return *data_; }

  /// The arm's true joint positions (MuJoCo's qpos; the encoders' coordinates).
  Eigen::VectorXd true_joints(const std::string& arm) const;
  /// Where the arm's motors (and their encoders) are, in the joints' coordinates: the true joints
  /// plus the backlash that the last moves left between them (sim/simulator.h). The joint readings
  /// are these plus the per-reading noise.
  Eigen::VectorXd motor_joints(const std::string& arm) const;
  /// Puts an arm's joints at q exactly, with its motors on them (no backlash: the harness placing
  /// the arm). Throws rig::UnreachableError outside the limits.
  void SetTrueJoints(const std::string& arm, const Eigen::VectorXd& q);
  /// Puts an arm's joints at q_true exactly and its motors at q_motor (a move with backlash);
  /// `servo_error` is the part of q_true that a servoed move's repeatability added (empty: none),
  /// which the next move's backlash does not carry. Throws rig::UnreachableError when q_true is
  /// outside the limits.
  void SetJoints(const std::string& arm, const Eigen::VectorXd& q_true,
                 const Eigen::VectorXd& q_motor, const Eigen::VectorXd& servo_error = {});
  /// The true joints less the last servoed move's repeatability error: where the backlash alone
  /// left the joints.
  Eigen::VectorXd joints_without_servo_error(const std::string& arm) const;
  /// Where the tip frame truly is, in W, from MuJoCo's model of the true arm.
  Eigen::Isometry3d true_X_WTip(const std::string& arm) const;
  /// Where the camera's optical frame truly is, in W, from MuJoCo's camera.
  Eigen::Isometry3d true_X_WC() const;
  /// Puts the ring at location 1..N of the cell (0 hides it under the table).
  void PlaceRing(int location);
  /// Lays the ChArUco target on the board at the configured X_WT (true), or hides it (false).
  void PlaceCharucoTarget(bool visible);

  double time_s() const { return time_s_; }
  void AdvanceTime(double duration_s) { time_s_ += duration_s; }

  /// Restarts the reading-noise streams as run `run` of the seed: the same true cell, fresh noise.
  /// Run 0 is what the constructor starts with.
  void SeedReadingNoise(std::uint32_t run);
  std::mt19937_64& joint_rng() { return joint_rng_; }
  std::mt19937_64& depth_rng() { return depth_rng_; }
  std::mt19937_64& color_rng() { return color_rng_; }
  /// The depth drift's (sim/camera_error.h): one draw per capture.
  std::mt19937_64& drift_rng() { return drift_rng_; }
  /// Where servoed moves truly leave the tip (RandomStream::kServoRepeatability).
  std::mt19937_64& servo_rng() { return servo_rng_; }

 private:
  void Forward();

  const TrueCell& cell_;
  DataPtr data_;
  double time_s_ = 0;
  std::mt19937_64 joint_rng_, depth_rng_, color_rng_, drift_rng_, servo_rng_;
  std::map<std::string, Eigen::VectorXd> motor_;        ///< Arms whose motors are off their joints.
  std::map<std::string, Eigen::VectorXd> servo_error_;  ///< Arms a servo left off, joint space.
};

}  // namespace rigidcal::sim
