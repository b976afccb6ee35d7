#include "scenarios/ros/sim_node.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/String.h>

#include <chrono>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "calib/frames.h"
#include "rig/ros/conversions.h"
#include "rig/ros/crtk_operating_state.h"

namespace rigidcal::scenarios {

using namespace rig::ros_backend;  // the backend's conversions and operating states

namespace {

struct ArmTopics {
  ros::Publisher measured_js, measured_cp, local_measured_cp, operating_state;
  ros::Subscriber move_jp, move_cp_pose;
};

}  // namespace

void RunSimNode(sim::Simulator& simulator, const SimNodeOptions& options,
                const std::atomic<bool>& stop, std::ostream& log) {
  if (!ros::master::check()) {
    throw std::runtime_error("no ROS master at " + ros::master::getURI() +
                             " (set ROS_MASTER_URI; is roscore running?)");
  }
  if (options.cp_type != "PoseStamped" && options.cp_type != "TransformStamped") {
    throw std::invalid_argument("sim-node: measured_cp type '" + options.cp_type +
                                "': PoseStamped or TransformStamped");
  }
  ros::NodeHandle node;
  sim::SimulatedOperator hands(simulator);
  std::map<std::string, ArmTopics> arms;
  // A command is executed in the simulator at once (its kinematic model has no dynamics): the
  // stepped, speed-limited commands of the backend make the motion.
  int executed = 0, refused = 0;
  bool at_calibration_pose = false;  // on_ecm_at_calibration_pose was called
  auto execute = [&](const std::string& arm, auto&& move, const std::string& what) {
    try {
      move();
      ++executed;
      return true;
    } catch (const std::exception& e) {
      ++refused;
      log << "sim-node: " << arm << " " << what << " refused: " << e.what() << std::endl;
      return false;
    }
  };
  for (std::string_view name_view : kArmNames) {
    const std::string name(name_view);
    ArmTopics& topics = arms[name];
    topics.measured_js = node.advertise<sensor_msgs::JointState>("/" + name + "/measured_js", 10);
    if (options.cp_type == "PoseStamped") {
      topics.measured_cp =
          node.advertise<geometry_msgs::PoseStamped>("/" + name + "/measured_cp", 10);
      topics.local_measured_cp =
          node.advertise<geometry_msgs::PoseStamped>("/" + name + "/local/measured_cp", 10);
    } else {
      topics.measured_cp =
          node.advertise<geometry_msgs::TransformStamped>("/" + name + "/measured_cp", 10);
      topics.local_measured_cp =
          node.advertise<geometry_msgs::TransformStamped>("/" + name + "/local/measured_cp", 10);
    }
    topics.operating_state = node.advertise<crtk_msgs::operating_state>(
        "/" + name + "/operating_state", 1, /*latch=*/true);
    topics.move_jp = node.subscribe<sensor_msgs::JointState>(
        "/" + name + "/move_jp", 100, [&, name](const sensor_msgs::JointState::ConstPtr& msg) {
          const Eigen::VectorXd goal = JointPositionsFromMsg(*msg);
          const bool moved = execute(
              name, [&] { simulator.arm(name).move_jp(goal); }, "move_jp");
          const Eigen::VectorXd& q_calibration = simulator.config().procedure.ecm_calibration_jp;
          if (moved && name == kEcm && !at_calibration_pose && options.on_ecm_at_calibration_pose &&
              goal.size() == q_calibration.size() && goal == q_calibration) {
            at_calibration_pose = true;
            options.on_ecm_at_calibration_pose(simulator.true_joints(name));
          }
        });
    topics.move_cp_pose = node.subscribe<geometry_msgs::PoseStamped>(
        "/" + name + "/move_cp", 100, [&, name](const geometry_msgs::PoseStamped::ConstPtr& msg) {
          execute(
              name,
              [&] {
                simulator.arm(name).move_cp(
                    {TransformFromPoseMsg(msg->pose), rig::GoalConstraint::kPose});
              },
              "move_cp");
        });
    crtk_msgs::operating_state state;
    state.header.stamp = ros::Time::now();
    state.state = "ENABLED";
    state.is_homed = true;
    topics.operating_state.publish(state);
  }
  // SIMULATION ONLY: the operator's hands. Request "ARM TARGET ID" (TARGET: 1..n or "above"),
  // answer "ID ok" or "ID error: why" once the tip is there.
  ros::Publisher place_done =
      node.advertise<std_msgs::String>(options.operator_prefix + "/place_tip_done", 10);
  ros::Subscriber place_tip = node.subscribe<std_msgs::String>(
      options.operator_prefix + "/place_tip", 10, [&](const std_msgs::String::ConstPtr& msg) {
        std::istringstream words(msg->data);
        std::string arm, target, id;
        words >> arm >> target >> id;
        std_msgs::String reply;
        try {
          if (!IsKnownArm(arm) || id.empty())
            throw std::invalid_argument("malformed request '" + msg->data + "'");
          const rig::TouchTarget touch{target == "above" ? 0 : std::stoi(target)};
          hands.PlaceTip(simulator.arm(arm), touch);
          reply.data = id + " ok";
        } catch (const std::exception& e) {
          reply.data = id + " error: " + e.what();
          log << "sim-node: place_tip " << msg->data << ": " << e.what() << std::endl;
        }
        place_done.publish(reply);
      });
  // SIMULATION ONLY: the person laying the ChArUco target (the practitioner's AX = XB baseline)
  // where the cell has it (cell.charuco's X_WT), or taking it away. Request "lay ID" or
  // "remove ID", answer "ID ok" or "ID error: why".
  ros::Publisher charuco_done =
      node.advertise<std_msgs::String>(options.operator_prefix + "/place_charuco_done", 10);
  ros::Subscriber place_charuco = node.subscribe<std_msgs::String>(
      options.operator_prefix + "/place_charuco", 10, [&](const std_msgs::String::ConstPtr& msg) {
        std::istringstream words(msg->data);
        std::string action, id;
        words >> action >> id;
        std_msgs::String reply;
        if ((action == "lay" || action == "remove") && !id.empty()) {
          simulator.PlaceCharucoTarget(action == "lay");
          reply.data = id + " ok";
          log << "sim-node: ChArUco target " << (action == "lay" ? "laid" : "taken away")
              << std::endl;
        } else {
          reply.data = id + " error: malformed request '" + msg->data + "' (lay ID or remove ID)";
          log << "sim-node: place_charuco " << msg->data << ": malformed" << std::endl;
        }
        charuco_done.publish(reply);
      });
  // The RGB-D camera's colour, depth and camera_info; the stereo endoscope's two eyes and their
  // camera_info, as dvrk_video publishes them (the pair rendered rectified: K = P, no distortion,
  // R = I, the right's Tx = -fx B).
  const bool stereo = simulator.config().camera.stereo();
  const std::string& eyes = options.stereo_prefix;
  ros::Publisher first = node.advertise<sensor_msgs::Image>(
      stereo ? eyes + "/left/image_raw" : "/camera/color/image_raw", 2);
  ros::Publisher second = node.advertise<sensor_msgs::Image>(
      stereo ? eyes + "/right/image_raw" : "/camera/aligned_depth_to_color/image_raw", 2);
  ros::Publisher info = node.advertise<sensor_msgs::CameraInfo>(
      stereo ? eyes + "/left/camera_info" : "/camera/color/camera_info", 2);
  ros::Publisher right_info;
  sensor_msgs::CameraInfo camera_info = CameraInfoFromIntrinsics(simulator.intrinsics());
  sensor_msgs::CameraInfo right_camera_info;
  if (stereo) {
    RectifiedStereo pair;
    pair.left = simulator.intrinsics();
    pair.right_cx_px = pair.left.cx;  // the same pinhole (sim/stereo_camera.h)
    pair.baseline_m = simulator.config().camera.baseline_m;
    camera_info = CameraInfoOfRectifiedEye(pair, false);
    right_camera_info = CameraInfoOfRectifiedEye(pair, true);
    right_info = node.advertise<sensor_msgs::CameraInfo>(eyes + "/right/camera_info", 2);
  }

  log << "sim-node: publishing the simulated cell (seed " << simulator.seed() << ") on "
      << ros::master::getURI() << std::endl;
  const auto started = std::chrono::steady_clock::now();
  const auto arm_period = std::chrono::duration<double>(1.0 / options.arm_rate_hz);
  const auto camera_period = std::chrono::duration<double>(1.0 / options.camera_rate_hz);
  auto next_arm = started, next_camera = started;
  while (!stop.load() && ros::ok()) {
    if (options.stop_after_s > 0 && std::chrono::steady_clock::now() - started >
                                        std::chrono::duration<double>(options.stop_after_s)) {
      break;
    }
    ros::spinOnce();
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_arm) {
      next_arm += std::chrono::duration_cast<std::chrono::steady_clock::duration>(arm_period);
      if (next_arm < now) next_arm = now;
      for (auto& [name, topics] : arms) {
        rig::Arm& arm = simulator.arm(name);
        const ros::Time stamp = ros::Time::now();
        const rig::JointState js = arm.measured_js();
        topics.measured_js.publish(JointStateMsg(js.position, stamp));
        // The dVRK reports the nominal kinematics of the same reading: local/measured_cp relative
        // to the RCM, measured_cp = base frame * local. The base frame is the true X_WB, as a
        // console whose base frames an earlier registration set: a recording must read local/.
        const Eigen::Isometry3d X_BTip =
            kinematics::ForwardKinematics(simulator.nominal_arm(name), js.position);
        const Eigen::Isometry3d X_WTip = simulator.true_X_WB(name) * X_BTip;
        const auto publish = [&](ros::Publisher& publisher, const Eigen::Isometry3d& X,
                                 const char* frame_id) {
          if (options.cp_type == "PoseStamped") {
            geometry_msgs::PoseStamped cp;
            cp.header.stamp = stamp;
            cp.header.frame_id = frame_id;
            cp.pose = PoseMsgFromTransform(X);
            publisher.publish(cp);
          } else {
            geometry_msgs::TransformStamped cp;
            cp.header.stamp = stamp;
            cp.header.frame_id = frame_id;
            cp.transform = TransformMsgFromTransform(X);
            publisher.publish(cp);
          }
        };
        publish(topics.local_measured_cp, X_BTip, "");
        publish(topics.measured_cp, X_WTip, "board");
      }
    }
    if (now >= next_camera) {
      next_camera += std::chrono::duration_cast<std::chrono::steady_clock::duration>(camera_period);
      if (next_camera < now) next_camera = now;
      // Stamped when the scene was read: the arms cannot move during the render (one thread).
      const ros::Time stamp = ros::Time::now();
      const rig::RgbdFrame frame = simulator.camera().capture();
      const int width = frame.camera.width, height = frame.camera.height;
      sensor_msgs::Image first_msg = ImageMsgFromRgb8(frame.rgb, width, height);
      sensor_msgs::Image second_msg = stereo ? ImageMsgFromRgb8(frame.right_rgb, width, height)
                                             : ImageMsgFromDepthMm(frame.depth_mm, width, height);
      sensor_msgs::CameraInfo info_msg = camera_info;
      first_msg.header.stamp = second_msg.header.stamp = info_msg.header.stamp = stamp;
      first_msg.header.frame_id = info_msg.header.frame_id =
          stereo ? "camera_left_optical_frame" : "camera_color_optical_frame";
      second_msg.header.frame_id =
          stereo ? "camera_right_optical_frame" : "camera_color_optical_frame";
      info.publish(info_msg);
      if (stereo) {
        sensor_msgs::CameraInfo right_msg = right_camera_info;
        right_msg.header.stamp = stamp;
        right_msg.header.frame_id = second_msg.header.frame_id;
        right_info.publish(right_msg);
      }
      second.publish(second_msg);
      first.publish(first_msg);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  log << "sim-node: stopped after executing " << executed << " move commands (" << refused
      << " refused)" << std::endl;
}

}  // namespace rigidcal::scenarios
