#include "bag/recording.h"

#include <algorithm>
#include <cstring>
#include <fstream>

#include "bag/mcap.h"
#include "bag/ros1_bag.h"

namespace rigidcal::bag {
namespace {

void CheckBuffer(const StampedImage& image, const std::string& topic, int bytes_per_pixel) {
  if (image.width <= 0 || image.height <= 0) {
    throw BagError(topic + ": image of " + std::to_string(image.width) + " x " +
                   std::to_string(image.height) + " pixels");
  }
  const size_t row = static_cast<size_t>(image.width) * bytes_per_pixel;
  if (image.step < row || image.data.size() < static_cast<size_t>(image.step) * image.height) {
    throw BagError(topic + ": image buffer of " + std::to_string(image.data.size()) +
                   " bytes (step " + std::to_string(image.step) + ") does not hold " +
                   std::to_string(image.width) + " x " + std::to_string(image.height) +
                   " pixels of " + image.encoding);
  }
}

bool HostIsBigEndian() {
  const std::uint16_t one = 1;
  std::uint8_t first;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

}  // namespace

void SortByStamp(Recording* recording) {
  const auto sort = [](auto& by_topic) {
    for (auto& [topic, samples] : by_topic) {
      std::stable_sort(samples.begin(), samples.end(),
                       [](const auto& a, const auto& b) { return a.stamp_s < b.stamp_s; });
    }
  };
  sort(recording->poses);
  sort(recording->joints);
  sort(recording->images);
  sort(recording->camera_infos);
}

std::vector<std::uint8_t> Rgb8Of(const StampedImage& image, const std::string& topic) {
  const bool bgr = image.encoding == "bgr8";
  if (image.encoding != "rgb8" && !bgr) {
    throw BagError(topic + ": colour image encoding '" + image.encoding +
                   "': expected rgb8 (or bgr8)");
  }
  CheckBuffer(image, topic, 3);
  std::vector<std::uint8_t> rgb(static_cast<size_t>(image.width) * image.height * 3);
  for (int v = 0; v < image.height; ++v) {
    const std::uint8_t* row = image.data.data() + static_cast<size_t>(v) * image.step;
    std::uint8_t* out = rgb.data() + static_cast<size_t>(v) * image.width * 3;
    if (!bgr) {
      std::memcpy(out, row, static_cast<size_t>(image.width) * 3);
      continue;
    }
    for (int u = 0; u < image.width; ++u) {
      out[3 * u] = row[3 * u + 2];
      out[3 * u + 1] = row[3 * u + 1];
      out[3 * u + 2] = row[3 * u];
    }
  }
  return rgb;
}

std::vector<std::uint16_t> DepthMmOf(const StampedImage& image, const std::string& topic) {
  if (image.encoding != "16UC1" && image.encoding != "mono16") {
    throw BagError(topic + ": depth image encoding '" + image.encoding +
                   "': expected 16UC1 in millimetres (the RealSense driver's aligned depth)");
  }
  CheckBuffer(image, topic, 2);
  const bool swap = image.is_bigendian != HostIsBigEndian();
  std::vector<std::uint16_t> depth(static_cast<size_t>(image.width) * image.height);
  for (int v = 0; v < image.height; ++v) {
    const std::uint8_t* row = image.data.data() + static_cast<size_t>(v) * image.step;
    for (int u = 0; u < image.width; ++u) {
      std::uint16_t value;
      std::memcpy(&value, row + 2 * u, 2);
      if (swap) value = static_cast<std::uint16_t>((value >> 8) | (value << 8));
      depth[static_cast<size_t>(v) * image.width + u] = value;
    }
  }
  return depth;
}

CameraIntrinsics IntrinsicsOfCameraInfo(const std::string& topic, const std::string& frame_id,
                                        int width, int height, const double (&K)[9],
                                        const std::string& distortion_model,
                                        const std::vector<double>& D) {
  CameraIntrinsics camera;
  camera.camera_name = frame_id.empty() ? "camera" : frame_id;
  camera.width = width;
  camera.height = height;
  camera.fx = K[0];
  camera.cx = K[2];
  camera.fy = K[4];
  camera.cy = K[5];
  if (K[1] != 0.0 || K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || K[8] != 1.0) {
    throw BagError(topic + ": K is not a pinhole camera matrix [fx 0 cx; 0 fy cy; 0 0 1]");
  }
  camera.distortion_model = distortion_model.empty() ? "plumb_bob" : distortion_model;
  if (camera.distortion_model != "plumb_bob") {
    throw BagError(topic + ": distortion model '" + distortion_model + "': expected plumb_bob");
  }
  bool all_zero = true;
  for (double d : D) all_zero = all_zero && d == 0.0;
  if (!all_zero) camera.distortion = D;
  if (const std::string why = camera.WhyInvalid(); !why.empty()) throw BagError(topic + ": " + why);
  return camera;
}

std::unique_ptr<BagReader> OpenBags(const std::vector<std::filesystem::path>& files) {
  if (files.empty()) throw BagError("no bag files given");
  std::string format;
  for (const std::filesystem::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw BagError(file.string() + ": cannot be opened");
    char head[13] = {};
    in.read(head, 13);
    std::string this_format;
    if (std::string(head, static_cast<size_t>(in.gcount())) == "#ROSBAG V2.0\n") {
      this_format = "ROS 1 bag";
    } else if (in.gcount() >= 8 && std::memcmp(head, "\x89MCAP0\r\n", 8) == 0) {
      this_format = "MCAP";
    } else {
      throw BagError(file.string() + ": neither a ROS 1 bag (#ROSBAG V2.0) nor an MCAP file");
    }
    if (!format.empty() && format != this_format) {
      throw BagError(file.string() + " is an " + this_format + ", the files before it " + format +
                     ": give the files of one recording");
    }
    format = this_format;
  }
  if (format == "ROS 1 bag") {
#ifdef RIGIDCAL_BAG_WITH_ROS1
    return OpenRos1Bags(files);
#else
    throw BagError(files.front().string() +
                   ": a ROS 1 bag, and this rigidcal was built without the ROS 1 bag "
                   "reader (librosbag-storage-dev; scripts/setup.sh installs it)");
#endif
  }
  return OpenMcapFiles(files);
}

}  // namespace rigidcal::bag
