#pragma once
// The MCAP reader (mcap.dev specification, format version 0), as `ros2 bag record` writes it since
// ROS 2 Iron: records read in file order, chunks uncompressed, zstd (libzstd) or lz4 (liblz4's
// frame format), messages CDR-encoded (little- or big-endian, the ROS 2 encapsulation header),
// of the types bag/recording.h reads: geometry_msgs/msg/PoseStamped and TransformStamped,
// sensor_msgs/msg/JointState, Image and CameraInfo, by their schema names. The summary and the
// indexes are not needed for a reading from start to end and are skipped. ROS-free.

#include <filesystem>
#include <memory>
#include <vector>

#include "bag/recording.h"

namespace rigidcal::bag {

/// Opens MCAP files as one recording. The receipt time of a message is its log_time. Throws
/// BagError naming the file (and the offset) for a malformed record, an unknown compression, a
/// message on an unknown channel; a topic of an unexpected type is refused when read.
std::unique_ptr<BagReader> OpenMcapFiles(const std::vector<std::filesystem::path>& files);

}  // namespace rigidcal::bag
