#include "sim/config.h"

#include <gtest/gtest.h>

#include <fstream>

namespace rigidcal::sim {
namespace {

std::filesystem::path WriteFile(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << text;
  return file;
}

TEST(ConfigTest, TheDocumentedFileHoldsTheCompiledDefaults) {
  const SimulationConfig from_file = LoadSimulationConfig(DefaultConfigPath());
  EXPECT_EQ(SimulationConfigYaml(from_file), SimulationConfigYaml(DefaultSimulationConfig()));
}

TEST(ConfigTest, TextRoundTrips) {
  SimulationConfig config = DefaultSimulationConfig();
  config.noise.depth_subpixel = 0.05;
  config.camera.width = 640;
  config.cell.arms["PSM1"].p_WB.x() = 0.01;
  config.procedure.charuco_reference_jp = Eigen::Vector4d(0, 0, 0.01, 0);  // written only when set
  const std::filesystem::path file =
      WriteFile("rigidcal_config_round_trip.yaml", SimulationConfigYaml(config));
  const SimulationConfig read = LoadSimulationConfig(file);
  EXPECT_EQ(SimulationConfigYaml(read), SimulationConfigYaml(config));
  ASSERT_TRUE(read.procedure.charuco_reference_jp.has_value());
  EXPECT_EQ(read.procedure.CharucoReferenceJp()[2], 0.01);
}

// The board's ChArUco patch (calib/board.h): its keys written only with it, read back; refused
// for the RGB-D camera, whose methods read the single marker, naming the key.
TEST(ConfigTest, TheBoardsPatchRoundTripsAndNeedsTheStereoCamera) {
  EXPECT_EQ(SimulationConfigYaml(DefaultSimulationConfig()).find("pattern"), std::string::npos);
  SimulationConfig config =
      LoadSimulationConfig(DefaultConfigPath().parent_path() / "cell_endoscope.yaml");
  config.cell.board.pattern = BoardPattern::kCharuco;
  config.cell.board.marker_size_m = 0.03;
  config.cell.board.charuco_squares = 5;
  config.cell.board.charuco_marker_size_m = 0.0045;
  const SimulationConfig read =
      LoadSimulationConfig(WriteFile("rigidcal_config_patch.yaml", SimulationConfigYaml(config)));
  EXPECT_EQ(SimulationConfigYaml(read), SimulationConfigYaml(config));
  EXPECT_EQ(read.cell.board.pattern, BoardPattern::kCharuco);
  EXPECT_EQ(read.cell.board.charuco_squares, 5);
  try {
    LoadSimulationConfig(WriteFile("rigidcal_config_patch_d435.yaml",
                                   "cell: {board: {pattern: charuco, marker_size_m: 0.03}}\n"));
    FAIL() << "a patch for the D435 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.model"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadSimulationConfig(WriteFile("rigidcal_config_patch_name.yaml",
                                              "cell: {board: {pattern: chessboard}}\n")),
               ConfigError);
}

TEST(ConfigTest, UnknownKeysAndBadValuesAreRefusedWithFileAndKey) {
  const std::filesystem::path file =
      WriteFile("rigidcal_config_unknown.yaml", "noise:\n  depth_subpixle: 0.1\n");
  try {
    LoadSimulationConfig(file);
    FAIL() << "a misspelt key was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("noise.depth_subpixle"), std::string::npos) << what;
  }
  EXPECT_THROW(
      LoadSimulationConfig(WriteFile("rigidcal_config_neg.yaml", "noise: {joint_noise_rad: -1}\n")),
      ConfigError);
  EXPECT_THROW(
      LoadSimulationConfig(WriteFile("rigidcal_config_arm.yaml", "cell: {arms: {PSM3: {}}}\n")),
      ConfigError);
  EXPECT_THROW(LoadSimulationConfig(WriteFile("rigidcal_config_jp.yaml",
                                              "procedure: {ecm_calibration_jp: [0, 0]}\n")),
               ConfigError);
  EXPECT_THROW(LoadSimulationConfig("/nonexistent/cell.yaml"), ConfigError);
  // The print scale may be negative (a shrunk print), but not so large that it is no board.
  EXPECT_EQ(LoadSimulationConfig(
                WriteFile("rigidcal_config_print.yaml", "noise: {board_print_scale: -0.003}\n"))
                .noise.board_print_scale,
            -0.003);
  try {
    LoadSimulationConfig(
        WriteFile("rigidcal_config_print.yaml", "noise: {board_print_scale: 0.5}\n"));
    FAIL() << "a 50 % print scale was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("noise.board_print_scale: must lie in (-0.1, 0.1)"),
              std::string::npos)
        << e.what();
  }
}

TEST(ConfigTest, ZeroNoiseHasEveryKnobAtZero) {
  const NoiseConfig zero = NoiseConfig::Zero();
  EXPECT_EQ(zero.kinematic_error_mean_mm, 0);
  EXPECT_EQ(zero.depth_subpixel, 0);
  EXPECT_EQ(zero.color_noise_sigma, 0);
  EXPECT_EQ(zero.disparity_search_px, 0);
  EXPECT_EQ(zero.hysteresis_touch_mm, 0);
  EXPECT_EQ(zero.hysteresis_reach_mm, 0);
  EXPECT_EQ(zero.servo_repeatability_mm, 0);
  EXPECT_EQ(zero.touch_bias_mm, 0);
  EXPECT_EQ(zero.board_print_scale, 0);
  // The physical constants of the D435 stay: they are not noise.
  EXPECT_EQ(zero.depth_focal_px, 640);
}

TEST(ConfigTest, TiltedBasesPointTheirZFromTheBoardCentreToTheRcm) {
  const ArmPlacement placement{Eigen::Vector3d(0, -0.11, 0.1), false, 0.0};
  const Eigen::Isometry3d X_WB = DesignedBasePose(placement);
  EXPECT_LT((X_WB.linear().col(2) - placement.p_WB.normalized()).norm(), 1e-12);
  EXPECT_NEAR(X_WB.linear().col(1).z(), 0.0, 1e-12) << "y is horizontal";
  EXPECT_NEAR(X_WB.linear().determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace rigidcal::sim
