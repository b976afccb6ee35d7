#include "scenarios/plausibility.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "calib/test/testing.h"
#include "dataset/files.h"

namespace rigidcal::scenarios {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// The reach bound is the DH table's (PSM 0.2335 m, ECM 0.2557 m) plus the margin, and the message
// names the reading, the arm, the value and the bound.
TEST(PlausibilityTest, ReachIsTheArmsNominalReachPlusTheMargin) {
  const PlausibilityBounds bounds;
  EXPECT_EQ(WhyOutOfReach("PSM1", At(0, 0, -(0.2335 + 0.05 - 1e-6)), "touches.csv:2", bounds), "");
  const std::string psm = WhyOutOfReach("PSM1", At(0, 0, -(0.2335 + 0.05 + 1e-4)),
                                        "touches.csv:2 (PSM1, dot 1)", bounds);
  EXPECT_NE(
      psm.find(
          "touches.csv:2 (PSM1, dot 1): PSM1's tip at (0, 0, -0.2836) m is 0.2836 m from its base"),
      std::string::npos)
      << psm;
  EXPECT_NE(psm.find("reach of 0.2835 m"), std::string::npos) << psm;
  EXPECT_EQ(WhyOutOfReach("ECM", At(0, 0.3, 0), "captures.csv:2", bounds), "");
  const std::string ecm =
      WhyOutOfReach("ECM", At(1000, 0, 0), "captures.csv:3 (capture 1)", bounds);
  EXPECT_NE(ecm.find("captures.csv:3 (capture 1): ECM's tip at (1000, 0, 0) m is 1000 m"),
            std::string::npos)
      << ecm;
  EXPECT_NE(WhyOutOfReach("ECM", At(1e300, 0, 0), "c", bounds).find("1e+300 m from its base"),
            std::string::npos);
  Eigen::Isometry3d not_finite = At(0, 0, 0.1);
  not_finite.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_NE(WhyOutOfReach("PSM2", not_finite, "t", bounds).find("PSM2's reading is not finite"),
            std::string::npos);
  EXPECT_THROW(WhyOutOfReach("PSM3", At(0, 0, 0), "t", bounds), std::invalid_argument);
  PlausibilityBounds wide;
  wide.reach_margin_m = 1.0;
  EXPECT_EQ(WhyOutOfReach("ECM", At(1.2, 0, 0), "c", wide), "");
}

TEST(PlausibilityTest, AdapterAndCameraOffsetsAreBoundedByTheirLengths) {
  const PlausibilityBounds bounds;
  EXPECT_EQ(WhyAdapterImplausible(At(0, 0, 0.03), bounds), "");
  const std::string adapter = WhyAdapterImplausible(At(0, 0, 1.03), bounds);
  EXPECT_NE(adapter.find("1.03 m from the ECM tip"), std::string::npos) << adapter;
  EXPECT_NE(adapter.find("max_adapter_offset_m 0.1 m"), std::string::npos) << adapter;
  EXPECT_EQ(WhyCameraOffsetImplausible(At(0.1, 0, -0.12), bounds), "");
  const std::string camera = WhyCameraOffsetImplausible(At(-1000, 0, 0), bounds);
  EXPECT_NE(camera.find("X_KC puts the camera 1000 m from the ECM tip"), std::string::npos)
      << camera;
  Eigen::Isometry3d nan = At(0, 0, 0);
  nan.linear()(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(WhyCameraOffsetImplausible(nan, bounds), "X_KC is not finite");
}

TEST(PlausibilityTest, HandEyeResidualsMustBeFiniteAndWithinTheirBounds) {
  const PlausibilityBounds bounds;
  const double deg = std::numbers::pi / 180;
  EXPECT_EQ(WhyHandEyeResidualsImplausible(0.5 * deg, 0.003, bounds), "");
  EXPECT_NE(
      WhyHandEyeResidualsImplausible(0.5 * deg, std::numeric_limits<double>::infinity(), bounds)
          .find("does not fit the motions: RMS residual 0.5 degrees and inf mm"),
      std::string::npos);
  EXPECT_NE(WhyHandEyeResidualsImplausible(std::numeric_limits<double>::quiet_NaN(), 0.001, bounds),
            "");
  EXPECT_NE(WhyHandEyeResidualsImplausible(bounds.max_hand_eye_rotation_residual_rad * 1.01, 0.001,
                                           bounds),
            "");
  EXPECT_NE(WhyHandEyeResidualsImplausible(
                0.1 * deg, bounds.max_hand_eye_translation_residual_m * 1.01, bounds),
            "");
}

// The layout bound: layout_rms_factor times the Fitzpatrick-West FRE sqrt(1 - 2/N) FLE for the RMS,
// layout_max_factor times FLE for one dot; FLE the larger of the stated and the assumed touch error.
TEST(PlausibilityTest, LayoutBoundIsTheExpectedFreTimesItsFactor) {
  const PlausibilityBounds bounds;
  EXPECT_DOUBLE_EQ(LayoutTouchError_m(std::nullopt, bounds), 2.72e-3);
  EXPECT_DOUBLE_EQ(LayoutTouchError_m(0.5e-3, bounds), 2.72e-3);
  EXPECT_DOUBLE_EQ(LayoutTouchError_m(4e-3, bounds), 4e-3);
  const double fle_m = 2.72e-3;
  const double max_rms_m = 3 * std::sqrt(1 - 2.0 / 8) * fle_m;  // 7.07 mm
  EXPECT_EQ(WhyLayoutImplausible(max_rms_m * 0.999, 4 * fle_m * 0.999, 8, fle_m, bounds), "");
  const std::string rms = WhyLayoutImplausible(max_rms_m * 1.001, 0.001, 8, fle_m, bounds);
  EXPECT_NE(rms.find("against at most 7.067 mm and 10.88 mm for a touch error of 2.72 mm"),
            std::string::npos)
      << rms;
  EXPECT_NE(WhyLayoutImplausible(0.001, 4 * fle_m * 1.001, 8, fle_m, bounds), "");
  EXPECT_NE(WhyLayoutImplausible(std::numeric_limits<double>::quiet_NaN(), 0, 8, fle_m, bounds),
            "");
  EXPECT_THROW(WhyLayoutImplausible(0, 0, 2, fle_m, bounds), std::invalid_argument);
}

// The documented defaults file (models/plausibility.yaml) reads back as the compiled defaults, so
// that the two cannot drift apart; a file with some keys keeps the others' defaults.
TEST(PlausibilityTest, TheDefaultsFileIsTheCompiledDefaults) {
  const PlausibilityBounds file =
      ReadPlausibilityBounds(fs::path(RIGIDCAL_SOURCE_DIR) / "models/plausibility.yaml");
  const dataset::Provenance expected = PlausibilityMeta(PlausibilityBounds{});
  const dataset::Provenance read = PlausibilityMeta(file);
  ASSERT_EQ(read.size(), expected.size());
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].first, expected[i].first);
    EXPECT_DOUBLE_EQ(std::stod(read[i].second), std::stod(expected[i].second)) << read[i].first;
  }
  const fs::path some = testing::TestTempPath("some.yaml");
  dataset::WriteFileAtomically(
      some,
      "plausibility:\n  max_adapter_offset_m: 0.2\n  max_hand_eye_rotation_residual_deg: 5\n");
  const PlausibilityBounds partial = ReadPlausibilityBounds(some);
  EXPECT_DOUBLE_EQ(partial.max_adapter_offset_m, 0.2);
  EXPECT_NEAR(partial.max_hand_eye_rotation_residual_rad, 5 * std::numbers::pi / 180, 1e-15);
  EXPECT_DOUBLE_EQ(partial.max_camera_offset_m, PlausibilityBounds{}.max_camera_offset_m);
}

