#pragma once
// Starting and stopping roscpp for a command-line program, without ROS headers in the caller (the
// command line is C++20; ROS 1's message headers compile only as C++17, so every translation unit
// that includes them is in rig/ros, built as C++17).

#include <string>

namespace rigidcal::rig::ros_backend {

/// ros::init with roscpp's own SIGINT handler off (the caller installs its own, which stops
/// motions and holds the arms). The master comes from ROS_MASTER_URI. `anonymous` appends a
/// unique suffix to the node name.
void InitRos(const std::string& node_name, bool anonymous);

/// ros::shutdown; safe to call when not initialised.
void ShutdownRos();

/// The master's URI as roscpp sees it.
std::string RosMasterUri();

}  // namespace rigidcal::rig::ros_backend
