#include "rig/ros/ros_rig.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "calib/frames.h"
#include "calib/units.h"
#include "kinematics/inverse_kinematics.h"
#include "rig/ros/conversions.h"
#include "rig/ros/crtk_operating_state.h"

namespace rigidcal::rig::ros_backend {
namespace {

using SteadyClock = std::chrono::steady_clock;

std::string Seconds(double s) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << s << " s";
  return out.str();
}

void ThrowIfInterrupted(const std::atomic<bool>* interrupt) {
  if (interrupt && interrupt->load()) throw Interrupted("interrupted (Ctrl-C)");
}

// Waits under `lock` until pred() holds; false when timeout_s passes first. Throws Interrupted
// when the interrupt flag is set meanwhile.
template <class Predicate>
bool WaitFor(std::unique_lock<std::mutex>& lock, std::condition_variable& cv, double timeout_s,
             const std::atomic<bool>* interrupt, Predicate pred) {
  const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
  while (!pred()) {
    ThrowIfInterrupted(interrupt);
    if (SteadyClock::now() >= deadline) return false;
    cv.wait_for(lock, std::chrono::milliseconds(20));
  }
  return true;
}

// Waits until a publisher has a subscriber, so that the first message is not lost.
void WaitForSubscriber(const ros::Publisher& publisher, double timeout_s,
                       const std::atomic<bool>* interrupt) {
  const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
  while (publisher.getNumSubscribers() == 0) {
    ThrowIfInterrupted(interrupt);
    if (SteadyClock::now() >= deadline) {
      throw TopicTimeout(publisher.getTopic(),
                         "timeout: nothing subscribes to " + publisher.getTopic() + " after " +
                             Seconds(timeout_s) + " (is the dVRK console / sim-node running?)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// The type of `topic` as the master knows it, waiting until the topic is advertised.
std::string TopicType(const std::string& topic, double timeout_s,
                      const std::atomic<bool>* interrupt) {
  const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    ros::master::V_TopicInfo topics;
    if (ros::master::getTopics(topics)) {
      for (const ros::master::TopicInfo& info : topics) {
        if (info.name == topic) return info.datatype;
      }
    }
    ThrowIfInterrupted(interrupt);
    if (SteadyClock::now() >= deadline) {
      throw TopicTimeout(topic, "timeout: " + topic + " is not advertised after " +
                                    Seconds(timeout_s) + " (ROS master " + ros::master::getURI() +
                                    ")");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

std::string JoinTopic(const std::string& prefix, const std::string& name) {
  return (!prefix.empty() && prefix.back() == '/') ? prefix + name : prefix + "/" + name;
}

struct CpSample {
  Eigen::Isometry3d X_BTip;
  ros::Time stamp;
};

struct JsSample {
  Eigen::VectorXd q;
  ros::Time stamp;
};

}  // namespace

// --- the arm ------------------------------------------------------------------------------------

class RosArm : public Arm {
 public:
  RosArm(const RosArmConfig& arm, const RecordConfig& config, const RosRigOptions& options,
         ros::NodeHandle& node)
      : arm_(arm),
        timing_(config.timing),
        envelope_(config.envelope.at(arm.name)),
        model_(NominalModelOf(arm.name,
                              config.endoscope.value_or(kinematics::EndoscopeType::kStraight))),
        options_(options),
        log_(options.log ? *options.log : std::cout) {
    const auto commanded = options.commanded.find(arm.name);
    commanded_ = commanded != options.commanded.end() && commanded->second;
    js_topic_ = JoinTopic(arm.prefix, "measured_js");
    cp_topic_ = JoinTopic(arm.prefix, arm.cp_topic);
    state_topic_ = JoinTopic(arm.prefix, "operating_state");
    js_sub_ = node.subscribe(js_topic_, 100, &RosArm::OnJointState, this);
    cp_type_ = arm.measured_cp_type == "auto"
                   ? TopicType(cp_topic_, timing_.topic_timeout_s, options.interrupt)
                   : "geometry_msgs/" + arm.measured_cp_type;
    if (cp_type_ == "geometry_msgs/PoseStamped") {
      cp_sub_ = node.subscribe(cp_topic_, 100, &RosArm::OnPoseStamped, this);
    } else if (cp_type_ == "geometry_msgs/TransformStamped") {
      cp_sub_ = node.subscribe(cp_topic_, 100, &RosArm::OnTransformStamped, this);
    } else {
      throw std::runtime_error(cp_topic_ + " is of type " + cp_type_ +
                               "; expected geometry_msgs/PoseStamped or TransformStamped");
    }
    if (arm.require_operating_state) {
      state_sub_ = node.subscribe(state_topic_, 10, &RosArm::OnOperatingState, this);
    }
    if (!options.dry_run) {
      move_jp_pub_ = node.advertise<sensor_msgs::JointState>(JoinTopic(arm.prefix, "move_jp"), 10);
      if (arm.move_cp_type == "TransformStamped") {
        move_cp_pub_ =
            node.advertise<geometry_msgs::TransformStamped>(JoinTopic(arm.prefix, "move_cp"), 10);
      } else {
        move_cp_pub_ =
            node.advertise<geometry_msgs::PoseStamped>(JoinTopic(arm.prefix, "move_cp"), 10);
      }
      hold_pub_ = node.advertise<std_msgs::Empty>(JoinTopic(arm.prefix, "hold"), 1);
    }
  }

  const std::string& name() const override { return arm_.name; }
  int dof() const override { return model_.dof(); }

  JointState measured_js() override {
    std::unique_lock lock(mutex_);
    const bool fresh = WaitFor(lock, cv_, timing_.topic_timeout_s, options_.interrupt,
                               [&] { return js_ && IsFresh(js_->stamp, timing_.arm_max_age_s); });
    if (!fresh)
      throw TopicTimeout(
          js_topic_,
          "timeout: " + WhyNoFreshReading(js_topic_, js_ ? &js_->stamp : nullptr, js_zero_stamps_));
    if (js_->q.size() != model_.dof()) {
      throw std::runtime_error(js_topic_ + " reports " + std::to_string(js_->q.size()) +
                               " joint positions; " + arm_.name + " has " +
                               std::to_string(model_.dof()));
    }
    return {js_->q, js_->stamp.toSec()};
  }

  /// The mean of measured_cp over a still window: at least still_window_s and still_min_samples
  /// readings, stamped after the reading that showed a commanded arm at its goal (move_jp,
  /// move_cp) or, for an arm moved by hand, after now; throws ArmMovingError when the readings
  /// spread more than the configured still tolerances. The window's readings are chosen by their
  /// stamps alone, up to the first that completes it, however late this thread wakes: a bag of the
  /// same messages gives the same window (scenarios/import_bag.h).
  CartesianState measured_cp() override {
    std::unique_lock lock(mutex_);
    const ros::Time start = arrived_stamp_.value_or(ros::Time::now());
    arrived_stamp_.reset();
    const ros::Time end = start + ros::Duration(timing_.still_window_s);
    std::vector<Eigen::Isometry3d> readings;
    ros::Time last = start;
    // Whether the readings so far complete the window; fills `readings` when they do.
    auto window_complete = [&] {
      readings.clear();
      for (const CpSample& s : cp_) {
        if (s.stamp <= start) continue;
        readings.push_back(s.X_BTip);
        last = s.stamp;
        if (s.stamp >= end && static_cast<int>(readings.size()) >= timing_.still_min_samples)
          return true;
      }
      return false;
    };
    if (!WaitFor(lock, cv_, timing_.still_window_s + timing_.topic_timeout_s, options_.interrupt,
                 window_complete)) {
      throw TopicTimeout(cp_topic_,
                         "timeout: no " + std::to_string(timing_.still_min_samples) +
                             " readings over the " + Seconds(timing_.still_window_s) +
                             " still window on " + cp_topic_ + " within " +
                             Seconds(timing_.still_window_s + timing_.topic_timeout_s) + " (" +
                             WhyNoFreshReading(cp_topic_, cp_.empty() ? nullptr : &cp_.back().stamp,
                                               cp_zero_stamps_) +
                             ")");
    }
    // The window is at least still_window_s and at least still_min_samples readings: when the
    // publisher stalls (a loaded machine), it lasts until enough readings came.
    if (static_cast<int>(readings.size()) < timing_.still_min_samples) {
      throw TopicTimeout(cp_topic_, cp_topic_ + ": only " + std::to_string(readings.size()) +
                                        " readings in the still window");
    }
    lock.unlock();
    const StillWindow window = SummariseStillWindow(readings);
    if (window.max_position_spread_m > timing_.still_position_m ||
        window.max_rotation_spread_rad > timing_.still_rotation_rad) {
      std::ostringstream why;
      why << std::fixed << std::setprecision(2) << arm_.name << " moved during the "
          << timing_.still_window_s << " s still window: its tip strayed "
          << window.max_position_spread_m * 1e3 << " mm and "
          << window.max_rotation_spread_rad * kDegPerRad << " deg from its mean (at most "
          << timing_.still_position_m * 1e3 << " mm, " << timing_.still_rotation_rad * kDegPerRad
          << " deg)";
      throw ArmMovingError(why.str());
    }
    return {window.X_BTip_mean, last.toSec()};
  }

  void move_jp(const Eigen::VectorXd& goal) override {
    if (goal.size() != dof()) {
      throw std::invalid_argument("move_jp(" + arm_.name + "): goal has " +
                                  std::to_string(goal.size()) + " joints, the arm " +
                                  std::to_string(dof()));
    }
    const Eigen::VectorXd q_start = measured_js().position;
    // The envelope first: nothing is published for a motion that leaves it.
    const JointMotionPlan plan =
        PlanJointMotion(model_, envelope_, q_start, goal, 1.0 / timing_.command_rate_hz);
    if (!commanded_) {
      AskPersonToMove(plan);
      return;
    }
    if (options_.dry_run) {
      log_ << "dry run, not commanded: " << plan.Describe() << std::endl;
      return;
    }
    RequireReady();
    WaitForSubscriber(move_jp_pub_, timing_.topic_timeout_s, options_.interrupt);
    log_ << "commanding " << plan.Describe() << std::endl;
    try {
      ros::WallRate rate(timing_.command_rate_hz);
      ros::Time last_command = ros::Time::now();
      for (const Eigen::VectorXd& step : plan.steps) {
        ThrowIfInterrupted(options_.interrupt);
        last_command = ros::Time::now();
        move_jp_pub_.publish(JointStateMsg(step, last_command));
        rate.sleep();
      }
      WaitArrived(goal, last_command);
    } catch (const Interrupted&) {
      Hold();
      throw Interrupted(arm_.name + ": interrupted (Ctrl-C) during " + plan.Describe() +
                        "; told the arm to hold where it is");
    }
  }

  void move_cp(const CartesianGoal& goal) override {
    const Eigen::VectorXd q_start = measured_js().position;
    kinematics::IkOptions ik;
    ik.task = goal.constraint == GoalConstraint::kPose ? kinematics::IkTask::kPose
              : goal.constraint == GoalConstraint::kPosition
                  ? kinematics::IkTask::kPosition
                  : kinematics::IkTask::kPositionAndApproach;
    const kinematics::IkResult result = kinematics::SolveIk(model_, goal.X_BTip, q_start, ik);
    if (!result.converged) {
      throw UnreachableError(arm_.name, "move_cp goal", result.position_residual_m,
                             result.orientation_residual_rad, result.why);
    }
    // The joint path to the nominal IK solution is what the envelope is checked on; the Cartesian
    // steps below follow the straight tip path, itself checked against the tip box.
    const JointMotionPlan plan =
        PlanJointMotion(model_, envelope_, q_start, result.q, 1.0 / timing_.command_rate_hz);
    const Eigen::Isometry3d X_start = kinematics::ForwardKinematics(model_, q_start);
    const Eigen::Isometry3d X_goal = kinematics::ForwardKinematics(model_, result.q);
    if (!commanded_) {
      AskPersonToMove(plan);
      return;
    }
    const size_t steps = plan.steps.size();
    const Eigen::Quaterniond q0(X_start.rotation()), q1(X_goal.rotation());
    std::vector<Eigen::Isometry3d> poses;
    for (size_t s = 1; s <= steps; ++s) {
      const double t = static_cast<double>(s) / static_cast<double>(steps);
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = q0.slerp(t, q1).toRotationMatrix();
      X.translation() = (1 - t) * X_start.translation() + t * X_goal.translation();
      for (int k = 0; k < 3; ++k) {
        if (X.translation()[k] < envelope_.p_BTip_min[k] ||
            X.translation()[k] > envelope_.p_BTip_max[k]) {
          throw MotionRefused("refused: " + arm_.name +
                              " move_cp: the straight tip path leaves the envelope's box");
        }
      }
      poses.push_back(X);
    }
    if (options_.dry_run) {
      log_ << "dry run, not commanded: " << arm_.name << " move_cp along " << steps
           << " steps over " << Seconds(plan.duration_s()) << " (" << plan.Describe() << ")"
           << std::endl;
      return;
    }
    RequireReady();
    WaitForSubscriber(move_cp_pub_, timing_.topic_timeout_s, options_.interrupt);
    log_ << "commanding " << arm_.name << " move_cp in " << steps << " steps" << std::endl;
    try {
      ros::WallRate rate(timing_.command_rate_hz);
      ros::Time last_command = ros::Time::now();
      for (const Eigen::Isometry3d& X : poses) {
        ThrowIfInterrupted(options_.interrupt);
        last_command = ros::Time::now();
        if (arm_.move_cp_type == "TransformStamped") {
          geometry_msgs::TransformStamped msg;
          msg.header.stamp = last_command;
          msg.transform = TransformMsgFromTransform(X);
          move_cp_pub_.publish(msg);
        } else {
          geometry_msgs::PoseStamped msg;
          msg.header.stamp = last_command;
          msg.pose = PoseMsgFromTransform(X);
          move_cp_pub_.publish(msg);
        }
        rate.sleep();
      }
      WaitArrived(result.q, last_command);
    } catch (const Interrupted&) {
      Hold();
      throw Interrupted(arm_.name + ": interrupted (Ctrl-C) during move_cp; told the arm to hold");
    }
  }

  void Hold() {
    if (options_.dry_run || !commanded_) return;
    std::optional<Eigen::VectorXd> q;
    {
      std::lock_guard lock(mutex_);
      if (js_ && js_->q.size() == model_.dof()) q = js_->q;
    }
    // Where the arm is, inside its limits: an encoder at an end stop reads a hair beyond it, and
    // the controller would refuse a goal there.
    if (q)
      move_jp_pub_.publish(JointStateMsg(kinematics::ClampToLimits(model_, *q), ros::Time::now()));
    hold_pub_.publish(std_msgs::Empty());
  }

  std::vector<std::pair<std::string, std::string>> Topics() const {
    std::vector<std::pair<std::string, std::string>> topics = {
        {js_topic_, "sensor_msgs/JointState"}, {cp_topic_, cp_type_}};
    if (arm_.require_operating_state)
      topics.emplace_back(state_topic_, "crtk_msgs/operating_state");
    if (!options_.dry_run) {
      topics.emplace_back(move_jp_pub_.getTopic(), "sensor_msgs/JointState");
      topics.emplace_back(move_cp_pub_.getTopic(), "geometry_msgs/" + arm_.move_cp_type);
    }
    return topics;
  }

 private:
  bool IsFresh(const ros::Time& stamp, double max_age_s) const {
    return !stamp.isZero() && (ros::Time::now() - stamp).toSec() <= max_age_s;
  }

  std::string WhyNoFreshReading(const std::string& topic, const ros::Time* last,
                                int zero_stamps) const {
    std::ostringstream why;
    why << "no fresh reading on " << topic << " within " << Seconds(timing_.topic_timeout_s);
    if (!last) {
      why << ": none received";
    } else {
      why << ": the last one is " << Seconds((ros::Time::now() - *last).toSec()) << " old (at most "
          << Seconds(timing_.arm_max_age_s) << ")";
    }
    if (zero_stamps > 0)
      why << "; " << zero_stamps << " readings stamped 0 (CRTK's invalid) were refused";
    return why.str();
  }

  void AskPersonToMove(const JointMotionPlan& plan) {
    if (!options_.ask_person) {
      throw std::logic_error(arm_.name + ": not commanded and nobody to ask to move it");
    }
    std::ostringstream request;
    request << std::fixed << std::setprecision(1) << arm_.name
            << ": move the arm by hand to about joints [";
    for (int i = 0; i < plan.q_goal.size(); ++i) {
      const bool revolute =
          model_.joints[static_cast<size_t>(i)].type == kinematics::JointType::kRevolute;
      request << (i ? ", " : "") << plan.q_goal[i] * (revolute ? kDegPerRad : kMmPerM)
              << (revolute ? " deg" : " mm");
    }
    request
        << "] (out of the camera's view for a PSM; a pose turned about a new axis for the ECM), "
           "keep it there and press Enter ";
    options_.ask_person(request.str());
  }

  void RequireReady() {
    if (!arm_.require_operating_state) return;
    std::unique_lock lock(mutex_);
    if (!WaitFor(lock, cv_, timing_.topic_timeout_s, options_.interrupt,
                 [&] { return state_.has_value(); })) {
      throw TopicTimeout(state_topic_,
                         "timeout: no message on " + state_topic_ + " within " +
                             Seconds(timing_.topic_timeout_s) +
                             " (nothing is commanded to an arm whose state is unknown)");
    }
    if (state_->state != "ENABLED" || !state_->is_homed) {
      throw ArmNotReady(arm_.name + " is " + state_->state +
                        (state_->is_homed ? "" : " and not homed") + " (" + state_topic_ +
                        "): enable and home it in the dVRK console; "
                        "nothing was commanded");
    }
  }

  /// Waits for the first measured_js reading at `goal` (every joint within the tolerances) stamped
  /// one command period or more after the last command's stamp, and keeps its stamp, where the
  /// next still window starts (measured_cp). By the stamps alone, however late this thread wakes,
  /// as a bag of the same messages counts the arrival (scenarios/import_bag.h).
  void WaitArrived(const Eigen::VectorXd& goal, const ros::Time& last_command) {
    std::unique_lock lock(mutex_);
    const ros::Time after = last_command + ros::Duration(1.0 / timing_.command_rate_hz);
    const ros::Time waiting_since = ros::Time::now();
    arrived_stamp_.reset();
    bool silent = false;  // measured_js stopped: no point waiting out the motion timeout
    auto at_goal = [&](const JsSample& s) {
      return AtJointGoal(model_, s.q, goal, timing_.revolute_tolerance_rad,
                         timing_.prismatic_tolerance_m);
    };
    auto arrived = [&] {
      const ros::Time heard = js_ ? std::max(js_->stamp, waiting_since) : waiting_since;
      if ((ros::Time::now() - heard).toSec() > timing_.topic_timeout_s) return silent = true;
      for (const JsSample& s : js_history_) {
        if (s.stamp >= after && at_goal(s)) {
          arrived_stamp_ = s.stamp;
          return true;
        }
      }
      return false;
    };
    const bool done = WaitFor(lock, cv_, timing_.motion_timeout_s, options_.interrupt, arrived);
    if (silent) {
      throw TopicTimeout(
          js_topic_,
          "timeout: " + arm_.name + " stopped reporting while moving to its goal: " +
              WhyNoFreshReading(js_topic_, js_ ? &js_->stamp : nullptr, js_zero_stamps_));
    }
    if (!done) {
      std::ostringstream why;
      why << "timeout: " << arm_.name << " did not arrive at its goal within "
          << Seconds(timing_.motion_timeout_s) << " (" << js_topic_;
      if (!js_) {
        why << " has sent nothing)";
      } else {
        why << " last heard " << Seconds((ros::Time::now() - js_->stamp).toSec())
            << " ago, off the goal by "
            << (js_->q.size() == goal.size() ? (js_->q - goal).cwiseAbs().maxCoeff() : -1.0)
            << " rad or m)";
      }
      throw TopicTimeout(js_topic_, why.str());
    }
  }

  void OnJointState(const sensor_msgs::JointState::ConstPtr& msg) {
    std::lock_guard lock(mutex_);
    if (msg->header.stamp.isZero()) {
      ++js_zero_stamps_;
      return;
    }
    js_ = JsSample{JointPositionsFromMsg(*msg), msg->header.stamp};
    js_history_.push_back(*js_);
    while (js_history_.size() > 2000) js_history_.pop_front();
    cv_.notify_all();
  }

  void AddCp(const Eigen::Isometry3d& X, const ros::Time& stamp) {
    std::lock_guard lock(mutex_);
    if (stamp.isZero()) {
      ++cp_zero_stamps_;
      return;
    }
    cp_.push_back({X, stamp});
    while (cp_.size() > 2000) cp_.pop_front();
    cv_.notify_all();
  }

  void OnPoseStamped(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    try {
      AddCp(TransformFromPoseMsg(msg->pose), msg->header.stamp);
    } catch (const std::invalid_argument&) {
      std::lock_guard lock(mutex_);
      ++cp_zero_stamps_;  // an invalid pose is refused like an invalid stamp
    }
  }

  void OnTransformStamped(const geometry_msgs::TransformStamped::ConstPtr& msg) {
    try {
      AddCp(TransformFromTransformMsg(msg->transform), msg->header.stamp);
    } catch (const std::invalid_argument&) {
      std::lock_guard lock(mutex_);
      ++cp_zero_stamps_;
    }
  }

  void OnOperatingState(const crtk_msgs::operating_state::ConstPtr& msg) {
    std::lock_guard lock(mutex_);
    state_ = *msg;
    cv_.notify_all();
  }

  RosArmConfig arm_;
  RosTiming timing_;
  ArmEnvelope envelope_;
  kinematics::ArmModel model_;
  const RosRigOptions& options_;
  std::ostream& log_;
  bool commanded_ = false;
  std::string js_topic_, cp_topic_, state_topic_, cp_type_;
  ros::Subscriber js_sub_, cp_sub_, state_sub_;
  ros::Publisher move_jp_pub_, move_cp_pub_, hold_pub_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<JsSample> js_;  ///< The newest reading; js_history_ the last 2000.
  std::deque<JsSample> js_history_;
  /// The stamp of the reading at which the last commanded motion arrived (WaitArrived), until the
  /// still window that starts there (measured_cp).
  std::optional<ros::Time> arrived_stamp_;
  std::deque<CpSample> cp_;
  std::optional<crtk_msgs::operating_state> state_;
  int js_zero_stamps_ = 0, cp_zero_stamps_ = 0;
};

// --- the camera ---------------------------------------------------------------------------------

class RosCamera : public Camera {
 public:
  // The RGB-D camera's two streams are colour and depth, the stereo endoscope's the left and the
  // right eye; each has its camera_info (the RGB-D camera one, the colour's).
  RosCamera(const RecordConfig& config, const RosRigOptions& options, ros::NodeHandle& node)
      : camera_(config.camera), timing_(config.timing), options_(options) {
    const bool stereo = camera_.stereo();
    first_topic_ = stereo ? camera_.left_topic : camera_.color_topic;
    second_topic_ = stereo ? camera_.right_topic : camera_.depth_topic;
    info_topic_ = stereo ? camera_.left_camera_info_topic : camera_.camera_info_topic;
    // Queues as long as the frames kept (Add): a frame dropped under load would be a frame that
    // a bag's import takes and record does not.
    first_sub_ = node.subscribe(first_topic_, kFramesKept, &RosCamera::OnFirst, this);
    second_sub_ = node.subscribe(second_topic_, kFramesKept, &RosCamera::OnSecond, this);
    info_sub_ = node.subscribe(info_topic_, 2, &RosCamera::OnInfo, this);
    if (stereo) {
      right_info_sub_ =
          node.subscribe(camera_.right_camera_info_topic, 2, &RosCamera::OnRightInfo, this);
    }
  }

  CameraIntrinsics intrinsics() const override {
    if (camera_.stereo()) return Pair().left;
    std::unique_lock lock(mutex_);
    WaitForInfos(lock);
    return IntrinsicsFromCameraInfo(*info_);
  }

  /// The stereo endoscope's rectified pair, from both eyes' camera_info (waiting for them).
  RectifiedStereo Pair() const {
    std::unique_lock lock(mutex_);
    WaitForInfos(lock);
    return RectifierFor(info_, right_info_)->pair();
  }

  RgbdFrame capture() override { return Capture(ros::Time::now()); }
  RgbdFrame capture_after(double stamp_s) override { return Capture(ros::Time(stamp_s)); }

 private:
  bool HaveInfos() const { return info_ && (!camera_.stereo() || right_info_); }
  void WaitForInfos(std::unique_lock<std::mutex>& lock) const {
    if (WaitFor(lock, cv_, timing_.topic_timeout_s, options_.interrupt,
                [&] { return HaveInfos(); })) {
      return;
    }
    const std::string topic = info_ ? camera_.right_camera_info_topic : info_topic_;
    throw TopicTimeout(
        topic, "timeout: no message on " + topic + " within " + Seconds(timing_.topic_timeout_s));
  }

  // Whether two camera_info messages state the same calibration (a driver republishes it with
  // every frame: the rectification maps are not rebuilt for each).
  static bool SameCalibration(const sensor_msgs::CameraInfo& a, const sensor_msgs::CameraInfo& b) {
    return a.width == b.width && a.height == b.height && a.distortion_model == b.distortion_model &&
           a.D == b.D && a.K == b.K && a.R == b.R && a.P == b.P;
  }

  // The rectification of the eyes' camera_info, built again only when the calibration they state
  // changes (called with the lock held; the rectifier is shared, so a caller may use it after the
  // lock is released). Throws std::runtime_error naming the topics for a pair that is not a
  // rectified one.
  std::shared_ptr<const vision::StereoRectifier> RectifierFor(
      const sensor_msgs::CameraInfoConstPtr& left,
      const sensor_msgs::CameraInfoConstPtr& right) const {
    if (!rectifier_ || !SameCalibration(*rectifier_infos_.first, *left) ||
        !SameCalibration(*rectifier_infos_.second, *right)) {
      try {
        rectifier_ = std::make_shared<const vision::StereoRectifier>(
            EyeCalibrationFromCameraInfo(*left, camera_.rectified),
            EyeCalibrationFromCameraInfo(*right, camera_.rectified));
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(camera_.left_camera_info_topic + " and " +
                                 camera_.right_camera_info_topic + ": " + e.what());
      }
      rectifier_infos_ = {left, right};
    }
    return rectifier_;
  }

  /// The first pair of frames (colour and depth, or the two eyes) both stamped at or after
  /// `request` and within sync_tolerance_s of each other: the first, not the newest, so that which
  /// frames have arrived when this thread wakes does not decide the frame (a bag's import takes
  /// the first too).
  RgbdFrame Capture(const ros::Time& request) {
    sensor_msgs::ImageConstPtr first, second;
    sensor_msgs::CameraInfoConstPtr info, right_info;
    const char* what = camera_.stereo() ? "left and right frame" : "colour and depth frame";
    {
      std::unique_lock lock(mutex_);
      auto matched = [&] {
        for (auto a = first_.begin(); a != first_.end(); ++a) {
          if ((*a)->header.stamp < request) continue;
          for (auto b = second_.begin(); b != second_.end(); ++b) {
            if ((*b)->header.stamp < request) continue;
            if (std::abs(((*a)->header.stamp - (*b)->header.stamp).toSec()) <=
                camera_.sync_tolerance_s) {
              first = *a;
              second = *b;
              return HaveInfos();
            }
          }
        }
        return false;
      };
      const double timeout_s = timing_.topic_timeout_s;
      if (!WaitFor(lock, cv_, timeout_s, options_.interrupt, matched)) {
        std::ostringstream why;
        why << "timeout: no " << what << " stamped within " << camera_.sync_tolerance_s * 1e3
            << " ms of each other and newer than the request on " << first_topic_ << " and "
            << second_topic_ << " within " << Seconds(timeout_s) << " (last on " << first_topic_
            << ": " << Age(first_) << ", last on " << second_topic_ << ": " << Age(second_)
            << (info_ ? "" : "; nothing on " + info_topic_)
            << (camera_.stereo() && !right_info_ ? "; nothing on " + camera_.right_camera_info_topic
                                                 : "")
            << ")";
        const std::string topic = first_.empty() || Stale(first_)     ? first_topic_
                                  : second_.empty() || Stale(second_) ? second_topic_
                                  : !info_                            ? info_topic_
                                           : camera_.right_camera_info_topic;
        throw TopicTimeout(topic, why.str());
      }
      info = info_;
      right_info = right_info_;
    }
    if (first->header.stamp.isZero() ||
        (ros::Time::now() - first->header.stamp).toSec() > timing_.camera_max_age_s) {
      throw TopicTimeout(first_topic_, first_topic_ + ": the frame is stale");
    }
    return camera_.stereo() ? StereoFrame(*first, *second, info, right_info)
                            : RgbdFrameOf(*first, *second, *info);
  }

  RgbdFrame RgbdFrameOf(const sensor_msgs::Image& color, const sensor_msgs::Image& depth,
                        const sensor_msgs::CameraInfo& info) const {
    RgbdFrame frame;
    frame.camera = IntrinsicsFromCameraInfo(info);
    if (static_cast<int>(color.width) != frame.camera.width ||
        static_cast<int>(color.height) != frame.camera.height || color.width != depth.width ||
        color.height != depth.height) {
      throw std::runtime_error(
          "camera: colour " + std::to_string(color.width) + " x " + std::to_string(color.height) +
          ", depth " + std::to_string(depth.width) + " x " + std::to_string(depth.height) +
          " and " + camera_.camera_info_topic + " " + std::to_string(frame.camera.width) + " x " +
          std::to_string(frame.camera.height) + " differ: the depth must be aligned to colour (" +
          camera_.depth_topic + ")");
    }
    frame.rgb = Rgb8Of(color, camera_.color_topic);
    try {
      frame.depth_mm = DepthMmFromImageMsg(depth);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(camera_.depth_topic + ": " + e.what());
    }
    frame.timestamp_s = color.header.stamp.toSec();
    return frame;
  }

  // The two eyes rectified (vision/stereo_rectification.h): the left is the camera frame C, the
  // frame's camera its rectified intrinsics, and there is no depth.
  RgbdFrame StereoFrame(const sensor_msgs::Image& left, const sensor_msgs::Image& right,
                        const sensor_msgs::CameraInfoConstPtr& left_info,
                        const sensor_msgs::CameraInfoConstPtr& right_info) const {
    std::shared_ptr<const vision::StereoRectifier> rectifier;
    {
      std::lock_guard lock(mutex_);
      rectifier = RectifierFor(left_info, right_info);
    }
    RgbdFrame frame;
    frame.camera = rectifier->pair().left;
    const auto rectified = [&](const sensor_msgs::Image& image, const std::string& topic,
                               bool is_right) {
      if (static_cast<int>(image.width) != frame.camera.width ||
          static_cast<int>(image.height) != frame.camera.height) {
        throw std::runtime_error(topic + ": the image is " + std::to_string(image.width) + " x " +
                                 std::to_string(image.height) + ", its camera_info says " +
                                 std::to_string(frame.camera.width) + " x " +
                                 std::to_string(frame.camera.height));
      }
      std::vector<std::uint8_t> rgb = Rgb8Of(image, topic);
      const cv::Mat raw(frame.camera.height, frame.camera.width, CV_8UC3, rgb.data());
      const cv::Mat out = is_right ? rectifier->RectifyRight(raw) : rectifier->RectifyLeft(raw);
      return std::vector<std::uint8_t>(out.datastart, out.dataend);
    };
    frame.rgb = rectified(left, camera_.left_topic, false);
    frame.right_rgb = rectified(right, camera_.right_topic, true);
    frame.timestamp_s = left.header.stamp.toSec();
    return frame;
  }

  static std::vector<std::uint8_t> Rgb8Of(const sensor_msgs::Image& image,
                                          const std::string& topic) {
    try {
      return Rgb8FromImageMsg(image);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(topic + ": " + e.what());
    }
  }
  static std::string Age(const std::deque<sensor_msgs::ImageConstPtr>& images) {
    if (images.empty()) return "none received";
    if (images.back()->header.stamp.isZero()) return "stamped 0 (refused)";
    return Seconds((ros::Time::now() - images.back()->header.stamp).toSec()) + " old";
  }
  bool Stale(const std::deque<sensor_msgs::ImageConstPtr>& images) const {
    return (ros::Time::now() - images.back()->header.stamp).toSec() > timing_.camera_max_age_s;
  }
  void Add(std::deque<sensor_msgs::ImageConstPtr>& images, const sensor_msgs::ImageConstPtr& msg) {
    std::lock_guard lock(mutex_);
    if (msg->header.stamp.isZero()) return;  // invalid: refused
    images.push_back(msg);
    while (images.size() > kFramesKept) images.pop_front();
    cv_.notify_all();
  }
  void OnFirst(const sensor_msgs::ImageConstPtr& msg) { Add(first_, msg); }
  void OnSecond(const sensor_msgs::ImageConstPtr& msg) { Add(second_, msg); }
  void OnInfo(const sensor_msgs::CameraInfoConstPtr& msg) {
    std::lock_guard lock(mutex_);
    info_ = msg;
    cv_.notify_all();
  }
  void OnRightInfo(const sensor_msgs::CameraInfoConstPtr& msg) {
    std::lock_guard lock(mutex_);
    right_info_ = msg;
    cv_.notify_all();
  }

  /// Frames kept per stream for capture_after: 0.27 s at 30 Hz, after the stamp it asks for.
  static constexpr size_t kFramesKept = 8;
  RosCameraConfig camera_;
  RosTiming timing_;
  const RosRigOptions& options_;
  std::string first_topic_, second_topic_, info_topic_;
  ros::Subscriber first_sub_, second_sub_, info_sub_, right_info_sub_;
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::deque<sensor_msgs::ImageConstPtr> first_, second_;
  sensor_msgs::CameraInfoConstPtr info_, right_info_;
  mutable std::shared_ptr<const vision::StereoRectifier> rectifier_;
  mutable std::pair<sensor_msgs::CameraInfoConstPtr, sensor_msgs::CameraInfoConstPtr>
      rectifier_infos_;
};

// --- the rig ------------------------------------------------------------------------------------

struct RosRig::Impl {
  RosRigOptions options;
  ros::NodeHandle node;
  ros::AsyncSpinner spinner{2};
  std::vector<std::string> names;
  std::map<std::string, std::unique_ptr<RosArm>, std::less<>> arms;
  std::unique_ptr<RosCamera> camera;
  bool stereo = false;
};

RosRig::RosRig(const RecordConfig& config, RosRigOptions options) {
  if (const std::string why = WhyRecordConfigInvalid(config); !why.empty()) {
    throw std::invalid_argument("RosRig: " + why);
  }
  // Before the first NodeHandle, which would retry an absent master forever.
  if (!ros::master::check()) {
    throw TopicTimeout("/rosout", "no ROS master at " + ros::master::getURI() +
                                      " (set ROS_MASTER_URI; is roscore running?)");
  }
  impl_ = std::make_unique<Impl>();
  impl_->options = std::move(options);
  impl_->spinner.start();
  impl_->camera = std::make_unique<RosCamera>(config, impl_->options, impl_->node);
  impl_->stereo = config.camera.stereo();
  for (const RosArmConfig& arm : config.arms) {
    impl_->names.push_back(arm.name);
    impl_->arms[arm.name] = std::make_unique<RosArm>(arm, config, impl_->options, impl_->node);
  }
}

RosRig::~RosRig() { impl_->spinner.stop(); }

std::vector<std::string> RosRig::arm_names() const { return impl_->names; }

Arm& RosRig::arm(std::string_view name) {
  const auto found = impl_->arms.find(name);
  if (found == impl_->arms.end()) {
    throw std::invalid_argument("RosRig: no arm '" + std::string(name) + "' in the configuration");
  }
  return *found->second;
}

Camera& RosRig::camera() { return *impl_->camera; }

void RosRig::HoldAll() {
  for (auto& [name, arm] : impl_->arms) arm->Hold();
}

std::optional<RectifiedStereo> RosRig::StereoPair() const {
  if (!impl_->stereo) return std::nullopt;
  return impl_->camera->Pair();
}

std::vector<std::pair<std::string, std::string>> RosRig::TopicsInUse() const {
  std::vector<std::pair<std::string, std::string>> topics;
  for (const std::string& name : impl_->names) {
    for (auto& topic : impl_->arms.at(name)->Topics()) topics.push_back(topic);
  }
  return topics;
}

// --- the operators ------------------------------------------------------------------------------

struct SimHookOperator::Impl {
  ros::NodeHandle node;
  ros::Publisher request, charuco_request;
  ros::Subscriber done, charuco_done;
  std::string request_topic, done_topic, charuco_request_topic, charuco_done_topic;
  double timeout_s = 5;
  const std::atomic<bool>* interrupt = nullptr;
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::string> replies;
  int sequence = 0;

  // Publishes "TEXT #ID" on `publisher` once it and the reply's subscription are connected, and
  // returns the node's answer to #ID on `reply_topic` ("ok" or "error: why").
  std::string Ask(ros::Publisher& publisher, const ros::Subscriber& replies_sub,
                  const std::string& reply_topic, const std::string& text,
                  const std::string& what) {
    const std::string id = "#" + std::to_string(++sequence);
    WaitForSubscriber(publisher, timeout_s, interrupt);
    // The reply subscription must be connected too, else the answer is lost.
    const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
    while (replies_sub.getNumPublishers() == 0) {
      ThrowIfInterrupted(interrupt);
      if (SteadyClock::now() >= deadline) {
        throw TopicTimeout(reply_topic, "timeout: nothing publishes " + reply_topic + " after " +
                                            Seconds(timeout_s) +
                                            " (is rigidcal sim-node running?)");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std_msgs::String request_msg;
    request_msg.data = text + " " + id;
    publisher.publish(request_msg);
    std::unique_lock lock(mutex);
    std::string reply;
    auto answered = [&] {
      for (const std::string& r : replies) {
        if (r.rfind(id + " ", 0) == 0) {
          reply = r.substr(id.size() + 1);
          return true;
        }
      }
      return false;
    };
    if (!WaitFor(lock, cv, timeout_s, interrupt, answered)) {
      throw TopicTimeout(reply_topic, "timeout: no answer on " + reply_topic + " within " +
                                          Seconds(timeout_s) + " to the request to " + what);
    }
    replies.clear();
    return reply;
  }
};

SimHookOperator::SimHookOperator(const RecordConfig& config, const std::atomic<bool>* interrupt)
    : impl_(std::make_unique<Impl>()) {
  impl_->request_topic = JoinTopic(config.sim_operator_prefix, "place_tip");
  impl_->done_topic = JoinTopic(config.sim_operator_prefix, "place_tip_done");
  impl_->charuco_request_topic = JoinTopic(config.sim_operator_prefix, "place_charuco");
  impl_->charuco_done_topic = JoinTopic(config.sim_operator_prefix, "place_charuco_done");
  impl_->timeout_s = config.timing.topic_timeout_s;
  impl_->interrupt = interrupt;
  impl_->request = impl_->node.advertise<std_msgs::String>(impl_->request_topic, 10);
  impl_->charuco_request =
      impl_->node.advertise<std_msgs::String>(impl_->charuco_request_topic, 10);
  Impl* impl = impl_.get();
  const auto on_reply = [impl](const std_msgs::String::ConstPtr& msg) {
    std::lock_guard lock(impl->mutex);
    impl->replies.push_back(msg->data);
    impl->cv.notify_all();
  };
  impl_->done = impl_->node.subscribe<std_msgs::String>(impl_->done_topic, 10, on_reply);
  impl_->charuco_done =
      impl_->node.subscribe<std_msgs::String>(impl_->charuco_done_topic, 10, on_reply);
}

SimHookOperator::~SimHookOperator() = default;

void SimHookOperator::PlaceTip(Arm& arm, const TouchTarget& target) {
  const std::string reply =
      impl_->Ask(impl_->request, impl_->done, impl_->done_topic,
                 arm.name() + " " + (target.is_above() ? "above" : std::to_string(target.dot)),
                 "place " + arm.name() + " on " + target.label());
  if (reply != "ok") {
    throw std::runtime_error("sim-node could not place " + arm.name() + " on " + target.label() +
                             ": " + reply);
  }
}

void SimHookOperator::PlaceCharucoTarget(bool laid) {
  const std::string what = laid ? "lay the ChArUco target" : "take the ChArUco target away";
  const std::string reply = impl_->Ask(impl_->charuco_request, impl_->charuco_done,
                                       impl_->charuco_done_topic, laid ? "lay" : "remove", what);
  if (reply != "ok") throw std::runtime_error("sim-node could not " + what + ": " + reply);
}

void InteractiveOperator::PlaceTip(Arm& arm, const TouchTarget& target) {
  const std::string where = target.is_above()
                                ? "a point about 3 cm above the board's centre (any point above it)"
                                : target.label();
  std::string request = arm.name() + ": place the " +
                        (arm.name() == kEcm ? std::string("adapter's tip") : std::string("tip")) +
                        " on " + where + ", hold it still and press Enter ";
  while (true) {
    ask_person_(request);
    try {
      arm.measured_cp();  // the still check; the procedure then records its own still window
      return;
    } catch (const ArmMovingError& e) {
      log_ << e.what() << std::endl;
      request = arm.name() + ": hold the tip still on " + where + " and press Enter again ";
    }
  }
}

}  // namespace rigidcal::rig::ros_backend
