#pragma once
// The simulated cell as a ROS node (`rigidcal sim-node`): publishes what a dVRK and a RealSense
// publish, on the same topics and with the same message types, and executes move commands in the
// simulator, so that the ROS backend (rig/ros/ros_rig.h) can be tested end to end and users can
// try their own ROS tools against the cell.
//
//   /<ARM>/measured_js       sensor_msgs/JointState        the simulator's (noisy) joint readings
//   /<ARM>/local/measured_cp geometry_msgs/PoseStamped     their nominal forward kinematics, relative
//                                                          to the RCM (as the dVRK >= 2.2;
//                                                          TransformStamped on request)
//   /<ARM>/measured_cp       the same type                 the true base in the board frame * local, as
//                                                          a console with base frames set reports
//   /<ARM>/operating_state   crtk_msgs/operating_state     ENABLED, homed
//   /<ARM>/move_jp, move_cp  subscribed, executed (a goal outside the joint limits is refused
//                            and logged, as the dVRK does)
//   /camera/color/image_raw, /camera/aligned_depth_to_color/image_raw, /camera/color/camera_info
//                            rgb8, 16UC1 mm, camera_info; rendered at the camera rate, one stamp
//                            (a cell with the RGB-D camera)
//   /jhu_daVinci/left/image_raw, right/image_raw, left/camera_info, right/camera_info
//                            a cell with the stereo endoscope (camera.model stereo_endoscope), as
//                            dvrk_video publishes it (prefix SimNodeOptions::stereo_prefix): the
//                            rendered rectified pair, rgb8, its camera_info K = P, no distortion,
//                            R = I, the right's P[0][3] = Tx = -fx B; one stamp
//   /rigidcal_sim/place_tip, place_tip_done   SIMULATION ONLY: the simulated operator's hands
//                            (sim::SimulatedOperator) put a tip on a true target on request.
//   /rigidcal_sim/place_charuco, place_charuco_done   SIMULATION ONLY: the person's hands laying
//                            the ChArUco target at the cell's X_WT ("lay") or taking it away
//                            ("remove"), for the session of `rigidcal record`.
// Every message is stamped with the ROS time at which its state was read or rendered.

#include <Eigen/Core>
#include <atomic>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

#include "sim/simulator.h"

namespace rigidcal::scenarios {

struct SimNodeOptions {
  double arm_rate_hz = 100;  ///< measured_js / measured_cp / operating_state.
  double camera_rate_hz =
      2;  ///< Rendered frames per second (each render takes ~0.1 s on llvmpipe).
  std::string cp_type = "PoseStamped";  ///< measured_cp as PoseStamped or TransformStamped.
  std::string operator_prefix = "/rigidcal_sim";
  /// The stereo endoscope's topics' prefix: dvrk_video's rig name.
  std::string stereo_prefix = "/jhu_daVinci";
  /// Stops the node after this many seconds of running (0: until interrupted); for tests.
  double stop_after_s = 0;
  /// Called once, when a move_jp first brings the ECM to the cell's calibration pose
  /// (procedure.ecm_calibration_jp, the goal exactly: a stepped command ends on it), with the
  /// ECM's true joints there. Under backlash or servo error they are off the goal by the path the
  /// ECM took; the camera pose of capture 0 is the camera at these joints.
  std::function<void(const Eigen::VectorXd& q_ecm_true)> on_ecm_at_calibration_pose;
};

/// Runs the node until `stop` is set (or stop_after_s). ros::init must have been called. Logs to
/// `log`. Throws TopicTimeout-like std::runtime_error when there is no master.
void RunSimNode(sim::Simulator& simulator, const SimNodeOptions& options,
                const std::atomic<bool>& stop, std::ostream& log);

}  // namespace rigidcal::scenarios
