#include "scenarios/export.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include "calib/test/testing.h"
#include "calib/transform.h"
#include "scenarios/calibrate.h"
#include "scenarios/synthetic_cell.h"

namespace rigidcal::scenarios {
namespace {

dataset::CalibrationFile ExactCalibration() {
  SyntheticCellConfig config;
  config.noise = SyntheticNoise::None();
  const dataset::Dataset data = MakeSyntheticDataset(config, 1);
  return Calibrate(data, MarkerPosesFromCaptures(data), {}).file;
}

Eigen::Isometry3d MatrixFromJson(const nlohmann::json& rows) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M(r, c) = rows[static_cast<size_t>(r)][static_cast<size_t>(c)].get<double>();
  return TransformFromMatrix(M);
}

TEST(ExportTest, DvrkJsonCarriesEachBaseFrameInBothKeyStyles) {
  const dataset::CalibrationFile calibration = ExactCalibration();
  for (const auto& [format, frame_key, reference_key] :
       {std::tuple{"dvrk-2.4", "base_frame", "reference_frame"}, std::tuple{"dvrk-2.3", "base-frame", "reference-frame"}}) {
    ExportOptions options;
    options.format = format;
    options.reference_frame_name = "world";
    const nlohmann::json json = nlohmann::json::parse(ExportCalibration(calibration, options));
    ASSERT_EQ(json["arms"].size(), 3u);
    EXPECT_EQ(json["arms"][0]["name"], "PSM1");
    EXPECT_EQ(json["arms"][0][frame_key][reference_key], "world");
    EXPECT_TRUE(testing::CompareTransforms(MatrixFromJson(json["arms"][0][frame_key]["transform"]),
                                           *calibration.arms[0].second.Selected()->X, 1e-15, 1e-15));
  }
}

TEST(ExportTest, RelativeToTheEcmComposesWithTheEcmBase) {
  const dataset::CalibrationFile calibration = ExactCalibration();
  ExportOptions options;
  options.format = "suj-fixed";
  options.reference = ExportReference::kEcm;
  const nlohmann::json json = nlohmann::json::parse(ExportCalibration(calibration, options));
  ASSERT_EQ(json["arms"].size(), 2u) << "the ECM is the reference, not an entry";
  const Eigen::Isometry3d X_WBk = *dataset::Find(calibration.arms, "ECM")->Selected()->X;
  const Eigen::Isometry3d X_WB1 = *dataset::Find(calibration.arms, "PSM1")->Selected()->X;
  EXPECT_TRUE(testing::CompareTransforms(MatrixFromJson(json["arms"][0]["measured_cp"]), X_WBk.inverse() * X_WB1, 1e-12, 1e-12));
}

TEST(ExportTest, EasyHandeyeHasTheCameraOnTheEcmTip) {
  const dataset::CalibrationFile calibration = ExactCalibration();
  ExportOptions options;
  options.format = "easy-handeye";
  const YAML::Node yaml = YAML::Load(ExportCalibration(calibration, options));
  EXPECT_TRUE(yaml["parameters"]["eye_on_hand"].as<bool>());
  const YAML::Node t = yaml["transformation"];
  const Eigen::Isometry3d X_KC = TransformFromXyzw(
      {t["x"].as<double>(), t["y"].as<double>(), t["z"].as<double>()},
      {t["qx"].as<double>(), t["qy"].as<double>(), t["qz"].as<double>(), t["qw"].as<double>()});
  EXPECT_TRUE(testing::CompareTransforms(X_KC, *dataset::Find(calibration.hand_eye, "rigidcal")->X, 1e-15, 1e-15));
  options.hand_eye_method = "opencv_li";  // refused on RCM motions by OpenCV 4.6
  EXPECT_THROW(ExportCalibration(calibration, options), std::invalid_argument);
}

TEST(ExportTest, CameraInfoNeedsIntrinsicsAndWritesKRowMajor) {
  ExportOptions options;
  options.format = "camera-info";
  EXPECT_THROW(ExportCalibration({}, options), std::invalid_argument);
  CameraIntrinsics camera;
  camera.width = 1280;
  camera.height = 720;
  camera.fx = 920;
  camera.fy = 921;
  camera.cx = 640;
  camera.cy = 360;
  options.camera = camera;
  const YAML::Node yaml = YAML::Load(ExportCalibration({}, options));
  EXPECT_EQ(yaml["K"][4].as<double>(), 921);
  EXPECT_EQ(yaml["K"][2].as<double>(), 640);
  EXPECT_EQ(yaml["P"].size(), 12u);
  EXPECT_EQ(yaml["D"].size(), 5u);
}

TEST(ExportTest, UnknownFormatIsRefused) {
  ExportOptions options;
  options.format = "urdf";
  EXPECT_THROW(ExportCalibration({}, options), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::scenarios
