#pragma once
// The configuration of `rigidcal record --backend ros` (rig/ros/record.yaml documents every key
// with its unit and default): the arms' and the camera's topics, the timeouts and tolerances of
// every wait, the still window of a touch, the motion-safety envelope, the board, the ECM adapter
// and the ECM poses of the captures. A plain struct loaded from a file (style.md), ROS-free so it
// is built and tested with or without ROS.

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calib/board.h"
#include "calib/charuco_target.h"
#include "rig/ros/safety.h"

namespace rigidcal::rig::ros_backend {

/// One arm's CRTK topics: `<prefix>/measured_cp` and so on (facts.md, "dVRK software interfaces").
struct RosArmConfig {
  std::string name;    ///< "PSM1", "PSM2" or "ECM": the dVRK's arm names, used in the dataset.
  std::string prefix;  ///< Topic prefix, e.g. "/PSM1" (a namespace such as "/dvrk/PSM1" works too).
  /// The pose topic under the prefix: "local/measured_cp" (relative to the arm's RCM whatever base
  /// frame the console has, every dVRK since 2.0) or "measured_cp" (base frame * local: only
  /// with no base frame set). facts.md, "Loading results into a dVRK".
  std::string cp_topic = "local/measured_cp";
  /// measured_cp's message type: "auto" (asked of the ROS master: geometry_msgs/PoseStamped since
  /// dVRK 2.2, TransformStamped before), "PoseStamped" or "TransformStamped".
  std::string measured_cp_type = "auto";
  /// The type move_cp is published as: "PoseStamped" or "TransformStamped".
  std::string move_cp_type = "PoseStamped";
  /// Whether `<prefix>/operating_state` (crtk_msgs/operating_state) must say ENABLED and homed
  /// before the tool commands a motion of this arm.
  bool require_operating_state = true;
};

struct RosCameraConfig {
  /// "rgbd": a RealSense (colour, depth aligned to it, camera_info); "stereo": the da Vinci's
  /// stereo endoscope (two eyes, each with the stereo calibration's camera_info; facts.md, "Stereo
  /// endoscopes"). Each type reads only its own topics below.
  std::string type = "rgbd";
  bool stereo() const { return type == "stereo"; }
  std::string color_topic = "/camera/color/image_raw";                   ///< rgb8 (bgr8 converted)
  std::string depth_topic = "/camera/aligned_depth_to_color/image_raw";  ///< 16UC1, millimetres
  std::string camera_info_topic = "/camera/color/camera_info";
  /// The stereo eyes as dvrk_video publishes them (rig name jhu_daVinci), rgb8 or bgr8.
  std::string left_topic = "/jhu_daVinci/left/image_raw";
  std::string right_topic = "/jhu_daVinci/right/image_raw";
  std::string left_camera_info_topic = "/jhu_daVinci/left/camera_info";
  std::string right_camera_info_topic = "/jhu_daVinci/right/camera_info";
  /// false: the eyes' topics are raw images, rectified here with each camera_info's K, D, R, P
  /// (vision/stereo_rectification.h); true: they are rectified already (stereo_image_proc's
  /// image_rect_color), and only P applies.
  bool rectified = false;
  /// Colour and depth stamps (the eyes' stamps) must agree within this.
  double sync_tolerance_s = 0.01;
};

/// Every wait of the backend, and what counts as fresh and as still.
struct RosTiming {
  double topic_timeout_s = 5;    ///< Longest wait for any topic's next message.
  double arm_max_age_s = 0.5;    ///< An arm reading older than this (or stamped 0) is refused.
  double camera_max_age_s = 2;   ///< Likewise a camera frame.
  double motion_timeout_s = 30;  ///< After the last step: longest wait to arrive at the goal.
  double revolute_tolerance_rad = 1e-3;  ///< Arrived when every joint is within these.
  double prismatic_tolerance_m = 2e-4;
  double command_rate_hz = 50;       ///< Motion steps per second.
  double still_window_s = 0.5;       ///< A touch is the mean of measured_cp over this window...
  int still_min_samples = 5;         ///< ...of at least this many readings...
  double still_position_m = 5e-4;    ///< ...none farther than this from their mean...
  double still_rotation_rad = 0.01;  ///< ...nor turned more than this: else the arm is moving.
};

/// The ChArUco session (the practitioner's AX = XB baseline, rig/charuco_poses.h): after the
/// touching procedure, the ECM through `captures` poses chosen by the pose rule, one colour frame
/// of the target at each. What the rule plans with is what a lab knows before the session: the
/// target's geometry, roughly where it lies and the camera mount as designed.
struct RosCharucoConfig {
  int captures = 0;      ///< 0: no session (the default); else 3 to 100 poses.
  CharucoTarget target;  ///< As printed (OpenCV 4.6 CharucoBoard's layout).
  /// Where the target lies, its frame T (calib/charuco_target.h: z into the print) in the ECM's
  /// base frame Bk (the RCM, as local/measured_cp reports it), measured roughly (a ruler: a few
  /// centimetres and degrees do; the rule keeps a margin). Needed when captures > 0.
  std::optional<Eigen::Isometry3d> X_BkT;
  /// The camera's optical frame C on the straight scope's tip frame K0 (z along the shaft), as the
  /// mount is designed; the plan uses X_KC = inverse(X_K0K(endoscope)) * X_K0C. Needed when
  /// captures > 0.
  std::optional<Eigen::Isometry3d> X_K0C;
};

struct RecordConfig {
  std::vector<RosArmConfig> arms;  ///< PSM1, PSM2, ECM by default.
  RosCameraConfig camera;
  RosTiming timing;
  std::map<std::string, ArmEnvelope> envelope;  ///< Per arm; every arm has one.
  Board board;
  /// The ECM touching adapter's tip A in the straight scope's tip frame K0 (along the shaft), its
  /// design; the dataset gets X_KA = inverse(X_K0K(endoscope)) * X_K0A.
  Eigen::Isometry3d X_K0A = Eigen::Isometry3d::Identity();
  /// The endoscope on the ECM (it sets the tip frame K the dVRK reports); absent: record asks the
  /// person, or refuses when nobody can answer (--auto, stdin not a terminal).
  std::optional<kinematics::EndoscopeType> endoscope;
  /// Whether the tool commands the ECM to the capture poses (inside the envelope) or asks the
  /// person to move it (interactive mode only; --auto always commands).
  bool command_ecm = false;
  /// Whether the tool parks the PSMs at park_jp after their touches (else it asks the person to
  /// move them out of the camera's view).
  bool command_park = false;
  std::map<std::string, Eigen::VectorXd> park_jp;
  Eigen::VectorXd ecm_calibration_jp;           ///< Capture 0.
  std::vector<Eigen::VectorXd> ecm_further_jp;  ///< Captures 1..m (AX = XB).
  RosCharucoConfig charuco;                     ///< The ChArUco session; none by default.
  /// Simulation-only operator hook of `rigidcal sim-node` (topic prefix), used by --auto.
  std::string sim_operator_prefix = "/rigidcal_sim";
};

/// The compiled defaults: the values rig/ros/record.yaml writes out (a test keeps them equal).
RecordConfig DefaultRecordConfig();

/// Reads a configuration file; every key is optional (absent keys keep DefaultRecordConfig's
/// values), unknown keys are refused. Throws dataset::InputError naming the file, line and key.
RecordConfig LoadRecordConfig(const std::filesystem::path& file);

/// Why the configuration cannot be used (an arm name not PSM1/PSM2/ECM, no ECM, an invalid
/// envelope or board, goals outside the envelope or of the wrong size, timings not positive), or
/// empty.
std::string WhyRecordConfigInvalid(const RecordConfig& config);

/// The nominal kinematic model of a dVRK arm by name (kinematics/dvrk_kinematics.h), the ECM's with
/// the given endoscope.
kinematics::ArmModel NominalModelOf(
    const std::string& arm,
    kinematics::EndoscopeType endoscope = kinematics::EndoscopeType::kStraight);

/// The camera mount as designed in the tip frame K of the configured endoscope:
/// inverse(X_K0K) * X_K0C. Throws std::invalid_argument when the endoscope or the mount is not set.
Eigen::Isometry3d CameraMountInEcmTip(const RecordConfig& config);

/// The adapter tip in the tip frame K of the configured endoscope: inverse(X_K0K) * X_K0A.
/// Throws std::invalid_argument when the endoscope is not set.
Eigen::Isometry3d AdapterInEcmTip(const RecordConfig& config);

}  // namespace rigidcal::rig::ros_backend
