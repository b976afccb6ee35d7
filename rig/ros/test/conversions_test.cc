// The ROS conventions, each converted once (rig/ros/conversions.h): a known point through each
// conversion, both ways.
#include "rig/ros/conversions.h"

#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>

#include <random>

namespace rigidcal::rig::ros_backend {
namespace {

// This test is C++17 like the code it tests (ROS 1's headers), so calib/test/testing.h (C++20)
// is not available: its two comparisons, in miniature, printing both values.
::testing::AssertionResult Near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                double tolerance) {
  if (a.rows() == b.rows() && a.cols() == b.cols() && (a - b).cwiseAbs().maxCoeff() <= tolerance) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "\n" << a << "\nvs\n" << b << "\ntolerance " << tolerance;
}

::testing::AssertionResult NearTransform(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                         double tolerance) {
  return Near(a.matrix(), b.matrix(), tolerance);
}

Eigen::Isometry3d RandomTransform(std::mt19937& rng) {
  std::normal_distribution<double> gauss(0, 1);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng))
                   .normalized()
                   .toRotationMatrix();
  X.translation() = 0.3 * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
  return X;
}

TEST(ConversionsTest, PoseQuaternionIsXyzw) {
  // 90 degrees about z: ROS writes (x, y, z, w) = (0, 0, sin 45, cos 45).
  geometry_msgs::Pose pose;
  pose.position.x = 0.1;
  pose.position.y = -0.2;
  pose.position.z = 0.3;
  pose.orientation.z = std::sqrt(0.5);
  pose.orientation.w = std::sqrt(0.5);
  const Eigen::Isometry3d X_AB = TransformFromPoseMsg(pose);
  // p_BQ = x axis of B maps to A's y axis, offset by the position.
  EXPECT_TRUE(Near(X_AB * Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.1, 0.8, 0.3), 1e-12));
  std::mt19937 rng(3);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Isometry3d X = RandomTransform(rng);
    EXPECT_TRUE(NearTransform(TransformFromPoseMsg(PoseMsgFromTransform(X)), X, 1e-12));
    EXPECT_TRUE(NearTransform(TransformFromTransformMsg(TransformMsgFromTransform(X)), X, 1e-12));
  }
  pose.orientation.w = 0.2;  // not unit
  EXPECT_THROW(TransformFromPoseMsg(pose), std::invalid_argument);
}

TEST(ConversionsTest, ImagesKeepTheTopRowFirstAndHonourStepAndEncoding) {
  const int width = 3, height = 2;
  std::vector<std::uint8_t> rgb(width * height * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i);
  EXPECT_EQ(Rgb8FromImageMsg(ImageMsgFromRgb8(rgb, width, height)), rgb);
  // bgr8 with padded rows.
  sensor_msgs::Image bgr;
  bgr.encoding = sensor_msgs::image_encodings::BGR8;
  bgr.width = width;
  bgr.height = height;
  bgr.step = width * 3 + 2;
  bgr.data.assign(bgr.step * height, 0);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      for (int c = 0; c < 3; ++c)
        bgr.data[v * bgr.step + 3 * u + (2 - c)] = rgb[(v * width + u) * 3 + c];
  EXPECT_EQ(Rgb8FromImageMsg(bgr), rgb);

  std::vector<std::uint16_t> depth_mm = {0, 370, 65535, 1, 2, 1000};
  EXPECT_EQ(DepthMmFromImageMsg(ImageMsgFromDepthMm(depth_mm, width, height)), depth_mm);
  // Big-endian 16UC1 (allowed by sensor_msgs/Image) is swapped.
  sensor_msgs::Image big = ImageMsgFromDepthMm(depth_mm, width, height);
  for (size_t i = 0; i + 1 < big.data.size(); i += 2) std::swap(big.data[i], big.data[i + 1]);
  big.is_bigendian = 1;
  EXPECT_EQ(DepthMmFromImageMsg(big), depth_mm);
  // Metres as 32FC1 are refused rather than guessed at; a short buffer is refused.
  sensor_msgs::Image metres = ImageMsgFromDepthMm(depth_mm, width, height);
  metres.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  EXPECT_THROW(DepthMmFromImageMsg(metres), std::invalid_argument);
  sensor_msgs::Image short_image = ImageMsgFromRgb8(rgb, width, height);
  short_image.data.pop_back();
  EXPECT_THROW(Rgb8FromImageMsg(short_image), std::invalid_argument);
}

