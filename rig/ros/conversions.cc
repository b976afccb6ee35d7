#include "rig/ros/conversions.h"

#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rigidcal::rig::ros_backend {
namespace {

// ROS quaternions are x, y, z, w (style.md); Eigen's constructor takes w first.
Eigen::Quaterniond QuaternionFromXyzw(double x, double y, double z, double w) {
  const double norm = std::sqrt(x * x + y * y + z * z + w * w);
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-3) {
    throw std::invalid_argument("quaternion (x, y, z, w) = (" + std::to_string(x) + ", " +
                                std::to_string(y) + ", " + std::to_string(z) + ", " +
                                std::to_string(w) + ") is not a unit quaternion");
  }
  return Eigen::Quaterniond(w / norm, x / norm, y / norm, z / norm);
}

void CheckBuffer(const sensor_msgs::Image& image, int bytes_per_pixel) {
  if (image.width == 0 || image.height == 0) {
    throw std::invalid_argument("image of size " + std::to_string(image.width) + " x " +
                                std::to_string(image.height));
  }
  if (image.step < image.width * static_cast<std::uint32_t>(bytes_per_pixel) ||
      image.data.size() < static_cast<size_t>(image.step) * image.height) {
    throw std::invalid_argument(
        "image " + image.encoding + " " + std::to_string(image.width) + " x " +
        std::to_string(image.height) + ": row step " + std::to_string(image.step) + " and " +
        std::to_string(image.data.size()) + " bytes do not hold its pixels");
  }
}

bool HostIsBigEndian() {
  const std::uint16_t probe = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 0;
}

}  // namespace

Eigen::Isometry3d TransformFromPoseMsg(const geometry_msgs::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = QuaternionFromXyzw(pose.orientation.x, pose.orientation.y, pose.orientation.z,
                                  pose.orientation.w)
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  if (!X.translation().allFinite()) throw std::invalid_argument("pose position is not finite");
  return X;
}

geometry_msgs::Pose PoseMsgFromTransform(const Eigen::Isometry3d& X_AB) {
  const Eigen::Quaterniond q(X_AB.rotation());
  geometry_msgs::Pose pose;
  pose.position.x = X_AB.translation().x();
  pose.position.y = X_AB.translation().y();
  pose.position.z = X_AB.translation().z();
  pose.orientation.x = q.x();
  pose.orientation.y = q.y();
  pose.orientation.z = q.z();
  pose.orientation.w = q.w();
  return pose;
}

Eigen::Isometry3d TransformFromTransformMsg(const geometry_msgs::Transform& transform) {
  geometry_msgs::Pose pose;
  pose.position.x = transform.translation.x;
  pose.position.y = transform.translation.y;
  pose.position.z = transform.translation.z;
  pose.orientation = transform.rotation;
  return TransformFromPoseMsg(pose);
}

geometry_msgs::Transform TransformMsgFromTransform(const Eigen::Isometry3d& X_AB) {
  const geometry_msgs::Pose pose = PoseMsgFromTransform(X_AB);
  geometry_msgs::Transform transform;
  transform.translation.x = pose.position.x;
  transform.translation.y = pose.position.y;
  transform.translation.z = pose.position.z;
  transform.rotation = pose.orientation;
  return transform;
}

double SecondsFromStamp(const ros::Time& stamp) { return stamp.isZero() ? 0.0 : stamp.toSec(); }

Eigen::VectorXd JointPositionsFromMsg(const sensor_msgs::JointState& js) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(js.position.size()));
  for (size_t i = 0; i < js.position.size(); ++i) q[static_cast<Eigen::Index>(i)] = js.position[i];
  return q;
}

sensor_msgs::JointState JointStateMsg(const Eigen::VectorXd& q, const ros::Time& stamp) {
  sensor_msgs::JointState js;
  js.header.stamp = stamp;
  js.position.assign(q.data(), q.data() + q.size());
  return js;
}

std::vector<std::uint8_t> Rgb8FromImageMsg(const sensor_msgs::Image& image) {
  namespace enc = sensor_msgs::image_encodings;
  const bool bgr = image.encoding == enc::BGR8;
  if (image.encoding != enc::RGB8 && !bgr) {
    throw std::invalid_argument("colour image encoding '" + image.encoding +
                                "': expected rgb8 (or bgr8)");
  }
  CheckBuffer(image, 3);
  std::vector<std::uint8_t> rgb(static_cast<size_t>(image.width) * image.height * 3);
  for (std::uint32_t v = 0; v < image.height; ++v) {
    const std::uint8_t* row = image.data.data() + static_cast<size_t>(v) * image.step;
    std::uint8_t* out = rgb.data() + static_cast<size_t>(v) * image.width * 3;
    if (!bgr) {
      std::memcpy(out, row, static_cast<size_t>(image.width) * 3);
    } else {
      for (std::uint32_t u = 0; u < image.width; ++u) {
        out[3 * u] = row[3 * u + 2];
        out[3 * u + 1] = row[3 * u + 1];
        out[3 * u + 2] = row[3 * u];
      }
    }
  }
  return rgb;
}

