# The ROS 1 hardware backend (rig/ros/README.md).
#
# rigidcal::rig_ros_common: its ROS-free part (the recording configuration, motion safety, the
# still window), built and tested with or without ROS, so that the safety checks are always tested.
rigidcal_library(rig_ros_common
  SOURCES record_config.cc safety.cc
  PUBLIC_DEPENDS rigidcal::rig rigidcal::kinematics rigidcal::calib
  PRIVATE_DEPENDS rigidcal::dataset)

if(RIGIDCAL_BUILD_TESTS)
  foreach(name safety record_config)
    rigidcal_test(rig_ros_${name}_test
      SOURCES test/${name}_test.cc
      DEPENDS rigidcal::rig_ros_common rigidcal::dataset rigidcal::calib_testing
      LABELS unit)
  endforeach()
endif()

if(NOT RIGIDCAL_ROS_ENABLED)
  return()
endif()

# rigidcal::rig_ros: the backend itself, the only place that includes ROS headers (roscpp and the
# message headers, found through pkg-config: Debian's ROS 1 is catkin-less). ROS 1's generated
# messages use std::allocator<void>::rebind, which C++20 removed, so the translation units that
# include them are C++17; their public headers (ros_rig.h, ros_node.h) are ROS-free.
rigidcal_library(rig_ros
  SOURCES conversions.cc ros_rig.cc ros_node.cc
  PUBLIC_DEPENDS rigidcal::rig_ros_common rigidcal::rig
  PRIVATE_DEPENDS PkgConfig::ROS1 rigidcal::kinematics rigidcal::vision)
set_target_properties(rigidcal_rig_ros PROPERTIES CXX_STANDARD 17)

if(RIGIDCAL_BUILD_TESTS)
  rigidcal_test(rig_ros_conversions_test
    SOURCES test/conversions_test.cc
    DEPENDS rigidcal::rig_ros rigidcal::vision PkgConfig::ROS1
    LABELS unit)
  set_target_properties(rig_ros_conversions_test PROPERTIES CXX_STANDARD 17)
  # Needs a ROS graph (a roscore and sim-node): not a discovered gtest, but run by
  # tests/ros_end_to_end.sh (ctest test ros_record_refuses, label ros) once the graph is up.
  add_executable(rig_ros_rig_test test/ros_rig_test.cc)
  target_link_libraries(rig_ros_rig_test PRIVATE rigidcal::rig_ros PkgConfig::ROS1 GTest::gtest rigidcal_warnings)
  set_target_properties(rig_ros_rig_test PROPERTIES CXX_STANDARD 17)
endif()
