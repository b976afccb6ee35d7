#pragma once
// The simulated dVRK cell as a rig backend (rig/rig.h): a thin adapter over the true cell
// (true_cell.h: the arms as they truly are, MuJoCo's model; drawn once from a configuration and a
// seed) and its state (cell_state.h: MuJoCo's data, the clock, the reading-noise streams). A move
// sets the true joints and waits; the arms report the nominal forward kinematics of noisy joint
// readings (facts.md, "dVRK accuracy"); the camera renders the D435 (the depth pass from the view
// the unit's colour-to-depth extrinsic error gives), applies the unit's systematic errors
// (camera_error.h) and then its noise (rgbd_noise.h). Its intrinsics() are camera.yaml's, the
// nominal camera, whatever the true one.
//
// The cable-driven arms (facts.md, "dVRK accuracy": hysteresis and backlash differ between an arm
// moved by hand and one servoed, and so do not cancel between calibration and use):
//   clutched move  (SimulatedOperator's touches, MoveByHand) the hand drives the joints exactly
//                  where the operator puts them; each motor, and the encoder on it, follows through
//                  a play operator of half-width lag = hysteresis_touch_mm / 0.1 m (revolute, rad)
//                  or hysteresis_touch_mm (insertion, m): it ends up to `lag` short of its joint,
//                  against the direction that joint moved in.
//   servoed move   (move_jp, move_cp: the benchmarks' reaches, the ECM's poses) the controller
//                  puts the motors exactly on the goal; each joint follows through a play operator
//                  of hysteresis_reach_mm's lag, so it stops up to `lag` short of the goal; then
//                  its three outer joints (yaw, pitch, insertion) land off by a Gaussian draw of
//                  servo_repeatability_mm / 0.1 m (rad) or servo_repeatability_mm (m), 1 sigma,
//                  one draw per move from RandomStream::kServoRepeatability: about that much per
//                  axis at a PSM's tip 0.1 m from its RCM. Neither shows in the readings: the
//                  encoders are on the goal.
// The directions are those of each joint's actual motion, move by move. The readings are the
// motors' positions plus the per-reading encoder noise.
//
// Ground truth is reachable only through cell(), state() and the shorthands below, never through
// rig::Rig.

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "kinematics/dvrk_kinematics.h"
#include "rig/rig.h"
#include "sim/arm_error.h"
#include "sim/cell_state.h"
#include "sim/config.h"
#include "sim/egl_context.h"
#include "sim/renderer.h"
#include "sim/true_cell.h"

namespace rigidcal::sim {

class Simulator : public rig::Rig {
 public:
  /// Draws the true cell (TrueCell) and starts its state (CellState). The OpenGL context is created
  /// at the first capture (or taken from `context`), so kinematic use needs no renderer. Throws
  /// ConfigError for an inconsistent configuration, MujocoError when MuJoCo refuses the model.
  Simulator(const SimulationConfig& config, std::uint64_t seed,
            std::shared_ptr<EglContext> context = nullptr);
  ~Simulator() override;

  // rig::Rig
  std::vector<std::string> arm_names() const override { return cell_.arm_names(); }
  rig::Arm& arm(std::string_view name) override;
  rig::Camera& camera() override;

  /// The true cell and its state: the truth and the simulator's own controls.
  const TrueCell& cell() const { return cell_; }
  CellState& state() { return state_; }
  const CellState& state() const { return state_; }

