// A stereo capture's camera measurements (scenarios/stereo_calibrate.h) on pairs drawn by the
// stand-in renderer (vision/test/synthetic_rgbd.h): what each camera method refuses, and why.

#include "scenarios/stereo_calibrate.h"

#include <gtest/gtest.h>

#include <numbers>

#include "calib/test/testing.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::scenarios {
namespace {

using rigidcal::testing::EndoscopeBoard;
using rigidcal::testing::EndoscopeMarkerAt120mm;
using rigidcal::testing::XiScope;

dataset::Dataset StereoDataset() {
  const RectifiedStereo stereo = XiScope();
  dataset::Dataset dataset;
  dataset.board = EndoscopeBoard();
  dataset.camera = stereo.left;
  dataset::StereoRight right;
  right.camera = stereo.left;
  right.camera.cx = stereo.right_cx_px;
  right.baseline_m = stereo.baseline_m;
  dataset.camera_right = right;
  return dataset;
}

StereoCaptureMeasurements Measure(const Eigen::Isometry3d& X_CM) {
  vision::testing::SyntheticBoardOptions options;
  options.board_size_m = 0.1;
  const vision::testing::StereoPairImages pair =
      vision::testing::RenderStereoBoard(EndoscopeBoard(), XiScope(), X_CM, options);
  dataset::Capture capture;
  capture.color_file = "left/0.png";
  capture.right_file = "right/0.png";
  return MeasureStereoCapture(StereoDataset(), capture, pair.left_rgb8, pair.right_rgb8);
}

// Face-on, one image cannot tell the marker's tilt from its mirror's: the left eye's method
// refuses, saying so; the methods that see both eyes measure it, and the AX = XB baselines keep
// the one-image pose under the RGB-D camera's checks (which have no mirror rule).
TEST(MeasureStereoCapture, TheLeftEyeRefusesAFaceOnMarkerTheStereoMethodsDoNot) {
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
  X_CM.linear() = (Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()))
                      .toRotationMatrix();
  X_CM.translation() = Eigen::Vector3d(0, 0, 0.12);
  const StereoCaptureMeasurements m = Measure(X_CM);
  EXPECT_FALSE(m.left.X_CM.has_value());
  EXPECT_NE(m.left.reason.find("cannot tell the marker's tilt from its mirror's"),
            std::string::npos)
      << m.left.reason;
  EXPECT_NE(m.left.reason.find("left/0.png"), std::string::npos) << m.left.reason;
  EXPECT_TRUE(m.colour_only_X_CM.has_value());
  EXPECT_TRUE(m.pair.X_CM.has_value()) << m.pair.reason;
  EXPECT_TRUE(m.joint.X_CM.has_value()) << m.joint.reason;
}

// Tilted 15 degrees, the left eye's pose is every method's.
TEST(MeasureStereoCapture, EveryMethodMeasuresATiltedMarker) {
  const StereoCaptureMeasurements m = Measure(EndoscopeMarkerAt120mm());
  ASSERT_TRUE(m.left.X_CM.has_value()) << m.left.reason;
  ASSERT_TRUE(m.colour_only_X_CM.has_value());
  EXPECT_TRUE(m.left.X_CM->isApprox(*m.colour_only_X_CM));
  EXPECT_TRUE(m.pair.X_CM.has_value()) << m.pair.reason;
  EXPECT_TRUE(m.joint.X_CM.has_value()) << m.joint.reason;
}

}  // namespace
}  // namespace rigidcal::scenarios
