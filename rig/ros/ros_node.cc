#include "rig/ros/ros_node.h"

#include <ros/ros.h>

namespace rigidcal::rig::ros_backend {

void InitRos(const std::string& node_name, bool anonymous) {
  int argc = 1;
  char program[] = "rigidcal";
  char* argv[] = {program, nullptr};
  std::uint32_t options = ros::init_options::NoSigintHandler;
  if (anonymous) options |= ros::init_options::AnonymousName;
  ros::init(argc, argv, node_name, options);
}

void ShutdownRos() {
  if (ros::isInitialized()) ros::shutdown();
}

std::string RosMasterUri() { return ros::master::getURI(); }

}  // namespace rigidcal::rig::ros_backend
