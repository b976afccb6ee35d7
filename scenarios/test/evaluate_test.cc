#include "scenarios/evaluate.h"

#include <gtest/gtest.h>

#include "calib/test/testing.h"
#include "calib/transform.h"
#include "dataset/calibration_file.h"
#include "dataset/files.h"
#include "scenarios/calibrate.h"
#include "scenarios/synthetic_cell.h"

namespace rigidcal::scenarios {
namespace {

TEST(EvaluateTest, AKnownMiscalibrationIsReportedExactly) {
  // PSM1's base estimated 3 mm off in x and turned by 2 degrees: the table must say 3 mm and 2
  // degrees.
  const Eigen::Isometry3d X_WB_truth = MakeTransform(Eigen::Matrix3d::Identity(), {0.1, 0.2, 0.3});
  Eigen::Isometry3d X_WB_estimate = X_WB_truth;
  X_WB_estimate.translation().x() += 0.003;
  X_WB_estimate.linear() =
      Eigen::AngleAxisd(2 * 3.14159265358979323846 / 180, Eigen::Vector3d::UnitY())
          .toRotationMatrix();
  dataset::CalibrationFile calibration;
  dataset::EstimatesByMethod arm;
  arm.method = "rigidcal";
  arm.by_method.emplace_back("rigidcal", dataset::Estimate{true, "", X_WB_estimate, {}});
  arm.by_method.emplace_back("rigidcal_procrustes",
                             dataset::Estimate{false, "collinear", std::nullopt, {}});
  calibration.arms.emplace_back("PSM1", arm);
  dataset::Truth truth;
  truth.X_WB["PSM1"] = X_WB_truth;
  const std::vector<ErrorRow> rows = EvaluateCalibration(calibration, truth);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(rows[0].translation_mm, 3.0, 1e-9);
  EXPECT_NEAR(rows[0].rotation_deg, 2.0, 1e-9);
  EXPECT_FALSE(rows[1].usable);
  const std::string table = FormatErrorTable(rows);
  EXPECT_NE(table.find("unusable  collinear"), std::string::npos) << table;
  const nlohmann::json json = ErrorsJson(rows, {{"seed", "1"}});
  EXPECT_EQ(json["errors"][0]["translation_mm"].get<double>(), rows[0].translation_mm);
  EXPECT_EQ(json["errors"][1]["reason"], "collinear");
  EXPECT_EQ(json["meta"]["seed"], "1");
}

// Without a truth (FlagDisagreements, docs/plausibility.md). The stand-in cell with its default
// noise: nothing is flagged, over many seeds.
TEST(EvaluateTest, AgreeingEstimatesAreNotFlagged) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const dataset::Dataset data = MakeSyntheticDataset(SyntheticCellConfig{}, seed);
    const dataset::CalibrationFile file = Calibrate(data, MarkerPosesFromCaptures(data), {}).file;
    const std::vector<std::string> flags =
        FlagDisagreements(file, CompareWithSelected(file, data.board));
    EXPECT_TRUE(flags.empty()) << "seed " << seed << ": " << flags.front();
  }
}

dataset::Estimate* Mutable(dataset::Named<dataset::Estimate>& named, const std::string& key) {
  for (auto& [name, estimate] : named) {
    if (name == key) return &estimate;
  }
  return nullptr;
}

// Each kind of disagreement with its bound: Tsai-Lenz 1 m off the chain against
// the fixed hand-eye bound, PSM1's all-dots registration turned by 2 degrees about its base's z
// against 3 times the predicted errors, a second camera registration 3 cm off against the fixed
// camera bound. All survive the calibration file's round trip (diagnostics read back as text).
TEST(EvaluateTest, DisagreementsBeyondTheirBoundsAreFlaggedWithTheBound) {
  const dataset::Dataset data = MakeSyntheticDataset(SyntheticCellConfig{}, 5);
  dataset::CalibrationFile file = Calibrate(data, MarkerPosesFromCaptures(data), {}).file;
  Mutable(file.hand_eye, "tsai")->X->translation().x() += 1.0;
  for (auto& [arm, estimates] : file.arms) {
    if (arm != "PSM1") continue;
    dataset::Estimate* all_dots = Mutable(estimates.by_method, kArmMethodProcrustes);
    all_dots->X->linear() =
        all_dots->X->linear() *
        Eigen::AngleAxisd(2 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  dataset::Estimate second_camera = *file.camera->Selected();
  second_camera.X->translation().z() += 0.03;
  file.camera->by_method.emplace_back(kCameraMethodColourRange, second_camera);
  const std::filesystem::path path = testing::TestTempPath("flagged.yaml");
  dataset::WriteFileAtomically(path, dataset::CalibrationYamlText(file));
  for (const dataset::CalibrationFile& calibration : {file, dataset::ReadCalibrationFile(path)}) {
    const std::vector<std::string> flags =
        FlagDisagreements(calibration, CompareWithSelected(calibration, data.board));
    ASSERT_EQ(flags.size(), 3u);
    EXPECT_EQ(
        flags[0].find("PSM1.X_WB rigidcal_procrustes disagrees with the selected rigidcal by"), 0u)
        << flags[0];
    EXPECT_NE(flags[0].find("3 times the predicted errors in quadrature"), std::string::npos)
        << flags[0];
    EXPECT_EQ(
        flags[1].find(
            "camera.X_WC rigidcal_colour_range disagrees with the selected rigidcal by 30 mm"),
        0u)
        << flags[1];
    EXPECT_NE(flags[1].find("beyond 25 mm (plausibility.max_camera_disagreement_m"),
              std::string::npos)
        << flags[1];
    EXPECT_EQ(flags[2].find("hand_eye.X_KC tsai disagrees with the selected rigidcal by"), 0u)
        << flags[2];
    EXPECT_NE(flags[2].find("beyond 100 mm (plausibility.max_hand_eye_disagreement_m"),
              std::string::npos)
        << flags[2];
  }
  // Wider bounds accept the same file.
  PlausibilityBounds wide;
  wide.disagreement_factor = 100;
  wide.max_camera_disagreement_m = 0.05;
  wide.max_hand_eye_disagreement_m = 2;
  EXPECT_TRUE(FlagDisagreements(file, CompareWithSelected(file, data.board), wide).empty());
}

}  // namespace
}  // namespace rigidcal::scenarios