TEST(ConversionsTest, CameraInfoProjectsAKnownPointAlike) {
  CameraIntrinsics camera;
  camera.width = 1280;
  camera.height = 720;
  camera.fx = 920;
  camera.fy = 921;
  camera.cx = 639.5;
  camera.cy = 359.5;
  camera.distortion = {0.01, -0.02, 0.001, 0.0005, 0.003};
  const sensor_msgs::CameraInfo info = CameraInfoFromIntrinsics(camera);
  EXPECT_DOUBLE_EQ(info.K[0], 920);
  EXPECT_DOUBLE_EQ(info.K[2], 639.5);
  EXPECT_DOUBLE_EQ(info.K[4], 921);
  EXPECT_DOUBLE_EQ(info.K[5], 359.5);
  const CameraIntrinsics back = IntrinsicsFromCameraInfo(info);
  const Eigen::Vector3d p_CQ(0.05, -0.03, 0.37);
  EXPECT_TRUE(Near(ProjectToPixel(back, p_CQ), ProjectToPixel(camera, p_CQ), 1e-12));
  // All-zero D (what the RealSense driver publishes) means no distortion.
  sensor_msgs::CameraInfo zero = info;
  zero.D.assign(5, 0.0);
  EXPECT_TRUE(IntrinsicsFromCameraInfo(zero).distortion.empty());
  sensor_msgs::CameraInfo fisheye = info;
  fisheye.distortion_model = "equidistant";
  EXPECT_THROW(IntrinsicsFromCameraInfo(fisheye), std::invalid_argument);
}

// A stereo eye's camera_info: the rectified pair's (sim-node's) reads back as the pair, with
// nothing to rectify; an image_rect_color topic's (the raw camera_info, distortion and all) is
// read by its P alone; an eye without a stereo calibration is refused.
TEST(ConversionsTest, StereoEyesCameraInfoGivesTheRectifiedPair) {
  RectifiedStereo pair;
  pair.left.width = 1280;
  pair.left.height = 1024;
  pair.left.fx = pair.left.fy = 1035;
  pair.left.cx = 640;
  pair.left.cy = 512;
  pair.right_cx_px = 652.5;
  pair.baseline_m = 0.0043;
  const sensor_msgs::CameraInfo left = CameraInfoOfRectifiedEye(pair, false);
  const sensor_msgs::CameraInfo right = CameraInfoOfRectifiedEye(pair, true);
  EXPECT_DOUBLE_EQ(right.P[3], -1035 * 0.0043);  // Tx = -fx B (facts.md)
  EXPECT_DOUBLE_EQ(left.P[3], 0);
  const vision::StereoRectifier rectifier(EyeCalibrationFromCameraInfo(left, false),
                                          EyeCalibrationFromCameraInfo(right, false));
  EXPECT_TRUE(rectifier.identity());
  EXPECT_DOUBLE_EQ(rectifier.pair().baseline_m, 0.0043);
  EXPECT_DOUBLE_EQ(rectifier.pair().right_cx_px, 652.5);
  EXPECT_DOUBLE_EQ(rectifier.pair().left.fx, 1035);

  sensor_msgs::CameraInfo raw_left = left;
  raw_left.K[0] = 1050;
  raw_left.D = {-0.1, 0.05, 0, 0, 0};
  raw_left.R = {0.9999995, -0.001, 0, 0.001, 0.9999995, 0, 0, 0, 1};
  const vision::EyeCalibration as_rectified = EyeCalibrationFromCameraInfo(raw_left, true);
  EXPECT_DOUBLE_EQ(as_rectified.raw.fx, 1035);
  EXPECT_TRUE(as_rectified.raw.distortion.empty());
  EXPECT_TRUE(as_rectified.R.isIdentity());
  const vision::EyeCalibration as_raw = EyeCalibrationFromCameraInfo(raw_left, false);
  EXPECT_DOUBLE_EQ(as_raw.raw.fx, 1050);
  EXPECT_DOUBLE_EQ(as_raw.R(0, 1), -0.001);  // row-major
  EXPECT_EQ(as_raw.raw.distortion.size(), 5u);

  sensor_msgs::CameraInfo uncalibrated = left;
  uncalibrated.P.fill(0);
  try {
    EyeCalibrationFromCameraInfo(uncalibrated, false);
    ADD_FAILURE() << "an all-zero P was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no stereo calibration"), std::string::npos) << e.what();
  }
}

TEST(ConversionsTest, ZeroStampIsInvalid) {
  EXPECT_EQ(SecondsFromStamp(ros::Time()), 0.0);
  EXPECT_DOUBLE_EQ(SecondsFromStamp(ros::Time(12, 500000000)), 12.5);
}

}  // namespace
}  // namespace rigidcal::rig::ros_backend