TEST(PlausibilityTest, BadBoundsFilesAreRefusedWithTheLine) {
  const fs::path file = testing::TestTempPath("bad.yaml");
  auto message = [&](const std::string& text) {
    dataset::WriteFileAtomically(file, text);
    try {
      ReadPlausibilityBounds(file);
    } catch (const dataset::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("plausibility:\n  max_adaptor_offset_m: 0.2\n").find("max_adaptor_offset_m"),
            std::string::npos);
  EXPECT_NE(message("plausibility:\n  reach_margin_m: -1\n")
                .find(":2: plausibility.reach_margin_m: must be positive"),
            std::string::npos)
      << message("plausibility:\n  reach_margin_m: -1\n");
  EXPECT_NE(message("plausibility:\n  reach_margin_m: 0\n").find("must be positive"),
            std::string::npos);
  EXPECT_NE(message("plausibility:\n  touch_error_m: .inf\n").find("not a finite number"),
            std::string::npos);
  EXPECT_NE(message("reach_margin_m: 0.1\n").find("missing key 'plausibility'"), std::string::npos);
  EXPECT_NE(message("plausibility: {}\nother: 1\n").find("other"), std::string::npos);
  EXPECT_NE(message("plausibility: 3\n").find("expected a map"), std::string::npos);
}

}  // namespace
}  // namespace rigidcal::scenarios
