// RosRig against a live ROS graph (run by tests/ros_end_to_end.sh, mode `refuses`, with a roscore
// of its own and `rigidcal sim-node` running): a target outside the envelope is refused before
// anything is published, counted by a subscriber on the arm's command topics, the way the dVRK
// console subscribes to them; then a legal motion is published, which shows the counter works.
// C++17 like the code it tests (ROS 1's headers).
#include "rig/ros/ros_rig.h"

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <atomic>
#include <chrono>
#include <sstream>
#include <thread>

#include "kinematics/dvrk_kinematics.h"
#include "rig/ros/record_config.h"
#include "rig/ros/ros_node.h"

namespace rigidcal::rig::ros_backend {
namespace {

TEST(RosRigTest, TargetOutsideTheEnvelopeIsRefusedBeforeAnythingIsPublished) {
  const RecordConfig config = DefaultRecordConfig();
  RosRigOptions options;
  options.commanded = {{"ECM", true}};
  std::ostringstream log;
  options.log = &log;
  RosRig rig(config, options);

  ros::NodeHandle node;
  std::atomic<int> move_jp_received{0}, move_cp_received{0};
  ros::Subscriber jp = node.subscribe<sensor_msgs::JointState>(
      "/ECM/move_jp", 1000, [&](const sensor_msgs::JointState::ConstPtr&) { ++move_jp_received; });
  ros::Subscriber cp = node.subscribe<geometry_msgs::PoseStamped>(
      "/ECM/move_cp", 1000,
      [&](const geometry_msgs::PoseStamped::ConstPtr&) { ++move_cp_received; });
  // Wait until the rig's publishers are connected to the counters, so a message would be seen.
  for (int i = 0; i < 200 && (jp.getNumPublishers() == 0 || cp.getNumPublishers() == 0); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_GT(jp.getNumPublishers(), 0u);
  ASSERT_GT(cp.getNumPublishers(), 0u);

  Arm& ecm = rig.arm("ECM");
  Eigen::VectorXd outside = Eigen::VectorXd::Zero(4);
  outside[0] = 0.6;  // yaw: within the ECM's limits (1.57 rad), beyond the envelope's 0.35 rad
  EXPECT_THROW(ecm.move_jp(outside), MotionRefused);
  // A Cartesian goal the ECM can reach, but 15 cm inserted: beyond the envelope's 5 cm.
  Eigen::VectorXd deep = Eigen::VectorXd::Zero(4);
  deep[2] = 0.15;
  const CartesianGoal goal{kinematics::ForwardKinematics(kinematics::NominalEcm(), deep),
                           GoalConstraint::kPosition};
  EXPECT_THROW(ecm.move_cp(goal), MotionRefused);
  std::this_thread::sleep_for(std::chrono::seconds(1));  // anything in flight would arrive
  EXPECT_EQ(move_jp_received.load(), 0);
  EXPECT_EQ(move_cp_received.load(), 0);

  // A motion inside the envelope is published (in steps) and arrives.
  Eigen::VectorXd inside = Eigen::VectorXd::Zero(4);
  inside[0] = 0.05;
  ecm.move_jp(inside);
  EXPECT_GT(move_jp_received.load(), 0);
  EXPECT_NEAR(ecm.measured_js().position[0], 0.05, config.timing.revolute_tolerance_rad);
}

TEST(RosRigTest, AnAbsentTopicTimesOutNamingIt) {
  RecordConfig config = DefaultRecordConfig();
  config.arms[0].prefix = "/NO_SUCH_ARM";
  config.timing.topic_timeout_s = 0.5;
  RosRigOptions options;
  try {
    RosRig rig(config, options);
    FAIL() << "no timeout";
  } catch (const TopicTimeout& e) {
    EXPECT_EQ(e.topic(), "/NO_SUCH_ARM/local/measured_cp") << "the default pose topic";
    EXPECT_NE(std::string(e.what()).find("/NO_SUCH_ARM/local/measured_cp"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rigidcal::rig::ros_backend

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  rigidcal::rig::ros_backend::InitRos("rigidcal_ros_rig_test", /*anonymous=*/true);
  const int result = RUN_ALL_TESTS();
  rigidcal::rig::ros_backend::ShutdownRos();
  return result;
}
