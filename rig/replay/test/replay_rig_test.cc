#include "rig/replay/replay_rig.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "calib/test/testing.h"
#include "rig/touching.h"

namespace rigidcal::rig {
namespace {

using rigidcal::testing::CompareTransforms;

// A small recording: 3 arms touching 3 dots and above, 3 captures with 4 x 3 images.
dataset::Dataset Recording(std::mt19937& rng) {
  dataset::Dataset recording;
  recording.folder = std::filesystem::temp_directory_path() / "rigidcal_replay_test";
  std::filesystem::create_directories(recording.folder / "images");
  recording.arms = {"PSM1", "PSM2", "ECM"};
  for (const std::string& arm : recording.arms) {
    for (int dot : {1, 2, 3, 0}) {
      recording.touches.push_back({arm, dot, rigidcal::testing::RandomTransform(rng, 0.2), 0});
    }
  }
  CameraIntrinsics camera;
  camera.width = 4, camera.height = 3, camera.fx = camera.fy = 5, camera.cx = 1.5, camera.cy = 1;
  recording.camera = camera;
  for (int id = 0; id < 3; ++id) {
    dataset::Capture capture;
    capture.id = id;
    capture.X_BkK = rigidcal::testing::RandomTransform(rng, 0.2);
    capture.color_file = "images/color_" + std::to_string(id) + ".png";
    capture.depth_file = "images/depth_" + std::to_string(id) + ".png";
    cv::imwrite((recording.folder / capture.color_file).string(),
                cv::Mat(3, 4, CV_8UC3, cv::Scalar(10 * id, 20, 30)));  // BGR in the file's order
    cv::imwrite((recording.folder / capture.depth_file).string(),
                cv::Mat(3, 4, CV_16UC1, cv::Scalar(370 + id)));
    recording.captures.push_back(capture);
  }
  return recording;
}

TEST(ReplayRigTest, TheTouchingProcedureReplaysTheRecording) {
  std::mt19937 rng(4);
  const dataset::Dataset recording = Recording(rng);
  ReplayRig rig(recording);
  ReplayOperator touch_operator(rig);
  TouchingPlan plan;
  plan.dot_count = 3;
  plan.ecm_calibration_jp = Eigen::VectorXd::Zero(4);
  plan.ecm_further_jp = {Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(4)};
  const TouchingRecord record = RunTouchingProcedure(rig, touch_operator, plan);
  ASSERT_EQ(record.touches.size(), recording.touches.size());
  for (size_t i = 0; i < record.touches.size(); ++i) {
    EXPECT_EQ(record.touches[i].arm, recording.touches[i].arm);
    EXPECT_EQ(record.touches[i].target.dot, recording.touches[i].dot);
    EXPECT_TRUE(
        CompareTransforms(record.touches[i].measured_cp.X_BTip, recording.touches[i].X_BTip, 0, 0));
  }
  ASSERT_EQ(record.captures.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(CompareTransforms(record.captures[k].ecm_measured_cp.X_BTip,
                                  recording.captures[k].X_BkK, 0, 0));
    EXPECT_EQ(record.captures[k].frame.depth_mm.at(5), 370 + k);
    EXPECT_EQ(record.captures[k].frame.rgb.at(2), 10 * k) << "rgb order: blue of the BGR file last";
  }
  // A fourth ECM pose is not in the recording.
  EXPECT_THROW(rig.arm("ECM").move_jp(Eigen::VectorXd::Zero(4)), UnreachableError);
}

}  // namespace
}  // namespace rigidcal::rig
