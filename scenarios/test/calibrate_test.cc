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
      EXPECT_TRUE(row.method == "opencv_andreff" || row.method == "opencv_li")
          << row.method << ": " << row.reason;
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
    if (touch.arm == "PSM2" && touch.dot > 0)
      touch.X_BTip.translation() = Eigen::Vector3d(0.01 * touch.dot, 0, 0);
  }
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  ASSERT_EQ(outcome.failures.size(), 1u);
  EXPECT_NE(outcome.failures[0].find("PSM2 (rigidcal): the dot touches are collinear"),
            std::string::npos)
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
  EXPECT_NE(outcome.failures[0].find("at least 3 captures"), std::string::npos)
      << outcome.failures[0];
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

// The plausibility gates (docs/plausibility.md). Every reading beyond its arm's reach is a failure
// of its own, naming it, and what is built on it is unusable: here a PSM1 touch and a further
// capture's ECM reading, so PSM1's registrations and the AX = XB methods; the paper's chain, which
// uses capture 0 only, stays usable.
TEST(CalibrateTest, ReadingsOutOfReachAreEachAFailureNamingTheReading) {
  dataset::Dataset data = ExactDataset();
  for (dataset::Touch& touch : data.touches) {
    if (touch.arm == "PSM1" && touch.dot == 2)
      touch.X_BTip.translation() = Eigen::Vector3d(0, 0, -0.5);
  }
  data.captures[2].X_BkK.translation() = Eigen::Vector3d(1000, 0, 0);
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  ASSERT_EQ(outcome.failures.size(), 2u) << "one per reading, no other";
  EXPECT_NE(outcome.failures[0].find(
                "touches.csv (PSM1, dot 2): PSM1's tip at (0, 0, -0.5) m is 0.5 m from its base"),
            std::string::npos)
      << outcome.failures[0];
  EXPECT_NE(outcome.failures[1].find("captures.csv (capture 2): ECM's tip at (1000, 0, 0) m"),
            std::string::npos)
      << outcome.failures[1];
  for (const auto& [method, estimate] : outcome.file.arms[0].second.by_method) {
    EXPECT_FALSE(estimate.usable) << method;
    EXPECT_NE(estimate.reason.find("out of the arm's reach"), std::string::npos) << estimate.reason;
  }
  const dataset::Estimate* tsai = dataset::Find(outcome.file.hand_eye, "tsai");
  EXPECT_FALSE(tsai->usable);
  EXPECT_NE(tsai->reason.find("capture 2"), std::string::npos) << tsai->reason;
  EXPECT_TRUE(dataset::Find(outcome.file.hand_eye, "rigidcal")->usable);
}

TEST(CalibrateTest, TheCalibrationCaptureOutOfReachRefusesThePapersChain) {
  dataset::Dataset data = ExactDataset();
  data.captures[0].X_BkK.translation() = Eigen::Vector3d(1e300, 0, 0);
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  ASSERT_EQ(outcome.failures.size(), 1u);
  EXPECT_NE(outcome.failures[0].find("1e+300 m from its base"), std::string::npos)
      << outcome.failures[0];
  for (const auto& [method, estimate] : outcome.file.hand_eye)
    EXPECT_FALSE(estimate.usable) << method;
}

// An adapter offset beyond its bound is a failure naming dataset.yaml's key, and the ECM's
// registrations (built through it) are unusable, so is the paper's chain.
TEST(CalibrateTest, AnAdapterOffsetBeyondItsBoundRefusesTheEcm) {
  dataset::Dataset data = ExactDataset();
  data.X_KA.translation() = Eigen::Vector3d(0, 0, 1.03);
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  ASSERT_EQ(outcome.failures.size(), 1u);
  EXPECT_NE(outcome.failures[0].find(
                "dataset.yaml ecm_adapter.X_KA: the ECM adapter tip is 1.03 m from the ECM tip"),
            std::string::npos)
      << outcome.failures[0];
  EXPECT_FALSE(dataset::Find(outcome.file.arms, "ECM")->Selected()->usable);
  EXPECT_FALSE(dataset::Find(outcome.file.hand_eye, "rigidcal")->usable);
  EXPECT_TRUE(dataset::Find(outcome.file.arms, "PSM1")->Selected()->usable);
}

