#pragma once
// Motion safety for the hardware backend: a real surgical robot is at the other end. Every motion
// the tool commands is planned here first, and refused before anything is published when any part
// of it leaves the configured envelope:
//   - every joint inside the arm model's limits (kinematics/dvrk_kinematics.h, facts.md) and the
//     configured, narrower joint box;
//   - the tip (nominal forward kinematics of the interpolated joints) inside a box in the arm's
//     base frame B (at the RCM, as the nominal kinematics give it: a base frame set in the dVRK
//     configuration does not move it), set around the board from the setup joints' placement;
//   - speeds: the motion is cut into steps, one per command period, so that no joint moves faster
//     than its limit (rad/s, m/s) and the tip no faster than the Cartesian limit (m/s).
// ROS-free (Eigen and the kinematics only), so it is built and tested with or without ROS.
//
// Units SI: radians and metres for joints (in the arm's joint order), metres and seconds.

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinematics/dvrk_kinematics.h"

namespace rigidcal::rig::ros_backend {

/// A commanded motion that leaves the envelope, or that cannot be planned. what() names the arm,
/// the goal and the violated limit.
class MotionRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The envelope of one arm.
struct ArmEnvelope {
  Eigen::VectorXd joint_lower, joint_upper;  ///< Within the model's limits (intersected with them).
  Eigen::Vector3d p_BTip_min =
      Eigen::Vector3d::Constant(-0.3);  ///< The tip's box in B (RCM), metres.
  Eigen::Vector3d p_BTip_max = Eigen::Vector3d::Constant(0.3);
  double max_revolute_speed_rad_s = 0.2;
  double max_prismatic_speed_m_s = 0.02;
  double max_tip_speed_m_s = 0.02;
};

/// The envelope with the model's own joint limits and the defaults above.
ArmEnvelope DefaultEnvelope(const kinematics::ArmModel& model);

/// Why `envelope` is unusable for `model` (sizes, lower above upper, a box that is empty, speeds
/// not positive), or empty.
std::string WhyEnvelopeInvalid(const kinematics::ArmModel& model, const ArmEnvelope& envelope);

/// A planned joint motion: the steps to command, one per `step_period_s`, the last equal to the
/// goal.
struct JointMotionPlan {
  std::string arm;
  Eigen::VectorXd q_start, q_goal;
  std::vector<Eigen::VectorXd> steps;
  double step_period_s = 0;
  double duration_s() const { return step_period_s * static_cast<double>(steps.size()); }
  /// One line for --dry-run and logs: arm, start, goal (degrees and mm), steps, duration.
  std::string Describe() const;
};

/// Why the joint position q is outside the envelope (which joint or which tip coordinate, by how
/// much), or empty.
std::string WhyOutside(const kinematics::ArmModel& model, const ArmEnvelope& envelope,
                       const Eigen::VectorXd& q);

/// Plans a straight joint-space motion from q_start to q_goal, in steps of step_period_s at or
/// below the envelope's speeds, checking the goal and every step (and points between steps,
/// every 1 mm of tip travel at most) against the envelope. Throws MotionRefused naming the arm,
/// the goal and the limit; std::invalid_argument for sizes that do not match the model or a
/// step period that is not positive. The goal must be inside. The start may be outside (a person
/// left the arm there): a motion may bring the arm back in, never further out, so a point of the
/// path may be outside only where no joint and no tip coordinate is further beyond its limit than
/// at the start.
JointMotionPlan PlanJointMotion(const kinematics::ArmModel& model, const ArmEnvelope& envelope,
                                const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                                double step_period_s);

/// The spread of a window of tip readings, for "is the arm still".
struct StillWindow {
  int samples = 0;
  double max_position_spread_m = 0;    ///< Largest distance of a reading from the mean position.
  double max_rotation_spread_rad = 0;  ///< Largest angle of a reading from the mean rotation.
  Eigen::Isometry3d X_BTip_mean = Eigen::Isometry3d::Identity();
};

/// The mean pose of readings (positions averaged; rotations by the normalised mean of quaternions
/// put in one hemisphere, exact to first order for the small spread of a still arm) and their
/// spread. Throws std::invalid_argument for no readings.
StillWindow SummariseStillWindow(const std::vector<Eigen::Isometry3d>& X_BTip_readings);

/// Whether joint positions `q` have arrived at `goal`: the sizes agree with the model's joints and
/// every joint is within its tolerance (revolute in rad, prismatic in m). One rule for `record`'s
/// arrival (rig/ros/ros_rig.cc) and a bag's import of it (scenarios/import_bag.cc).
bool AtJointGoal(const kinematics::ArmModel& model, const Eigen::VectorXd& q,
                 const Eigen::VectorXd& goal, double revolute_tolerance_rad,
                 double prismatic_tolerance_m);

}  // namespace rigidcal::rig::ros_backend
