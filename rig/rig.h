#pragma once
// The backend boundary: one interface for "the rig" (the dVRK's arms and the RGB-D camera), named
// after CRTK (../shared/facts.md, "dVRK software interfaces") so that a ROS backend for a real dVRK
// can implement it without the code above it changing. The simulator (sim/simulator.h) implements
// it, and a recorded dataset can replay through it. Ground truth is never reachable through this
// interface: only through a backend's own API (sim::Simulator's truth accessors).
//
// Frames (calib/frames.h): each arm reports in its own base frame B (at its RCM); the tip is E for
// a PSM and K for the ECM. SI units: metres, radians, seconds.

#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "calib/camera_model.h"

namespace rigidcal::rig {

/// A goal that the arm cannot reach within its joint limits. what() names the arm, the target and
/// the residual of the best attempt.
class UnreachableError : public std::runtime_error {
 public:
  UnreachableError(std::string arm, std::string target, double position_residual_m,
                   double orientation_residual_rad, const std::string& why);
  const std::string& arm() const { return arm_; }
  const std::string& target() const { return target_; }
  double position_residual_m() const { return position_residual_m_; }
  double orientation_residual_rad() const { return orientation_residual_rad_; }

 private:
  std::string arm_, target_;
  double position_residual_m_, orientation_residual_rad_;
};

/// CRTK `measured_js`: joint positions (radians or metres, in the arm's joint order) and the time
/// they were read.
struct JointState {
  Eigen::VectorXd position;
  double timestamp_s = 0;
};

/// CRTK `measured_cp`: the tip's pose in the arm's base frame (X_BE for a PSM, X_BkK for the ECM).
struct CartesianState {
  Eigen::Isometry3d X_BTip = Eigen::Isometry3d::Identity();
  double timestamp_s = 0;
};

/// Which parts of a Cartesian goal must be met. A PSM's insertion axis passes through its RCM, so a
/// full 6-DoF pose is often unreachable; kPositionAndApproach asks for the position and the tip's z
/// axis (its approach direction) only, kPosition for the position only.
enum class GoalConstraint { kPose, kPositionAndApproach, kPosition };

/// A goal for `move_cp`: the tip's pose in the arm's base frame and what of it must be met.
struct CartesianGoal {
  Eigen::Isometry3d X_BTip = Eigen::Isometry3d::Identity();
  GoalConstraint constraint = GoalConstraint::kPose;
};

/// One arm, as CRTK names its queries and commands.
class Arm {
 public:
  virtual ~Arm() = default;
  virtual const std::string& name() const = 0;
  virtual int dof() const = 0;
  /// Joint positions as the arm reads them.
  virtual JointState measured_js() = 0;
  /// The tip pose as the arm reports it (its own kinematics of measured_js).
  virtual CartesianState measured_cp() = 0;
  /// Moves to a joint goal and waits until there. Throws UnreachableError when the goal is outside
  /// the joint limits, std::invalid_argument when its size is not dof().
  virtual void move_jp(const Eigen::VectorXd& goal) = 0;
  /// Moves the tip to a Cartesian goal (in the arm's base frame, through the arm's own kinematics)
  /// and waits until there. Throws UnreachableError when no joint position within the limits meets
  /// the goal.
  virtual void move_cp(const CartesianGoal& goal) = 0;
};

/// One RGB-D frame in RealSense ROS conventions (facts.md, "RealSense D435"): colour as rgb8, depth
/// aligned to colour as 16-bit millimetres with 0 for no data.
struct RgbdFrame {
  CameraIntrinsics camera;              ///< Of the colour image; depth is aligned to it.
  std::vector<std::uint8_t> rgb;        ///< height x width x 3, top row first.
  std::vector<std::uint16_t> depth_mm;  ///< height x width, top row first; 0 = no data.
  /// The same depth in metres before the 16UC1 stream's millimetre rounding, where the source has
  /// it (the simulator: rounded only by its depth_quantisation_mm knob, none at 0); empty where it
  /// has not (a real camera's stream, a replayed dataset, whose files are the 16UC1 images).
  /// Consumers of in-memory frames (vision/object_finders.h) prefer it when present.
  std::vector<float> depth_m;
  /// A stereo camera's right eye (rgb8, height x width x 3, top row first), rectified with `rgb`,
  /// the left eye, which is the camera frame C; empty for an RGB-D camera. A stereo frame has no
  /// depth (depth_mm and depth_m empty).
  std::vector<std::uint8_t> right_rgb;
  double timestamp_s = 0;
};

class Camera {
 public:
  virtual ~Camera() = default;
  virtual CameraIntrinsics intrinsics() const = 0;
  /// Captures one frame now.
  virtual RgbdFrame capture() = 0;
  /// The first frame exposed at or after `stamp_s` (on the arms' clock: the stamp of the reading
  /// that completed the ECM's still window). A streaming camera picks it by the stamps alone, so
  /// that a bag of the same messages gives the same frame (scenarios/import_bag.h); a camera that
  /// captures on demand captures now, which is after.
  virtual RgbdFrame capture_after(double stamp_s) {
    static_cast<void>(stamp_s);
    return capture();
  }
};

/// The whole rig: the arms by their dVRK names ("PSM1", "PSM2", "ECM") and the camera.
class Rig {
 public:
  virtual ~Rig() = default;
  virtual std::vector<std::string> arm_names() const = 0;
  /// Throws std::invalid_argument for an arm the rig does not have.
  virtual Arm& arm(std::string_view name) = 0;
  virtual Camera& camera() = 0;
};

/// A target of the touching procedure (../shared/method.md, Step 1): dot 1..n, or the point above
/// the board (dot = 0).
struct TouchTarget {
  int dot = 0;
  bool is_above() const { return dot == 0; }
  std::string label() const { return is_above() ? "above" : "dot " + std::to_string(dot); }
};

/// Whoever places an arm's tip (a PSM's tool tip, the ECM's adapter tip) on a board target by hand:
/// a person at a real dVRK, the simulated operator in simulation. Returns when the tip is there.
class Operator {
 public:
  virtual ~Operator() = default;
  virtual void PlaceTip(Arm& arm, const TouchTarget& target) = 0;
};

}  // namespace rigidcal::rig