// One touch 3 cm off (within reach, in the dot order) does not fit the layout: both of the arm's
// registrations are unusable. With a stated touch error that large, it would fit, and does.
TEST(CalibrateTest, TouchesThatDoNotFitTheLayoutRefuseTheArm) {
  dataset::Dataset data = MakeSyntheticDataset(SyntheticCellConfig{}, 2);
  for (dataset::Touch& touch : data.touches) {
    if (touch.arm == "PSM2" && touch.dot == 5) touch.X_BTip.translation().x() += 0.03;
  }
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  ASSERT_EQ(outcome.failures.size(), 1u);
  EXPECT_NE(outcome.failures[0].find("PSM2 (rigidcal): the touches do not fit the board's layout"),
            std::string::npos)
      << outcome.failures[0];
  for (const auto& [method, estimate] : dataset::Find(outcome.file.arms, "PSM2")->by_method) {
    EXPECT_FALSE(estimate.usable) << method;
  }
  for (auto& [key, value] : data.provenance) {
    if (key == kTouchFleKey) value = "0.03";
  }
  EXPECT_TRUE(Calibrate(data, MarkerPosesFromCaptures(data), {}).failures.empty());
}

// A capture whose ECM reading is 10 cm off (within reach): the AX = XB solutions do not fit the
// motions and are unusable; the paper's chain (capture 0) is not affected, nor the verdict.
TEST(CalibrateTest, AxXbSolutionsThatDoNotFitTheirMotionsAreUnusable) {
  dataset::Dataset data = ExactDataset();
  data.captures[3].X_BkK.translation().x() += 0.1;
  const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
  EXPECT_TRUE(outcome.failures.empty()) << outcome.failures.front();
  const dataset::Estimate* tsai = dataset::Find(outcome.file.hand_eye, "tsai");
  EXPECT_FALSE(tsai->usable);
  EXPECT_NE(tsai->reason.find("does not fit the motions"), std::string::npos) << tsai->reason;
  EXPECT_FALSE(tsai->X.has_value());
  for (const auto& [method, estimate] : outcome.file.hand_eye) {
    if (method != "rigidcal" && method != "rigidcal_procrustes") {
      EXPECT_FALSE(estimate.usable) << method;
    }
  }
  EXPECT_TRUE(dataset::Find(outcome.file.hand_eye, "rigidcal")->usable);
}

// A camera bound below the stand-in cell's mount (0.152 m from the tip) refuses every hand-eye estimate,
// and the selected chain's refusal is a failure.
TEST(CalibrateTest, ACameraOffsetBeyondItsBoundRefusesTheHandEye) {
  const dataset::Dataset data = ExactDataset();
  CalibrateOptions options;
  options.plausibility.max_camera_offset_m = 0.1;
  for (const char* arm_method : {kArmMethodDotOne, kArmMethodProcrustes}) {
    options.arm_method = arm_method;
    const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), options);
    ASSERT_EQ(outcome.failures.size(), 1u);
    EXPECT_EQ(outcome.failures[0].find(std::string("hand-eye (") + arm_method +
                                       "): X_KC puts the camera 0.1521 m"),
              0u)
        << outcome.failures[0];
    for (const auto& [method, estimate] : outcome.file.hand_eye) {
      EXPECT_FALSE(estimate.usable) << method;
    }
  }
}

// The gates accept what they must: the stand-in cell with its default noise over many seeds
// (no failure, no estimate refused by a gate), and the bounds are recorded in the result's meta.
TEST(CalibrateTest, NoisyCellsPassEveryGate) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const dataset::Dataset data = MakeSyntheticDataset(SyntheticCellConfig{}, seed);
    const CalibrationOutcome outcome = Calibrate(data, MarkerPosesFromCaptures(data), {});
    ASSERT_TRUE(outcome.failures.empty()) << "seed " << seed << ": " << outcome.failures.front();
    for (const auto& [method, estimate] : outcome.file.hand_eye) {
      EXPECT_EQ(estimate.reason.find("plausibility"), std::string::npos)
          << seed << " " << method << ": " << estimate.reason;
    }
    if (seed == 1) {
      int bounds = 0;
      for (const auto& [key, value] : outcome.file.meta)
        bounds += key.rfind("plausibility.", 0) == 0;
      EXPECT_EQ(bounds, 11);
    }
  }
}

TEST(CalibrateTest, UnknownArmMethodThrows) {
  const dataset::Dataset data = ExactDataset();
  CalibrateOptions options;
  options.arm_method = "kabsch";
  EXPECT_THROW(Calibrate(data, MarkerPosesFromCaptures(data), options), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::scenarios
