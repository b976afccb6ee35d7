// The raw pair's rectification (vision/stereo_rectification.h) against OpenCV's own stereo
// rectification: a raw pair with distortion and a turned right eye, rectified by
// cv::stereoRectify as ROS's camera_calibration does, then points projected both ways.

#include "vision/stereo_rectification.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <random>

namespace rigidcal::vision {
namespace {

// A scope of the Xi's size (facts.md): 1280 x 1024, fx near 1035 px, B 4.3 mm, with distortion
// and eyes turned by a few tenths of a degree against each other, as a real pair is before
// rectification.
struct RawPair {
  EyeCalibration left, right;
  Eigen::Matrix3d R_RL;  // the raw left eye's points in the raw right's: p_R = R_RL p_L + t_RL
  Eigen::Vector3d t_RL;
  Eigen::Matrix3d R1;  // the raw left eye's points in the rectified left's (the camera frame C)
};

CameraIntrinsics Raw(double fx, double fy, double cx, double cy, std::vector<double> distortion) {
  CameraIntrinsics camera;
  camera.width = 1280;
  camera.height = 1024;
  camera.fx = fx, camera.fy = fy, camera.cx = cx, camera.cy = cy;
  camera.distortion = std::move(distortion);
  return camera;
}

RawPair MakeRawPair() {
  RawPair pair;
  pair.left.raw = Raw(1035, 1037, 640.5, 511.2, {-0.12, 0.08, 0.001, -0.0008, 0});
  pair.right.raw = Raw(1040, 1041, 655.0, 506.3, {-0.11, 0.06, -0.0005, 0.0006, 0});
  pair.R_RL = (Eigen::AngleAxisd(0.004, Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(-0.003, Eigen::Vector3d::UnitX()) *
               Eigen::AngleAxisd(0.002, Eigen::Vector3d::UnitZ()))
                  .toRotationMatrix();
  pair.t_RL = Eigen::Vector3d(-0.0043, 0.00005, 0.00003);
  cv::Mat K1, K2, R, T, R1, R2, P1, P2, Q;
  cv::eigen2cv(pair.left.raw.K(), K1);
  cv::eigen2cv(pair.right.raw.K(), K2);
  cv::eigen2cv(pair.R_RL, R);
  cv::eigen2cv(pair.t_RL, T);
  cv::stereoRectify(K1, cv::Mat(pair.left.raw.distortion), K2, cv::Mat(pair.right.raw.distortion),
                    cv::Size(1280, 1024), R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
  cv::cv2eigen(R1, pair.left.R);
  cv::cv2eigen(R2, pair.right.R);
  cv::cv2eigen(P1, pair.left.P);
  cv::cv2eigen(P2, pair.right.P);
  pair.R1 = pair.left.R;
  return pair;
}

Eigen::Vector2d Project(const Eigen::Matrix<double, 3, 4>& P, const Eigen::Vector3d& p_C) {
  return (P * p_C.homogeneous()).hnormalized();
}

// Points 90-200 mm in front of the scope, anywhere in its view: seen in both raw eyes, their
// rectified pixels share a row, triangulate to the point, and the rectified pixel maps back to
// the raw one (RawPixelOfRectified), both through the formula and through the tabulated maps.
TEST(StereoRectifierTest, RectifiedPixelsShowTheRawOnesOnSharedRows) {
  const RawPair raw = MakeRawPair();
  const StereoRectifier rectifier(raw.left, raw.right);
  EXPECT_FALSE(rectifier.identity());
  const RectifiedStereo& pair = rectifier.pair();
  // stereoRectify keeps the baseline's length: B = |t|.
  EXPECT_NEAR(pair.baseline_m, raw.t_RL.norm(), 1e-12);

  // The tabulated maps, read back through a ramp image: its two 16-bit channels at a raw pixel are
  // its column and its row times 32, so that the bilinear sample shows where it was taken to
  // 1/32 px.
  cv::Mat ramp(1024, 1280, CV_16UC2);
  for (int v = 0; v < ramp.rows; ++v) {
    for (int u = 0; u < ramp.cols; ++u) ramp.at<cv::Vec2w>(v, u) = cv::Vec2w(u * 32, v * 32);
  }
  const cv::Mat left_map = rectifier.RectifyLeft(ramp);

  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> z(0.09, 0.2), s(-0.35, 0.35);
  for (int i = 0; i < 200; ++i) {
    const double depth = z(rng);
    const Eigen::Vector3d p_C(s(rng) * depth, s(rng) * depth * 0.8, depth);  // rectified left
    const Eigen::Vector3d p_L = raw.R1.transpose() * p_C;                    // raw left
    const Eigen::Vector3d p_R = raw.R_RL * p_L + raw.t_RL;                   // raw right
    const Eigen::Vector2d left_px = Project(raw.left.P, p_C);
    const Eigen::Vector2d right_px = Project(raw.right.P, p_C);
    // The rows agree to rounding: a rectified pair.
    EXPECT_NEAR(left_px.y(), right_px.y(), 1e-9);
    EXPECT_LT((TriangulateRectified(pair, left_px, right_px) - p_C).norm(), 1e-9);
    // Back to the raw pixels that the raw cameras see (calib's plumb_bob, OpenCV's in the maps).
    EXPECT_LT((RawPixelOfRectified(raw.left, left_px) - ProjectToPixel(raw.left.raw, p_L)).norm(),
              1e-6);
    EXPECT_LT(
        (RawPixelOfRectified(raw.right, right_px) - ProjectToPixel(raw.right.raw, p_R)).norm(),
        1e-6);
  }
  // The maps at whole pixels inside the image against the formula: within the ramp's 1/32 px
  // (its rounding) and float maps' precision.
  int checked = 0;
  for (int v = 40; v < 1024; v += 97) {
    for (int u = 40; u < 1280; u += 113) {
      const Eigen::Vector2d expected = RawPixelOfRectified(raw.left, Eigen::Vector2d(u, v));
      if (expected.x() < 1 || expected.y() < 1 || expected.x() > 1278 || expected.y() > 1022)
        continue;
      const cv::Vec2w value = left_map.at<cv::Vec2w>(v, u);
      EXPECT_NEAR(value[0] / 32.0, expected.x(), 1.0 / 32) << u << ", " << v;
      EXPECT_NEAR(value[1] / 32.0, expected.y(), 1.0 / 32) << u << ", " << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 80);
}

// A pair published rectified already (stereo_image_proc's image_rect_color with its camera_info,
// or the simulator's pair): no distortion, R = I, P = [K | Tx]: the images pass unchanged.
TEST(StereoRectifierTest, ARectifiedPairPassesByteForByte) {
  EyeCalibration left, right;
  left.raw = Raw(1035, 1035, 640, 512, {});
  right.raw = left.raw;
  left.P.leftCols<3>() = left.raw.K();
  right.P.leftCols<3>() = right.raw.K();
  right.P(0, 3) = -1035 * 0.0043;
  const StereoRectifier rectifier(left, right);
  EXPECT_TRUE(rectifier.identity());
  EXPECT_DOUBLE_EQ(rectifier.pair().baseline_m, 0.0043);
  cv::Mat image(1024, 1280, CV_8UC3);
  cv::randu(image, 0, 256);
  EXPECT_EQ(cv::norm(rectifier.RectifyRight(image), image, cv::NORM_INF), 0);
  // A calibration that is nearly the identity is rectified (its distortion is real).
  left.raw.distortion = {1e-6, 0, 0, 0, 0};
  EXPECT_FALSE(StereoRectifier(left, right).identity());
  EXPECT_THROW(rectifier.RectifyLeft(cv::Mat(480, 640, CV_8UC3)), std::invalid_argument);
}

// What is not a rectified pair is refused, and the message says what.
TEST(StereoRectifierTest, RefusesWhatIsNotARectifiedPair) {
  const RawPair raw = MakeRawPair();
  auto refused = [&](EyeCalibration left, EyeCalibration right, const std::string& expected) {
    try {
      StereoRectifier rectifier(left, right);
      ADD_FAILURE() << "accepted; expected: " << expected;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused(raw.right, raw.left, "left eye's P[0][3] (Tx)");  // the eyes swapped
  EyeCalibration right = raw.right;
  right.P(0, 3) = -right.P(0, 3);
  refused(raw.left, right, "are the eyes swapped?");
  right = raw.right;
  right.P(1, 1) += 2;
  refused(raw.left, right, "differ in fx, fy or cy");
  right = raw.right;
  right.raw.width = 1300;
  right.raw.cx = 650;
  refused(raw.left, right, "differ in size");
  right = raw.right;
  right.R(0, 0) = 2;
  refused(raw.left, right, "right eye's camera_info: R is not a rotation");
  right = raw.right;
  right.P(2, 2) = 0;
  refused(raw.left, right, "P is not a rectified projection");
}

}  // namespace
}  // namespace rigidcal::vision
