#pragma once
// A recorded bag, read into typed, stamped messages: what rigidcal needs of a dVRK's, a
// RealSense's and a stereo endoscope's topics (facts.md, "dVRK software interfaces"), whatever the
// bag format (ROS 1 bag, bag/ros1_bag.h; MCAP, bag/mcap.h). Format-neutral and ROS-free: the
// readers turn bytes into these, and scenarios/import_bag.h turns these into a dataset.
//
// Frames (calib/frames.h): a pose topic is an arm's measured_cp, X_BTip (the tip E or K in the
// arm's base frame B, at its RCM for local/measured_cp). SI units: metres, radians, seconds.
// Clocks: every stamp is the message header's (the publisher's clock), as `record` uses it; the
// bag's own receipt time (when the recorder got it) is kept beside it, to tell a stale message.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/camera_model.h"

namespace rigidcal::bag {

/// A bag that cannot be read, or a message in it that cannot be decoded: what() names the file
/// and, where it applies, the topic.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// geometry_msgs/PoseStamped or TransformStamped.
struct StampedPose {
  double stamp_s = 0;    ///< header.stamp.
  double receipt_s = 0;  ///< When the recorder received it.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
};

/// sensor_msgs/JointState (positions only: radians and metres, in the arm's joint order).
struct StampedJoints {
  double stamp_s = 0;
  double receipt_s = 0;
  Eigen::VectorXd position;
};

/// sensor_msgs/Image. `data` is empty until the image is fetched (images are read in a second
/// pass, only those a dataset uses: a bag holds hundreds of megabytes of them).
struct StampedImage {
  double stamp_s = 0;
  double receipt_s = 0;
  int width = 0, height = 0;
  std::string encoding;
  bool is_bigendian = false;
  std::uint32_t step = 0;  ///< Bytes per row.
  std::vector<std::uint8_t> data;
  int ordinal = 0;  ///< Index of this message on its topic, in the order the bag stores it.
};

/// sensor_msgs/CameraInfo, converted (K, plumb_bob D; an all-zero D means none), and its
/// rectification as recorded (row-major R, 3 x 3, and P, 3 x 4: a stereo eye's,
/// vision::EyeCalibrationOfCameraInfo turns them into its calibration).
struct StampedCameraInfo {
  double stamp_s = 0;
  double receipt_s = 0;
  CameraIntrinsics intrinsics;
  std::array<double, 9> R{};
  std::array<double, 12> P{};
};

/// What to read, by topic. A topic named here that the bag lacks is left out of the Recording
/// (its absence is for the caller to judge, with the topic's name).
struct TopicSelection {
  std::vector<std::string> poses;         ///< PoseStamped or TransformStamped.
  std::vector<std::string> joints;        ///< JointState.
  std::vector<std::string> images;        ///< Image (headers only; payloads by FetchImages).
  std::vector<std::string> camera_infos;  ///< CameraInfo.
};

/// The messages read, per topic, sorted by header stamp (stable: equal stamps keep bag order).
struct Recording {
  std::vector<std::string> files;                  ///< The bags read.
  std::map<std::string, std::string> topic_types;  ///< Every topic in the bags.
  std::map<std::string, std::vector<StampedPose>> poses;
  std::map<std::string, std::vector<StampedJoints>> joints;
  std::map<std::string, std::vector<StampedImage>> images;
  std::map<std::string, std::vector<StampedCameraInfo>> camera_infos;
  /// Messages stamped 0 (CRTK's "invalid") per topic: counted, never kept.
  std::map<std::string, int> zero_stamps;
};

/// Puts every topic's messages in header-stamp order (stable: equal stamps keep the bag's order).
/// Each reader calls it once it has read its files.
void SortByStamp(Recording* recording);

/// One recording's bag files, open for reading. A recording may be split over several files
/// (`rosbag record --split`): they are read as one, in stamp order.
class BagReader {
 public:
  virtual ~BagReader() = default;
  /// The selected topics' messages (images without their payloads). Throws BagError.
  virtual Recording Read(const TopicSelection& selection) = 0;
  /// Fills in the payload (`data`) of each of `images`, messages of `topic` as Read returned them
  /// (matched by ordinal). Throws BagError.
  virtual void FetchImages(const std::string& topic, const std::vector<StampedImage*>& images) = 0;
};

/// Opens the files as one recording, by their format (a ROS 1 bag: "#ROSBAG V2.0"; MCAP: its
/// magic; anything else is refused, naming the file). Throws BagError for a missing or
/// unreadable file, a format this build cannot read, or files of different formats.
std::unique_ptr<BagReader> OpenBags(const std::vector<std::filesystem::path>& files);

/// The colour image as rgb8 rows, top first (rgb8 copied, bgr8 swapped). Throws BagError naming
/// `topic` for another encoding or a buffer that does not match width, height and step.
std::vector<std::uint8_t> Rgb8Of(const StampedImage& image, const std::string& topic);

/// The depth image as 16-bit millimetres, top first (16UC1 or mono16, either endianness). Throws
/// BagError naming `topic` for another encoding (32FC1 metres is refused rather than guessed) or a
/// buffer that does not match.
std::vector<std::uint16_t> DepthMmOf(const StampedImage& image, const std::string& topic);

/// CameraInfo's fields to intrinsics (K must be [fx 0 cx; 0 fy cy; 0 0 1], D plumb_bob or empty).
/// Throws BagError naming `topic`.
CameraIntrinsics IntrinsicsOfCameraInfo(const std::string& topic, const std::string& frame_id,
                                        int width, int height, const double (&K)[9],
                                        const std::string& distortion_model,
                                        const std::vector<double>& D);

}  // namespace rigidcal::bag
