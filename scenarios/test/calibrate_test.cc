#include "scenarios/calibrate.h"

#include <gtest/gtest.h>

#include "calib/test/testing.h"
#include "scenarios/evaluate.h"
#include "scenarios/synthetic_cell.h"

namespace rigidcal::scenarios {
namespace {

dataset::Dataset ExactDataset() {
  SyntheticCellConfig config;
  config.noise = SyntheticNoise::None();
  return MakeSyntheticDataset(config, 1);
}

TEST(CalibrateTest, ExactDataRecoverEveryTransform) {
  const dataset::Dataset data = ExactDataset();
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  ASSERT_TRUE(outcome.failures.empty()) << outcome.failures.front();
  const std::vector<ErrorRow> rows = EvaluateCalibration(outcome.file, *data.truth);
  int compared = 0;
  for (const ErrorRow& row : rows) {
    // OpenCV's Andreff and Li refuse RCM motions (calib/opencv/test); all others must be exact.
    if (!row.usable) {
      EXPECT_TRUE(row.method == "opencv_andreff" || row.method == "opencv_li") << row.method << ": " << row.reason;
      continue;
    }
    EXPECT_LT(row.rotation_deg, 1e-9 * 180 / 3.14159) << row.transform << " " << row.method;
    EXPECT_LT(row.translation_mm, 1e-9 * 1e3) << row.transform << " " << row.method;
    ++compared;
  }
  // 3 arms x 2 methods, the camera, and 8 hand-eye methods: the paper's chain through each arm
  // method, the project's Tsai-Lenz, and OpenCV's Tsai, Park, Horaud, Daniilidis and Shah.
  EXPECT_EQ(compared, 6 + 1 + 8);
}

TEST(CalibrateTest, NoisyDataCalibrateAndTheSelectedMethodIsReported) {
  const dataset::Dataset data = MakeSyntheticDataset(SyntheticCellConfig{}, 2);
  CalibrateOptions options;
  options.arm_method = kArmMethodProcrustes;
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), options);
  ASSERT_TRUE(outcome.failures.empty()) << outcome.failures.front();
  ASSERT_EQ(outcome.file.arms.size(), 3u);
  EXPECT_EQ(outcome.file.arms[0].second.method, kArmMethodProcrustes);
  EXPECT_EQ(outcome.file.hand_eye.size(), HandEyeMethods().size());
}

TEST(CalibrateTest, CollinearTouchesFailTheCalibrationWithTheArmNamed) {
  dataset::Dataset data = ExactDataset();
  for (dataset::Touch& touch : data.touches) {
    if (touch.arm == "PSM2" && touch.dot > 0) touch.X_BTip.translation() = Eigen::Vector3d(0.01 * touch.dot, 0, 0);
  }
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  ASSERT_EQ(outcome.failures.size(), 1u);
  EXPECT_NE(outcome.failures[0].find("PSM2 (rigidcal): the dot touches are collinear"), std::string::npos)
      << outcome.failures[0];
}

TEST(CalibrateTest, OnlyTheCalibrationCaptureRunsThePaperAndSaysWhyNotTsai) {
  dataset::Dataset data = ExactDataset();
  data.captures.resize(1);
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  EXPECT_TRUE(outcome.failures.empty());
  const dataset::Estimate* tsai = dataset::Find(outcome.file.hand_eye, "tsai");
  ASSERT_NE(tsai, nullptr);
  EXPECT_FALSE(tsai->usable);
  EXPECT_NE(tsai->reason.find("no ECM motions"), std::string::npos);
  const dataset::Estimate* paper = dataset::Find(outcome.file.hand_eye, "rigidcal");
  ASSERT_NE(paper, nullptr);
  EXPECT_TRUE(paper->usable);
}

TEST(CalibrateTest, OneMotionIsTooFewForAxXb) {
  dataset::Dataset data = ExactDataset();
  data.captures.resize(2);
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  ASSERT_EQ(outcome.failures.size(), 1u);
  EXPECT_NE(outcome.failures[0].find("at least 3 captures"), std::string::npos) << outcome.failures[0];
}

TEST(CalibrateTest, ParallelEcmRotationsFailAxXb) {
  SyntheticCellConfig config;
  config.noise = SyntheticNoise::None();
  config.ecm_motions = 1;  // one yaw motion ...
  dataset::Dataset data = MakeSyntheticDataset(config, 1);
  dataset::Capture third = data.captures[1];  // ... and a second about the same axis, further
  third.id = 2;
  const Eigen::Isometry3d motion = data.captures[0].X_BkK.inverse() * data.captures[1].X_BkK;
  third.X_BkK = data.captures[1].X_BkK * motion;
  third.X_CM = (data.truth->X_WB.at("ECM") * third.X_BkK * *data.truth->X_KC).inverse();
  data.captures.push_back(third);
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  ASSERT_EQ(outcome.failures.size(), 1u);
  EXPECT_NE(outcome.failures[0].find("parallel axes"), std::string::npos) << outcome.failures[0];
}

TEST(CalibrateTest, UnknownArmMethodThrows) {
  const dataset::Dataset data = ExactDataset();
  CalibrateOptions options;
  options.arm_method = "kabsch";
  EXPECT_THROW(Calibrate(data, MarkerPosesFromCaptures(data), options), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::scenarios
