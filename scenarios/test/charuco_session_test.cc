// The ChArUco session of the practitioner's AX = XB baseline in the rendered cells (the D435's and
// the stereo endoscope's left eye): the target is rendered by MuJoCo as a texture, detected by
// OpenCV 4.6's cv::aruco on the rendered pixels, and each capture's pose X_CT agrees with the
// truth.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <numbers>

#include "calib/metrics.h"
#include "calib/test/testing.h"
#include "scenarios/simulate.h"
#include "sim/simulator.h"
#include "sim/test/mujoco_fixture.h"
#include "vision/charuco_detection.h"
#include "vision/images.h"

namespace rigidcal::scenarios {
namespace {

using namespace sim;  // the simulated cell under test

class CharucoSessionTest : public sim::testing::MujocoTest {};

// What one cell's session must give, noise-free, seed 7: the fewest corners a view may have and
// the largest X_CT error a view may have.
struct SessionBounds {
  size_t min_corners = 0;
  double max_mm = 0, max_deg = 0;
};

// The session of `config` with every noise knob at 0: each view's target detected (in the left
// eye for the stereo endoscope), its corners without a common offset, its pose within `bounds`.
void ExpectTheSessionSeesTheTarget(SimulationConfig config, const SessionBounds& bounds) {
  config.noise = NoiseConfig::Zero();  // exact arms: the camera's true pose is the planned one's
  const std::filesystem::path staging = rigidcal::testing::TestTempPath("staging");
  std::filesystem::remove_all(staging);
  const dataset::Dataset dataset = SimulateDataset(config, 7, staging);
  ASSERT_TRUE(dataset.charuco_target.has_value());
  ASSERT_EQ(dataset.charuco_captures.size(), 15u);
  Simulator simulator(config, 7);
  const std::vector<Eigen::VectorXd> poses = CharucoSessionPoses(simulator);
  ASSERT_EQ(poses.size(), 15u);
  double worst_mm = 0, worst_deg = 0;
  int corners = 0;
  for (size_t j = 0; j < poses.size(); ++j) {
    const dataset::CharucoCapture& capture = dataset.charuco_captures[j];
    const cv::Mat color = vision::ReadColorPng(staging / capture.color_file, *dataset.camera);
    const vision::CharucoDetection detection =
        vision::DetectCharuco(color, *dataset.camera, *dataset.charuco_target);
    ASSERT_TRUE(detection.usable) << capture.color_file << ": " << detection.reason;
    EXPECT_GE(detection.ids.size(), bounds.min_corners) << capture.color_file;
    corners += static_cast<int>(detection.ids.size());
    const Eigen::Isometry3d X_CT_true =
        simulator.TrueCameraPoseAt(poses[j]).inverse() * simulator.true_X_WT();
    const double mm = (detection.X_CT.translation() - X_CT_true.translation()).norm() * 1e3;
    const double deg =
        RotationAngleBetween(detection.X_CT.linear(), X_CT_true.linear()) * 180 / std::numbers::pi;
    Eigen::Vector2d mean_offset = Eigen::Vector2d::Zero();
    for (size_t k = 0; k < detection.ids.size(); ++k) {
      const Eigen::Vector3d p_CQ =
          X_CT_true *
          Eigen::Vector3d(dataset.charuco_target->CornersInTarget().col(detection.ids[k]));
      mean_offset += detection.corners_px.col(static_cast<Eigen::Index>(k)) -
                     ProjectToPixel(*dataset.camera, p_CQ);
    }
    mean_offset /= static_cast<double>(detection.ids.size());
    // The corners carry no common offset (OpenCV 4.6's +0.5 px, vision/charuco_detection.cc): the
    // renderer's pixel centres and the detector's agree.
    EXPECT_LT(mean_offset.norm(), 0.05) << capture.color_file;
    worst_mm = std::max(worst_mm, mm);
    worst_deg = std::max(worst_deg, deg);
    EXPECT_LT(mm, bounds.max_mm) << capture.color_file;
    EXPECT_LT(deg, bounds.max_deg) << capture.color_file;
  }
  std::printf(
      "ChArUco session, noise-free seed 7: %d corners, worst X_CT error %.4f mm, %.4f deg\n",
      corners, worst_mm, worst_deg);
  std::filesystem::remove_all(staging);
}

TEST_F(CharucoSessionTest, TheRenderedTargetIsDetectedWhereItTrulyIs) {
  // The rule keeps the whole target in view; the detector finds most of its 35 corners (a corner
  // needs both its neighbouring markers, and at 0.4 m and up to 45 degrees a 5 x 5 marker's cells
  // are 5 to 7 px: seed 7 loses 1 to 4 corners in 4 of the 15 views). One view's pose from 35
  // corners of a 200 x 150 mm target at 0.3-0.4 m: its tilt is the weak part (a few hundredths of
  // a pixel of corner error, mostly cornerSubPix on the anti-aliased saddles, tilt the pose by
  // hundredths of a degree). Measured, seed 7 noise-free: at most 0.10 mm and 0.064 degrees over
  // the 15 views; bounds at 1.5 times that. A wrong frame convention, a mirrored texture or a
  // misplaced body is off by millimetres or 180 degrees.
  ExpectTheSessionSeesTheTarget(DefaultSimulationConfig(), {30, 0.15, 0.1});
}

// The stereo endoscope's session (models/cell_endoscope.yaml): its 64 x 48 mm target at
// 0.12 m in the left eye, the simulated lab's envelope moved along the shaft to the calibration
// pose's insertion of 0.10 m (scenarios/simulate.cc). Its squares are 69 px and its markers' cells
// 7 px face-on: measured, seed 7 noise-free, every view finds all 35 corners (bound: 33, a corner
// or two lost at the rule's 45 degrees would not be a fault), and the worst view is 0.090 mm and
// 0.104 degrees off (the small target's tilt is the weak part, as the D435's); bounds at 1.5 times.
TEST_F(CharucoSessionTest, TheEndoscopeSeesItsTargetWhereItTrulyIs) {
  ExpectTheSessionSeesTheTarget(
      LoadSimulationConfig(DefaultConfigPath().parent_path() / "cell_endoscope.yaml"),
      {33, 0.135, 0.156});
}

}  // namespace
}  // namespace rigidcal::scenarios
