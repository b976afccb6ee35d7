#pragma once
// The ROS 1 hardware backend: a dVRK's arms through their CRTK topics and a RealSense through its
// ROS driver's topics, behind the rig interface (rig/rig.h), so that the touching procedure that
// the simulator validates runs unchanged on a real robot (rig/ros/README.md has the design).
//
// Arms (`<prefix>/...`, facts.md "dVRK software interfaces"):
//   measured_js      sensor_msgs/JointState                    subscribed
//   local/measured_cp geometry_msgs/PoseStamped or TransformStamped (asked of the master); the
//                    topic is the arm's cp_topic, relative to the RCM by default (measured_cp, the
//                    console's base frame * local, on request)
//   operating_state  crtk_msgs/operating_state                 subscribed; motion only when
//                                                              ENABLED and homed
//   move_jp          sensor_msgs/JointState                    published, in envelope-checked,
//                                                              speed-limited steps
//   move_cp          geometry_msgs/PoseStamped or TransformStamped, likewise
//   hold             std_msgs/Empty                            published with a move_jp to the
//                                                              current position on interrupt
// Camera: colour (rgb8/bgr8), depth aligned to colour (16UC1 mm), camera_info; a frame is a
// colour and a depth image stamped within the sync tolerance, both newer than the request.
//
// Every wait has a timeout whose message names the topic; readings with a zero stamp (CRTK's
// "invalid") or older than the configured age are refused, never used. Public API is ROS-free:
// the ROS types stay in ros_rig.cc.

#include <atomic>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "calib/stereo_marker.h"
#include "rig/rig.h"
#include "rig/ros/record_config.h"

namespace rigidcal::rig::ros_backend {

/// A wait that ran out: what() names the topic, how long it waited and what it saw instead.
class TopicTimeout : public std::runtime_error {
 public:
  TopicTimeout(std::string topic, const std::string& message)
      : std::runtime_error(message), topic_(std::move(topic)) {}
  const std::string& topic() const { return topic_; }

 private:
  std::string topic_;
};

/// The arm moved during a still window (by more than the configured spread).
class ArmMovingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The arm is not ENABLED and homed (operating_state), so no motion is commanded.
class ArmNotReady : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Ctrl-C: the motion in progress was stopped and the arms told to hold.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RosRigOptions {
  /// Arms whose move_jp / move_cp the tool commands; the others' motions are asked of the person
  /// (`ask_person`), then their stillness checked. Every command is checked against the envelope
  /// first, commanded or not.
  std::map<std::string, bool> commanded;
  /// --dry-run: print every motion the tool would command to `log`, command none.
  bool dry_run = false;
  /// Asks the person to do something and returns when they confirm (interactive mode); throws to
  /// abort. Needed when an arm is not commanded.
  std::function<void(const std::string& request)> ask_person;
  /// Set by the SIGINT handler; polled during every wait and between motion steps.
  const std::atomic<bool>* interrupt = nullptr;
  std::ostream* log = nullptr;  ///< Motions and waits are reported here (stdout by default).
};

/// The dVRK and the RealSense over ROS 1. ros::init must have been called. The constructor
/// subscribes and advertises every topic and waits (within topic_timeout_s) until each arm's
/// measured_cp is advertised, to learn its type; it throws TopicTimeout naming the topic.
class RosRig : public Rig {
 public:
  RosRig(const RecordConfig& config, RosRigOptions options);
  ~RosRig() override;
  std::vector<std::string> arm_names() const override;
  Arm& arm(std::string_view name) override;
  Camera& camera() override;

  /// Interrupt handling: every arm publishes move_jp to its current position and hold (never in
  /// dry-run). Safe to call more than once.
  void HoldAll();

  /// A stereo endoscope's rectified pair (its camera_info's, waited for; the frames' `camera` is
  /// its left eye); nullopt for an RGB-D camera. Throws TopicTimeout naming the camera_info topic
  /// that did not come, std::runtime_error for camera_info that is not a rectified pair's.
  std::optional<RectifiedStereo> StereoPair() const;

  /// What the backend resolved, for provenance: each arm topic with its message type.
  std::vector<std::pair<std::string, std::string>> TopicsInUse() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The simulation-only operator hook of `rigidcal sim-node`: asks the node to place the arm's tip
/// on the true target, as sim::SimulatedOperator does in process (std_msgs/String "ARM TARGET" on
/// `<prefix>/place_tip`, answered on `<prefix>/place_tip_done`), then waits for the arm to be
/// still. Never for a real robot: there a person places the tip (InteractiveOperator).
class SimHookOperator : public Operator {
 public:
  SimHookOperator(const RecordConfig& config, const std::atomic<bool>* interrupt);
  ~SimHookOperator() override;
  void PlaceTip(Arm& arm, const TouchTarget& target) override;
  /// The ChArUco session's target: asks the node to lay it where the simulated cell has it (true)
  /// or to take it away (false): "lay" / "remove" on `<prefix>/place_charuco`, answered on
  /// `<prefix>/place_charuco_done`. Throws TopicTimeout naming the topic.
  void PlaceCharucoTarget(bool laid);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A person at the robot: says which arm and which target to touch, waits for them to confirm
/// (`ask_person`), then checks that the tip is still over the still window; if it moved, says so
/// and asks again.
class InteractiveOperator : public Operator {
 public:
  InteractiveOperator(std::function<void(const std::string&)> ask_person, std::ostream& log)
      : ask_person_(std::move(ask_person)), log_(log) {}
  void PlaceTip(Arm& arm, const TouchTarget& target) override;

 private:
  std::function<void(const std::string&)> ask_person_;
  std::ostream& log_;
};

}  // namespace rigidcal::rig::ros_backend
