#pragma once
// The ROS conventions, converted once at the boundary (style.md): one function per foreign
// convention, each with a test (rig/ros/test/conversions_test.cc).
//   - geometry_msgs Pose / Transform (position + quaternion x, y, z, w; metres) <-> X_AB;
//   - sensor_msgs/Image (rgb8 or bgr8 colour, 16UC1 depth in millimetres, any row step, either
//     endianness) <-> RgbdFrame's top-row-first rgb8 and depth_mm;
//   - sensor_msgs/CameraInfo (K, D row-major, plumb_bob) <-> CameraIntrinsics, and with R and P
//     (a stereo eye's calibration) <-> vision::EyeCalibration;
//   - ros::Time <-> seconds; a zero stamp (CRTK's "invalid") is reported as 0.
// Header-only ROS types appear only here and in rig/ros/*.cc.

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "calib/camera_model.h"
#include "calib/stereo_marker.h"
#include "vision/stereo_rectification.h"

namespace rigidcal::rig::ros_backend {

/// X_AB from a geometry_msgs/Pose of B in A. Throws std::invalid_argument for a quaternion that is
/// not finite or far from unit length (|1 - |q|| > 1e-3; it is normalised otherwise).
Eigen::Isometry3d TransformFromPoseMsg(const geometry_msgs::Pose& pose);
geometry_msgs::Pose PoseMsgFromTransform(const Eigen::Isometry3d& X_AB);

/// The same for geometry_msgs/Transform (translation + rotation).
Eigen::Isometry3d TransformFromTransformMsg(const geometry_msgs::Transform& transform);
geometry_msgs::Transform TransformMsgFromTransform(const Eigen::Isometry3d& X_AB);

/// Seconds since the epoch; 0 for a zero stamp.
double SecondsFromStamp(const ros::Time& stamp);

/// Joint positions of a sensor_msgs/JointState (radians or metres, in the message's order).
Eigen::VectorXd JointPositionsFromMsg(const sensor_msgs::JointState& js);
sensor_msgs::JointState JointStateMsg(const Eigen::VectorXd& q, const ros::Time& stamp);

/// A colour image as rgb8, top row first, width x height x 3. Accepts rgb8 and bgr8 (the
/// RealSense driver's default is rgb8); throws std::invalid_argument for another encoding or a
/// buffer smaller than height x step.
std::vector<std::uint8_t> Rgb8FromImageMsg(const sensor_msgs::Image& image);

/// A depth image as millimetres, top row first. Accepts 16UC1 and mono16 (millimetres: the
/// RealSense driver's aligned depth); throws std::invalid_argument for another encoding (32FC1
/// metres is refused rather than guessed) or a short buffer.
std::vector<std::uint16_t> DepthMmFromImageMsg(const sensor_msgs::Image& image);

sensor_msgs::Image ImageMsgFromRgb8(const std::vector<std::uint8_t>& rgb, int width, int height);
sensor_msgs::Image ImageMsgFromDepthMm(const std::vector<std::uint16_t>& depth_mm, int width,
                                       int height);

/// Intrinsics from camera_info: K and D (plumb_bob: [k1, k2, p1, p2, k3]; an empty D means none).
/// Throws std::invalid_argument for another distortion model or unusable values.
CameraIntrinsics IntrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info);
/// camera_info with K, D, an identity R and P = [K | 0].
sensor_msgs::CameraInfo CameraInfoFromIntrinsics(const CameraIntrinsics& camera);

/// A stereo eye's calibration from its camera_info (row-major K, R: 3 x 3, P: 3 x 4; facts.md,
/// "Stereo endoscopes"): for raw images (`images_rectified` false) K and D are the raw camera, R
/// and P the rectification; for rectified images (stereo_image_proc's image_rect_color, which
/// keeps the raw camera_info) only P applies: the raw camera is P's 3 x 3 part without distortion,
/// R the identity. Throws std::invalid_argument, as IntrinsicsFromCameraInfo, and for an all-zero
/// P (an eye without a stereo calibration).
vision::EyeCalibration EyeCalibrationFromCameraInfo(const sensor_msgs::CameraInfo& info,
                                                    bool images_rectified);
/// The camera_info of an eye of a rectified pair (the simulated endoscope's, rigidcal sim-node):
/// K = P's 3 x 3 part = the eye's rectified camera, no distortion, R = I, and for the right eye
/// P[0][3] = Tx = -fx B. `right`: the right eye (its cx is the pair's right_cx_px).
sensor_msgs::CameraInfo CameraInfoOfRectifiedEye(const RectifiedStereo& pair, bool right);

}  // namespace rigidcal::rig::ros_backend