std::vector<std::uint16_t> DepthMmFromImageMsg(const sensor_msgs::Image& image) {
  namespace enc = sensor_msgs::image_encodings;
  if (image.encoding != enc::TYPE_16UC1 && image.encoding != enc::MONO16) {
    throw std::invalid_argument("depth image encoding '" + image.encoding +
                                "': expected 16UC1 in millimetres (the RealSense driver's aligned "
                                "depth)");
  }
  CheckBuffer(image, 2);
  const bool swap = static_cast<bool>(image.is_bigendian) != HostIsBigEndian();
  std::vector<std::uint16_t> depth(static_cast<size_t>(image.width) * image.height);
  for (std::uint32_t v = 0; v < image.height; ++v) {
    const std::uint8_t* row = image.data.data() + static_cast<size_t>(v) * image.step;
    for (std::uint32_t u = 0; u < image.width; ++u) {
      std::uint16_t value;
      std::memcpy(&value, row + 2 * u, 2);
      if (swap) value = static_cast<std::uint16_t>((value >> 8) | (value << 8));
      depth[static_cast<size_t>(v) * image.width + u] = value;
    }
  }
  return depth;
}

sensor_msgs::Image ImageMsgFromRgb8(const std::vector<std::uint8_t>& rgb, int width, int height) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height * 3) {
    throw std::invalid_argument("ImageMsgFromRgb8: buffer does not match the size");
  }
  sensor_msgs::Image image;
  image.encoding = sensor_msgs::image_encodings::RGB8;
  image.width = static_cast<std::uint32_t>(width);
  image.height = static_cast<std::uint32_t>(height);
  image.step = image.width * 3;
  image.is_bigendian = 0;
  image.data = rgb;
  return image;
}

sensor_msgs::Image ImageMsgFromDepthMm(const std::vector<std::uint16_t>& depth_mm, int width,
                                       int height) {
  if (width <= 0 || height <= 0 || depth_mm.size() != static_cast<size_t>(width) * height) {
    throw std::invalid_argument("ImageMsgFromDepthMm: buffer does not match the size");
  }
  sensor_msgs::Image image;
  image.encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  image.width = static_cast<std::uint32_t>(width);
  image.height = static_cast<std::uint32_t>(height);
  image.step = image.width * 2;
  image.is_bigendian = HostIsBigEndian() ? 1 : 0;
  image.data.resize(depth_mm.size() * 2);
  std::memcpy(image.data.data(), depth_mm.data(), image.data.size());
  return image;
}

CameraIntrinsics IntrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info) {
  CameraIntrinsics camera;
  camera.camera_name = info.header.frame_id.empty() ? "camera" : info.header.frame_id;
  camera.width = static_cast<int>(info.width);
  camera.height = static_cast<int>(info.height);
  camera.fx = info.K[0];
  camera.cx = info.K[2];
  camera.fy = info.K[4];
  camera.cy = info.K[5];
  if (info.K[1] != 0.0 || info.K[3] != 0.0 || info.K[6] != 0.0 || info.K[7] != 0.0 ||
      info.K[8] != 1.0) {
    throw std::invalid_argument(
        "camera_info K is not a pinhole camera matrix [fx 0 cx; 0 fy cy; 0 0 1]");
  }
  camera.distortion_model = info.distortion_model.empty() ? "plumb_bob" : info.distortion_model;
  if (camera.distortion_model != "plumb_bob") {
    throw std::invalid_argument("camera_info distortion model '" + info.distortion_model +
                                "': expected plumb_bob");
  }
  bool all_zero = true;
  for (double d : info.D) all_zero = all_zero && d == 0.0;
  if (!all_zero) camera.distortion.assign(info.D.begin(), info.D.end());
  if (const std::string why = camera.WhyInvalid(); !why.empty()) {
    throw std::invalid_argument("camera_info: " + why);
  }
  return camera;
}

sensor_msgs::CameraInfo CameraInfoFromIntrinsics(const CameraIntrinsics& camera) {
  sensor_msgs::CameraInfo info;
  info.header.frame_id = camera.camera_name;
  info.width = static_cast<std::uint32_t>(camera.width);
  info.height = static_cast<std::uint32_t>(camera.height);
  info.distortion_model = camera.distortion_model;
  info.D = camera.distortion.empty() ? std::vector<double>(5, 0.0) : camera.distortion;
  info.K = {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0};
  return info;
}

vision::EyeCalibration EyeCalibrationFromCameraInfo(const sensor_msgs::CameraInfo& info,
                                                    bool images_rectified) {
  std::array<double, 9> R;
  std::array<double, 12> P;
  std::copy(info.R.begin(), info.R.end(), R.begin());
  std::copy(info.P.begin(), info.P.end(), P.begin());
  // Rectified images take only P: the raw camera's K and D are not read (nor checked).
  CameraIntrinsics raw;
  if (images_rectified) {
    raw.camera_name = info.header.frame_id.empty() ? "camera" : info.header.frame_id;
    raw.width = static_cast<int>(info.width);
    raw.height = static_cast<int>(info.height);
  } else {
    raw = IntrinsicsFromCameraInfo(info);
  }
  return vision::EyeCalibrationOfCameraInfo(raw, R, P, images_rectified);
}

sensor_msgs::CameraInfo CameraInfoOfRectifiedEye(const RectifiedStereo& pair, bool right) {
  CameraIntrinsics eye = pair.left;
  if (right) eye.cx = pair.right_cx_px;
  sensor_msgs::CameraInfo info = CameraInfoFromIntrinsics(eye);
  if (right) info.P[3] = -eye.fx * pair.baseline_m;
  return info;
}

}  // namespace rigidcal::rig::ros_backend
