#include "dataset/calibration_file.h"

#include <gtest/gtest.h>

#include "calib/test/testing.h"
#include "dataset/files.h"

namespace rigidcal::dataset {
namespace {

TEST(CalibrationFileTest, RoundTripKeepsEveryMethodAndItsVerdict) {
  std::mt19937 rng(5);
  CalibrationFile calibration;
  calibration.meta = {{"generator", "test"}, {"revision", "abc"}};
  EstimatesByMethod arm;
  arm.method = "rigidcal";
  arm.by_method.emplace_back(
      "rigidcal",
      Estimate{
          true, "", testing::RandomTransform(rng, 0.3), {{"dots_used", 8}, {"plane_rms_mm", 0.1}}});
  arm.by_method.emplace_back("rigidcal_procrustes", Estimate{false, "collinear", std::nullopt, {}});
  calibration.arms.emplace_back("PSM1", arm);
  EstimatesByMethod camera;
  camera.method = "rigidcal";
  camera.by_method.emplace_back("rigidcal",
                                Estimate{true, "", testing::RandomTransform(rng, 0.3), {}});
  calibration.camera = camera;
  calibration.hand_eye.emplace_back(
      "tsai", Estimate{false, "AX = XB needs at least 3 captures", std::nullopt, {}});
  calibration.hand_eye.emplace_back("rigidcal",
                                    Estimate{true, "", testing::RandomTransform(rng, 0.1), {}});

  const auto file = testing::TestTempPath("calibration.yaml");
  WriteFileAtomically(file, CalibrationYamlText(calibration));
  const CalibrationFile read = ReadCalibrationFile(file);
  ASSERT_EQ(read.arms.size(), 1u);
  const EstimatesByMethod& psm1 = read.arms[0].second;
  ASSERT_NE(psm1.Selected(), nullptr);
  EXPECT_TRUE(
      testing::CompareTransforms(*psm1.Selected()->X, *arm.by_method[0].second.X, 1e-15, 0));
  const Estimate* procrustes = Find(psm1.by_method, "rigidcal_procrustes");
  ASSERT_NE(procrustes, nullptr);
  EXPECT_FALSE(procrustes->usable);
  EXPECT_EQ(procrustes->reason, "collinear");
  ASSERT_EQ(read.hand_eye.size(), 2u);
  EXPECT_EQ(read.hand_eye[0].first, "tsai") << "order of methods is kept";
  EXPECT_FALSE(read.hand_eye[0].second.X.has_value());
  ASSERT_TRUE(read.camera.has_value());
  ASSERT_NE(read.camera->Selected(), nullptr);
  EXPECT_TRUE(testing::CompareTransforms(*read.camera->Selected()->X, *camera.by_method[0].second.X,
                                         1e-15, 0));
  // The file carries the arm's selected X_WB at the top of the arm, as the layout asks.
  EXPECT_NE(ReadTextFile(file).find("PSM1:\n    X_WB:"), std::string::npos) << ReadTextFile(file);
}

// A diagnostic given twice is the writer's bug (its reader refuses the file, and one value would be
// lost): the writer says so instead of writing it.
TEST(CalibrationFileTest, DiagnosticNamedTwiceIsRefusedByTheWriter) {
  CalibrationFile calibration;
  EstimatesByMethod arm;
  arm.method = "rigidcal";
  arm.by_method.emplace_back(
      "rigidcal",
      Estimate{
          true, "", Eigen::Isometry3d::Identity(), {{"plane_rms_mm", 0.1}, {"plane_rms_mm", 0.2}}});
  calibration.arms.emplace_back("PSM1", arm);
  EXPECT_THROW(CalibrationYamlText(calibration), std::logic_error);
}

}  // namespace
}  // namespace rigidcal::dataset
