#pragma once
// The ROS 1 bag reader (format 2.0, as `rosbag record` writes it, bz2- or lz4-compressed chunks
// included), through Debian's librosbag-storage (rosbag::Bag, rosbag::View) and the ROS message
// types: geometry_msgs/PoseStamped and TransformStamped (dVRK measured_cp, facts.md: PoseStamped
// since dVRK 2.2), sensor_msgs/JointState, Image and CameraInfo. Built when the ROS 1 backend is
// (RIGIDCAL_WITH_ROS) and librosbag-storage-dev is found. The header is ROS-free.

#include <filesystem>
#include <memory>
#include <vector>

#include "bag/recording.h"

namespace rigidcal::bag {

/// Opens ROS 1 bags as one recording. Throws BagError naming the file when one cannot be opened
/// as a bag. A topic of an unexpected type is refused when read, naming the topic and both types.
std::unique_ptr<BagReader> OpenRos1Bags(const std::vector<std::filesystem::path>& files);

}  // namespace rigidcal::bag
