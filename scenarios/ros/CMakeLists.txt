# The simulated cell as a ROS 1 node (`rigidcal sim-node`, sim_node.h): C++17 like rig/ros/, whose
# message headers it includes.
if(NOT RIGIDCAL_ROS_ENABLED)
  return()
endif()
rigidcal_library(scenarios_ros_sim_node
  SOURCES sim_node.cc
  PUBLIC_DEPENDS rigidcal::sim
  PRIVATE_DEPENDS rigidcal::rig_ros rigidcal::vision PkgConfig::ROS1)
set_target_properties(rigidcal_scenarios_ros_sim_node PROPERTIES CXX_STANDARD 17)
