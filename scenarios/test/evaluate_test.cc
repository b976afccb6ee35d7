#include "scenarios/evaluate.h"

#include <gtest/gtest.h>

#include "calib/transform.h"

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

}  // namespace
}  // namespace rigidcal::scenarios