  // Shorthands for cell() and state().
  const SimulationConfig& config() const { return cell_.config(); }
  std::uint64_t seed() const { return cell_.seed(); }
  const kinematics::ArmModel& nominal_arm(const std::string& arm) const {
    return cell_.nominal_arm(arm);
  }
  const TrueArm& true_arm(const std::string& arm) const { return cell_.true_arm(arm); }
  Eigen::Isometry3d true_X_WB(const std::string& arm) const { return cell_.true_X_WB(arm); }
  Eigen::Isometry3d true_X_KA() const { return cell_.true_X_KA(); }
  Eigen::Isometry3d true_X_KC() const { return cell_.true_X_KC(); }
  Eigen::Isometry3d true_X_WT() const { return cell_.true_X_WT(); }
  Eigen::Isometry3d TrueCameraPoseAt(const Eigen::VectorXd& q_ecm) const {
    return cell_.TrueCameraPoseAt(q_ecm);
  }
  CameraIntrinsics intrinsics() const { return cell_.intrinsics(); }
  const mjModel& model() const { return cell_.model(); }
  const std::string& mjcf() const { return cell_.mjcf(); }
  Eigen::VectorXd true_joints(const std::string& arm) const { return state_.true_joints(arm); }
  Eigen::Isometry3d true_X_WTip(const std::string& arm) const { return state_.true_X_WTip(arm); }
  Eigen::Isometry3d true_X_WC() const { return state_.true_X_WC(); }
  /// The harness placing an arm: the joints at q, the motors on them (no backlash), no noise.
  /// Throws rig::UnreachableError outside the limits.
  void SetTrueJoints(const std::string& arm, const Eigen::VectorXd& q) {
    state_.SetTrueJoints(arm, q);
  }
  /// An operator's hands with the clutch pressed: the joints at q exactly, the motors dragged
  /// behind them by the clutched backlash (NoiseConfig::hysteresis_touch_mm), so that the
  /// encoders read them short of q against the direction each joint moved in. Throws
  /// rig::UnreachableError outside the limits.
  void MoveByHand(const std::string& arm, const Eigen::VectorXd& q);
  /// Fresh reading noise for the same true cell, as run `run` of the seed (CellState): a second
  /// simulator of the same seed (a benchmark after the dataset) asks for run 1 to draw noise that
  /// is independent of the first one's.
  void SeedReadingNoise(std::uint32_t run) { state_.SeedReadingNoise(run); }
  void PlaceRing(int location) { state_.PlaceRing(location); }
  void PlaceCharucoTarget(bool visible) { state_.PlaceCharucoTarget(visible); }
  const mjData& data() const { return state_.data(); }
  double time_s() const { return state_.time_s(); }

  /// The ECM's true joints at each capture of this simulator's camera, in order (the truth of
  /// where the camera was: a servoed ECM stops off its goal by the backlash and repeatability).
  const std::vector<Eigen::VectorXd>& true_ecm_joints_at_captures() const {
    return true_ecm_joints_at_captures_;
  }

  /// The D435's frame of the current state without noise (exact colour and linear depth, metres).
  RenderedFrame RenderExact();
  /// The EGL context in use (creating it if needed), e.g. to share with another renderer.
  std::shared_ptr<EglContext> gl_context();

 private:
  class SimArm;
  class SimCamera;
  Renderer& renderer();

  TrueCell cell_;
  CellState state_;  // of cell_: declared after it
  std::map<std::string, std::unique_ptr<SimArm>> arms_;
  std::unique_ptr<SimCamera> camera_;
  std::shared_ptr<EglContext> context_;
  std::unique_ptr<Renderer> renderer_;
  std::vector<Eigen::VectorXd> true_ecm_joints_at_captures_;
};

/// The simulated operator of the touching procedure: aims at the true targets (the printed board's
/// dots in W, TrueCell::true_board; the point above) with the true arm, off by the configured
/// placement error in the board's plane and, for a dot, by the person's bias (touch_bias_mm past
/// the dot along the in-plane direction from where the tip was to the dot), and moves the arm
/// there by hand (Simulator::MoveByHand). What gets recorded is what the arm then reports. Throws
/// rig::UnreachableError when the true arm cannot reach a target.
class SimulatedOperator : public rig::Operator {
 public:
  explicit SimulatedOperator(Simulator& simulator);
  void PlaceTip(rig::Arm& arm, const rig::TouchTarget& target) override;

 private:
  Simulator& simulator_;
  std::mt19937_64 rng_;
};

}  // namespace rigidcal::sim
