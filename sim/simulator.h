#pragma once
// The simulated dVRK cell, a rig backend (rig/rig.h). From a configuration and a seed it draws the
// true cell (arms' DH perturbation, base placements off their design by the setup-joint jitter, the
// adapter's manufacturing error), generates the MJCF from the arms' URDF (mjcf.h) and simulates the
// true robot with MuJoCo, kinematically: a move sets the joints and waits; the arms report the
// nominal forward kinematics of noisy joint readings (facts.md, "dVRK accuracy"); the camera
// renders the D435 and applies its noise (rgbd_noise.h).
//
// Ground truth is reachable only through this class's own accessors, never through rig::Rig.
//
// Determinism: every random quantity comes from its own std::mt19937_64 stream, seeded by
// (seed, stream) through std::seed_seq, so the same seed gives the same cell and the same data
// (with the same standard library and the same OpenGL renderer), and one stream's use never shifts
// another.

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
#include "sim/config.h"
#include "sim/egl_context.h"
#include "sim/mujoco_support.h"
#include "sim/renderer.h"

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
};

/// A generator for one stream of a seed.
std::mt19937_64 MakeRandom(std::uint64_t seed, RandomStream stream, std::uint32_t index = 0);

class Simulator : public rig::Rig {
 public:
  /// Builds the true cell. The OpenGL context is created at the first capture (or taken from
  /// `context`), so kinematic use needs no renderer. Throws ConfigError for an inconsistent
  /// configuration, MujocoError when MuJoCo refuses the model.
  Simulator(const SimulationConfig& config, std::uint64_t seed,
            std::shared_ptr<EglContext> context = nullptr);
  ~Simulator() override;

  // rig::Rig
  std::vector<std::string> arm_names() const override;
  rig::Arm& arm(std::string_view name) override;
  rig::Camera& camera() override;

  // Ground truth and the simulator's own controls.
  const SimulationConfig& config() const { return config_; }
  std::uint64_t seed() const { return seed_; }
  const kinematics::ArmModel& nominal_arm(const std::string& arm) const;
  const TrueArm& true_arm(const std::string& arm) const;
  Eigen::Isometry3d true_X_WB(const std::string& arm) const;
  /// The true adapter tip on the ECM tip (design X_KA plus its manufacturing error).
  Eigen::Isometry3d true_X_KA() const { return X_KA_true_; }
  /// The camera on the ECM tip (the mount's design).
  Eigen::Isometry3d true_X_KC() const { return config_.cell.X_KC; }
  /// The arm's true joint positions (MuJoCo's qpos; the encoders' coordinates).
  Eigen::VectorXd true_joints(const std::string& arm) const;
  /// Where the tip frame truly is, in W, from MuJoCo's model of the true arm.
  Eigen::Isometry3d true_X_WTip(const std::string& arm) const;
  /// Where the camera's optical frame truly is, in W, from MuJoCo's camera.
  Eigen::Isometry3d true_X_WC() const;
  /// The camera's true pose were the ECM's joints at `q_ecm` (true kinematics, X_KC).
  Eigen::Isometry3d TrueCameraPoseAt(const Eigen::VectorXd& q_ecm) const;
  /// Puts an arm's joints at q exactly (an operator's hands; no command, no noise). Throws
  /// rig::UnreachableError outside the limits.
  void SetTrueJoints(const std::string& arm, const Eigen::VectorXd& q);
  /// Restarts the per-reading noise streams (joint readings, depth, colour) as run `run` of the
  /// seed: the same true cell, fresh noise. Run 0 is what the constructor starts with, so a second
  /// simulator of the same seed (a benchmark after the dataset) asks for run 1 to draw noise that
  /// is independent of the first one's.
  void SeedReadingNoise(std::uint32_t run);
  /// Puts the ring at location 1..9 of the cell (0 hides it under the table).
  void PlaceRing(int location);
  /// Lays the ChArUco target on the board at the configured X_WT (true), or hides it under the
  /// table (false; the default).
  void PlaceCharucoTarget(bool visible);
  /// Where the ChArUco target's frame T truly is in W while placed (the configured X_WT).
  Eigen::Isometry3d true_X_WT() const { return config_.cell.X_WT; }
  /// The D435's frame without noise (exact colour and linear depth, metres).
  RenderedFrame RenderExact();
  CameraIntrinsics intrinsics() const;
  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }
  const std::string& mjcf() const { return mjcf_; }
  double time_s() const { return time_s_; }
  /// The EGL context in use (creating it if needed), e.g. to share with another renderer.
  std::shared_ptr<EglContext> gl_context();

 private:
  class SimArm;
  class SimCamera;
  friend class SimArm;
  friend class SimCamera;
  void Forward();
  Renderer& renderer();

  SimulationConfig config_;
  std::uint64_t seed_;
  std::map<std::string, kinematics::ArmModel> nominal_;
  std::map<std::string, TrueArm> true_;
  std::map<std::string, Eigen::Isometry3d> X_WB_true_;
  Eigen::Isometry3d X_KA_true_ = Eigen::Isometry3d::Identity();
  std::string mjcf_;
  ModelPtr model_;
  DataPtr data_;
  std::map<std::string, std::vector<int>> qpos_address_;
  std::map<std::string, int> tip_site_;
  int camera_id_ = -1, ring_mocap_ = -1, charuco_mocap_ = -1;
  std::map<std::string, std::unique_ptr<SimArm>> arms_;
  std::unique_ptr<SimCamera> camera_;
  std::shared_ptr<EglContext> context_;
  std::unique_ptr<Renderer> renderer_;
  std::mt19937_64 joint_rng_, depth_rng_, color_rng_;
  double time_s_ = 0;
};

/// The simulated operator of the touching procedure: aims at the true targets (the board's dots in
/// W, the point above) with the true arm, off by the configured placement error in the board's
/// plane, and moves the arm there by hand (Simulator::SetTrueJoints). What gets recorded is what
/// the arm then reports. Throws rig::UnreachableError when the true arm cannot reach a target.
class SimulatedOperator : public rig::Operator {
 public:
  explicit SimulatedOperator(Simulator& simulator);
  void PlaceTip(rig::Arm& arm, const rig::TouchTarget& target) override;

 private:
  Simulator& simulator_;
  std::mt19937_64 rng_;
};

}  // namespace rigidcal::sim
