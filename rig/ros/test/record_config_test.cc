// The recording configuration: rig/ros/record.yaml is the compiled defaults written out; every key
// is read with its unit; bad values are refused naming the file, the line and the key.
#include "rig/ros/record_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "calib/test/testing.h"
#include "dataset/dataset.h"

namespace rigidcal::rig::ros_backend {
namespace {

namespace fs = std::filesystem;

fs::path Write(const std::string& text) {
  const fs::path file = testing::TestTempPath("record.yaml");
  std::ofstream(file) << text;
  return file;
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadRecordConfig(Write(text));
  } catch (const dataset::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordConfigTest, TheDocumentedFileIsTheDefaults) {
  const RecordConfig loaded = LoadRecordConfig("rig/ros/record.yaml");
  const RecordConfig defaults = DefaultRecordConfig();
  ASSERT_EQ(loaded.arms.size(), defaults.arms.size());
  for (size_t i = 0; i < loaded.arms.size(); ++i) {
    EXPECT_EQ(loaded.arms[i].name, defaults.arms[i].name);
    EXPECT_EQ(loaded.arms[i].prefix, defaults.arms[i].prefix);
    EXPECT_EQ(loaded.arms[i].cp_topic, defaults.arms[i].cp_topic);
    EXPECT_EQ(loaded.arms[i].cp_topic, "local/measured_cp")
        << "relative to the RCM whatever the console's base frame";
    EXPECT_EQ(loaded.arms[i].measured_cp_type, defaults.arms[i].measured_cp_type);
    EXPECT_EQ(loaded.arms[i].require_operating_state, defaults.arms[i].require_operating_state);
  }
  EXPECT_EQ(loaded.camera.color_topic, defaults.camera.color_topic);
  EXPECT_EQ(loaded.camera.depth_topic, defaults.camera.depth_topic);
  EXPECT_EQ(loaded.camera.camera_info_topic, defaults.camera.camera_info_topic);
  EXPECT_DOUBLE_EQ(loaded.camera.sync_tolerance_s, defaults.camera.sync_tolerance_s);
  EXPECT_EQ(loaded.camera.type, defaults.camera.type);
  EXPECT_EQ(loaded.camera.left_topic, defaults.camera.left_topic);
  EXPECT_EQ(loaded.camera.right_topic, defaults.camera.right_topic);
  EXPECT_EQ(loaded.camera.left_camera_info_topic, defaults.camera.left_camera_info_topic);
  EXPECT_EQ(loaded.camera.right_camera_info_topic, defaults.camera.right_camera_info_topic);
  EXPECT_EQ(loaded.camera.rectified, defaults.camera.rectified);
  EXPECT_DOUBLE_EQ(loaded.timing.topic_timeout_s, defaults.timing.topic_timeout_s);
  EXPECT_DOUBLE_EQ(loaded.timing.still_window_s, defaults.timing.still_window_s);
  EXPECT_NEAR(loaded.timing.still_position_m, defaults.timing.still_position_m, 1e-12);
  EXPECT_NEAR(loaded.timing.revolute_tolerance_rad, defaults.timing.revolute_tolerance_rad, 1e-12);
  for (const auto& [arm, envelope] : defaults.envelope) {
    const ArmEnvelope& other = loaded.envelope.at(arm);
    EXPECT_TRUE(testing::CompareMatrices(other.joint_lower, envelope.joint_lower, 1e-12)) << arm;
    EXPECT_TRUE(testing::CompareMatrices(other.joint_upper, envelope.joint_upper, 1e-12)) << arm;
    EXPECT_TRUE(testing::CompareMatrices(other.p_BTip_min, envelope.p_BTip_min, 1e-12)) << arm;
    EXPECT_TRUE(testing::CompareMatrices(other.p_BTip_max, envelope.p_BTip_max, 1e-12)) << arm;
    EXPECT_NEAR(other.max_revolute_speed_rad_s, envelope.max_revolute_speed_rad_s, 1e-12) << arm;
    EXPECT_NEAR(other.max_tip_speed_m_s, envelope.max_tip_speed_m_s, 1e-12) << arm;
  }
  EXPECT_TRUE(
      testing::CompareMatrices(loaded.ecm_calibration_jp, defaults.ecm_calibration_jp, 1e-12));
  ASSERT_EQ(loaded.ecm_further_jp.size(), defaults.ecm_further_jp.size());
  for (size_t j = 0; j < loaded.ecm_further_jp.size(); ++j) {
    EXPECT_TRUE(
        testing::CompareMatrices(loaded.ecm_further_jp[j], defaults.ecm_further_jp[j], 1e-12));
  }
  EXPECT_TRUE(testing::CompareTransforms(loaded.X_K0A, defaults.X_K0A, 0, 1e-12));
  EXPECT_EQ(loaded.endoscope, defaults.endoscope);
  EXPECT_FALSE(defaults.endoscope) << "never assumed: asked for, or refused";
  EXPECT_EQ(loaded.board.dot_count(), defaults.board.dot_count());
  EXPECT_EQ(WhyRecordConfigInvalid(defaults), "");
}

TEST(RecordConfigTest, UnitsAreConvertedAtTheBoundary) {
  const RecordConfig config =
      LoadRecordConfig(Write("procedure:\n  ecm_calibration_jp: [0.1, 0, 0.02, 0]\n"
                             "timing: {still_position_mm: 0.3, still_rotation_deg: 1}\n"));
  EXPECT_NEAR(config.ecm_calibration_jp[0], 0.1, 1e-12);
  EXPECT_NEAR(config.ecm_calibration_jp[2], 0.020, 1e-12);
  EXPECT_NEAR(config.timing.still_position_m, 3e-4, 1e-12);
  EXPECT_NEAR(config.timing.still_rotation_rad, std::numbers::pi / 180, 1e-12);
}

// The endoscope type turns the ECM tip frame K about its x axis (set_endoscope_type): the adapter,
// designed along the shaft (0, 0, L) in the straight tip frame K0, is at (0, -L sin 30, L cos 30)
// in the tip frame of a 30 degree up scope (K = K0 Rx(-30 deg)), and the ECM model follows.
TEST(RecordConfigTest, TheEndoscopeTypeSetsTheTipFrameOfTheAdapter) {
  EXPECT_THROW(AdapterInEcmTip(DefaultRecordConfig()), std::invalid_argument);
  const RecordConfig up =
      LoadRecordConfig(Write("endoscope: 30_up\nadapter: {p_KA_m: [0, 0, 0.04]}\n"));
  ASSERT_EQ(up.endoscope, kinematics::EndoscopeType::kUp30);
  EXPECT_TRUE(testing::CompareMatrices(AdapterInEcmTip(up).translation(),
                                       Eigen::Vector3d(0, -0.02, 0.04 * std::sqrt(3.0) / 2),
                                       1e-15));
  const RecordConfig straight = LoadRecordConfig(Write("endoscope: straight\n"));
  EXPECT_TRUE(testing::CompareTransforms(AdapterInEcmTip(straight), straight.X_K0A, 0, 0));
  // The model's tip with the same joints: A is where it was, whichever frame it is written in.
  Eigen::VectorXd q(4);
  q << 0.1, -0.2, 0.03, 0.3;
  const Eigen::Vector3d p_B_up =
      kinematics::ForwardKinematics(NominalModelOf("ECM", *up.endoscope), q) *
      AdapterInEcmTip(up).translation();
  const Eigen::Vector3d p_B_straight =
      kinematics::ForwardKinematics(NominalModelOf("ECM"), q) * up.X_K0A.translation();
  EXPECT_TRUE(testing::CompareMatrices(p_B_up, p_B_straight, 1e-15));
  EXPECT_NE(ErrorOf("endoscope: 45_left\n")
                .find("endoscope: '45_left': expected straight, 30_up or 30_down"),
            std::string::npos);
  EXPECT_NE(ErrorOf("arms:\n  ECM: {cp_topic: setpoint_cp}\n").find("cp_topic"), std::string::npos);
}

TEST(RecordConfigTest, TheChArUcoSessionIsOffByDefaultAndReadWithItsUnits) {
  const RecordConfig defaults = DefaultRecordConfig();
  EXPECT_EQ(defaults.charuco.captures, 0) << "no session unless asked for";
  EXPECT_FALSE(defaults.charuco.X_BkT) << "where the target lies is measured, never assumed";
  EXPECT_FALSE(defaults.charuco.X_K0C);
  const RecordConfig loaded = LoadRecordConfig("rig/ros/record.yaml");
  EXPECT_EQ(loaded.charuco.captures, 0);
  EXPECT_EQ(loaded.charuco.target.aruco_dictionary, defaults.charuco.target.aruco_dictionary);
  EXPECT_EQ(loaded.charuco.target.squares_x, defaults.charuco.target.squares_x);
  EXPECT_EQ(loaded.charuco.target.squares_y, defaults.charuco.target.squares_y);
  EXPECT_DOUBLE_EQ(loaded.charuco.target.square_length_m, defaults.charuco.target.square_length_m);
  EXPECT_DOUBLE_EQ(loaded.charuco.target.marker_length_m, defaults.charuco.target.marker_length_m);

  // Lying face up below the RCM (R = Rz Ry Rx: roll 180 degrees turns y and z over), and the mount
  // 10 cm beside the shaft, tilted 10 degrees about y; on a 30 degree scope the mount is turned
  // into its tip frame as the adapter is.
  const RecordConfig session =
      LoadRecordConfig(Write("endoscope: 30_up\ncharuco:\n  captures: 12\n  squares_x: 7\n"
                             "  p_BkT_m: [-0.1, 0.075, -0.247]\n  rpy_BkT_deg: [180, 0, 0]\n"
                             "  p_K0C_m: [0.1, 0, -0.12]\n  rpy_K0C_deg: [0, -10, 0]\n"));
  EXPECT_EQ(session.charuco.captures, 12);
  EXPECT_EQ(session.charuco.target.squares_x, 7);
  ASSERT_TRUE(session.charuco.X_BkT && session.charuco.X_K0C);
  Eigen::Isometry3d X_BkT = Eigen::Isometry3d::Identity();
  X_BkT.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  X_BkT.translation() = Eigen::Vector3d(-0.1, 0.075, -0.247);
  EXPECT_TRUE(testing::CompareTransforms(*session.charuco.X_BkT, X_BkT, 1e-15, 1e-15));
  Eigen::Isometry3d X_K0C = Eigen::Isometry3d::Identity();
  X_K0C.linear() =
      Eigen::AngleAxisd(-10 * std::numbers::pi / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X_K0C.translation() = Eigen::Vector3d(0.1, 0, -0.12);
  EXPECT_TRUE(testing::CompareTransforms(*session.charuco.X_K0C, X_K0C, 1e-15, 1e-15));
  EXPECT_TRUE(testing::CompareTransforms(
      CameraMountInEcmTip(session),
      kinematics::X_K0K(kinematics::EndoscopeType::kUp30).inverse() * X_K0C, 1e-15, 1e-15));

  // A session needs where the target lies and the mount; captures 0 or 3 to 100.
  EXPECT_NE(ErrorOf("charuco: {captures: 10, p_K0C_m: [0, 0, 0], rpy_K0C_deg: [0, 0, 0]}\n")
                .find("p_BkT_m and rpy_BkT_deg"),
            std::string::npos);
  EXPECT_NE(ErrorOf("charuco: {captures: 10, p_BkT_m: [0, 0, 0], rpy_BkT_deg: [0, 0, 0]}\n")
                .find("p_K0C_m and rpy_K0C_deg"),
            std::string::npos);
  EXPECT_NE(ErrorOf("charuco: {captures: 2}\n").find("charuco.captures: 2"), std::string::npos);
  EXPECT_NE(ErrorOf("charuco: {p_BkT_m: [0, 0, 0]}\n").find("without rpy_BkT_deg"),
            std::string::npos);
  EXPECT_NE(ErrorOf("charuco: {squares_x: 2}\n").find("charuco"), std::string::npos);
  EXPECT_NE(ErrorOf("charuco: {captures: 5, p_BkT: [0, 0, 0]}\n").find("p_BkT"), std::string::npos);
}

TEST(RecordConfigTest, TheStereoEndoscopeIsReadWithItsTopics) {
  const RecordConfig config =
      LoadRecordConfig(Write("camera:\n  type: stereo\n  left_topic: /scope/left/image_rect_color\n"
                             "  right_topic: /scope/right/image_rect_color\n  rectified: true\n"));
  EXPECT_TRUE(config.camera.stereo());
  EXPECT_EQ(config.camera.left_topic, "/scope/left/image_rect_color");
  EXPECT_EQ(config.camera.right_topic, "/scope/right/image_rect_color");
  EXPECT_EQ(config.camera.left_camera_info_topic, "/jhu_daVinci/left/camera_info");
  EXPECT_TRUE(config.camera.rectified);
  EXPECT_FALSE(DefaultRecordConfig().camera.stereo());
  EXPECT_NE(ErrorOf("camera: {type: endoscope}\n")
                .find("camera.type: 'endoscope': expected rgbd or "
                      "stereo"),
            std::string::npos)
      << ErrorOf("camera: {type: endoscope}\n");
  EXPECT_NE(ErrorOf("camera: {rectified: maybe}\n").find("rectified"), std::string::npos);
}

TEST(RecordConfigTest, BadValuesNameTheKey) {
  EXPECT_NE(ErrorOf("timing: {topic_timeout_s: 5, still_windw_s: 1}\n").find("still_windw_s"),
            std::string::npos);
  EXPECT_NE(ErrorOf("arms:\n  PSM3: {prefix: /PSM3}\n").find("unknown arm"), std::string::npos);
  EXPECT_NE(ErrorOf("arms:\n  ECM: {measured_cp_type: Pose}\n").find("measured_cp_type"),
            std::string::npos);
  EXPECT_NE(ErrorOf("procedure:\n  ecm_calibration_jp: [0, 0, 0]\n").find("4 joint values"),
            std::string::npos);
  // A capture pose outside the envelope is refused when the file is read, before any motion.
  EXPECT_NE(ErrorOf("procedure:\n  ecm_further_jp: [[0.5, 0, 0, 0], [0, 0.1, 0, 0]]\n")
                .find("outside the envelope"),
            std::string::npos);
  EXPECT_NE(ErrorOf("arms:\n  PSM1: {}\n").find("ECM"), std::string::npos);
}

}  // namespace
}  // namespace rigidcal::rig::ros_backend
