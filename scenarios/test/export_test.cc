#include "scenarios/export.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "calib/test/testing.h"
#include "calib/transform.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "scenarios/calibrate.h"
#include "scenarios/synthetic_cell.h"
#include "scenarios/test/dvrk_loader_rules.h"

namespace rigidcal::scenarios {
namespace {

namespace fs = std::filesystem;
const fs::path kData = "scenarios/test/data";

struct ExactCell {
  dataset::Dataset data;
  dataset::CalibrationFile calibration;
};

ExactCell MakeExactCell() {
  SyntheticCellConfig config;
  config.noise = SyntheticNoise::None();
  ExactCell cell{MakeSyntheticDataset(config, 1), {}};
  cell.calibration = Calibrate(cell.data, MarkerPosesFromCaptures(cell.data), {}).file;
  return cell;
}

dataset::Estimate Usable(const Eigen::Isometry3d& X) {
  dataset::Estimate estimate;
  estimate.usable = true;
  estimate.X = X;
  return estimate;
}

// A calibration whose every estimate is the example dataset's truth
// (examples/synthetic/truth.yaml): fixed numbers, so that the golden files are exact bytes.
dataset::CalibrationFile TruthCalibration() {
  const dataset::Truth truth = dataset::ReadTruth("examples/synthetic/truth.yaml");
  dataset::CalibrationFile file;
  for (const char* arm : {"PSM1", "PSM2", "ECM"}) {
    file.arms.push_back({arm, {"rigidcal", {{"rigidcal", Usable(truth.X_WB.at(arm))}}}});
  }
  file.camera = dataset::EstimatesByMethod{"rigidcal", {{"rigidcal", Usable(*truth.X_WC)}}};
  file.hand_eye = {{"rigidcal", Usable(*truth.X_KC)}};
  return file;
}

ExportOptions FormatOnly(const std::string& format) {
  ExportOptions options;
  options.format = format;
  return options;
}

void ExpectGolden(const std::string& text, const fs::path& golden) {
  if (std::getenv("RIGIDCAL_UPDATE_GOLDEN") != nullptr) dataset::WriteFileAtomically(golden, text);
  EXPECT_EQ(text, dataset::ReadTextFile(golden)) << "differs from " << golden;
}

Eigen::Isometry3d MatrixFromJson(const nlohmann::json& rows) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      M(r, c) = rows[static_cast<size_t>(r)][static_cast<size_t>(c)].get<double>();
  return TransformFromMatrix(M);
}

std::set<std::string> KeysOf(const YAML::Node& map) {
  std::set<std::string> keys;
  for (const auto& entry : map) keys.insert(entry.first.as<std::string>());
  return keys;
}

::testing::AssertionResult KeysWithin(const YAML::Node& map, const std::set<std::string>& allowed) {
  for (const std::string& key : KeysOf(map)) {
    if (!allowed.count(key))
      return ::testing::AssertionFailure() << "key '" << key << "' is not one the loader knows";
  }
  return ::testing::AssertionSuccess();
}

TEST(ExportTest, DvrkFragmentsCarryEachBaseFrameInBothKeyStyles) {
  const ExactCell cell = MakeExactCell();
  for (const auto& [format, frame_key, reference_key] :
       {std::tuple{"dvrk-2.4", "base_frame", "reference_frame"},
        std::tuple{"dvrk-2.3", "base-frame", "reference-frame"}}) {
    ExportOptions options;
    options.format = format;
    options.reference_frame_name = "world";
    const nlohmann::json json = nlohmann::json::parse(ExportCalibration(cell.calibration, options));
    ASSERT_EQ(json["arms"].size(), 3u);
    EXPECT_EQ(json["arms"][0]["name"], "PSM1");
    EXPECT_EQ(json["arms"][0][frame_key][reference_key], "world");
    EXPECT_TRUE(::rigidcal::testing::CompareTransforms(
        MatrixFromJson(json["arms"][0][frame_key]["transform"]), cell.data.truth->X_WB.at("PSM1"),
        1e-9, 1e-9));
  }
}

TEST(ExportTest, SujFixedFragmentHasTheFourArmsTheConsoleRequires) {
  const dataset::CalibrationFile calibration = TruthCalibration();
  ExportOptions options;
  options.format = "suj-fixed";
  const std::string text = ExportCalibration(calibration, options);
  ExpectGolden(text, kData / "suj-fixed.fragment.json");
  std::map<std::string, Eigen::Isometry3d> measured_cp;
  ASSERT_TRUE(testing::LoadsAsSujFixed(text, &measured_cp));
  EXPECT_EQ(measured_cp.size(), 3u);
  // Relative to the ECM's base: the ECM's own entry is the identity, the PSMs X_BkB.
  options.reference = ExportReference::kEcm;
  measured_cp.clear();
  ASSERT_TRUE(testing::LoadsAsSujFixed(ExportCalibration(calibration, options), &measured_cp));
  const Eigen::Isometry3d X_WBk = calibration.arms[2].second.Selected()->X.value();
  const Eigen::Isometry3d X_WB1 = calibration.arms[0].second.Selected()->X.value();
  EXPECT_TRUE(::rigidcal::testing::CompareTransforms(measured_cp.at("ECM"),
                                                     Eigen::Isometry3d::Identity(), 1e-15, 1e-15));
  EXPECT_TRUE(::rigidcal::testing::CompareTransforms(measured_cp.at("PSM1"),
                                                     X_WBk.inverse() * X_WB1, 1e-12, 1e-12));
}

// easy_handeye's from_dict: HandeyeCalibrationParameters(**parameters) takes exactly these
// arguments (namespace required); any other key raises TypeError.
const std::set<std::string> kEasyHandeyeParameters = {
    "namespace",           "move_group_namespace",  "move_group",
    "eye_on_hand",         "robot_base_frame",      "robot_effector_frame",
    "tracking_base_frame", "tracking_marker_frame", "freehand_robot_movement"};

Eigen::Isometry3d EasyHandeyeTransform(const YAML::Node& t) {
  return TransformFromXyzw(
      {t["x"].as<double>(), t["y"].as<double>(), t["z"].as<double>()},
      {t["qx"].as<double>(), t["qy"].as<double>(), t["qz"].as<double>(), t["qw"].as<double>()});
}

// PyYAML's float resolver (YAML 1.1, yaml/resolver.py): what easy_handeye's yaml.safe_load reads as
// a float; "1e-04" or "0" would be a string or an int.
::testing::AssertionResult AllPyYamlFloats(const YAML::Node& map) {
  static const std::regex kFloat(R"(^[-+]?([0-9][0-9_]*)?\.[0-9_]*([eE][-+][0-9]+)?$)");
  for (const auto& entry : map) {
    const std::string text = entry.second.Scalar();
    if (!std::regex_match(text, kFloat))
      return ::testing::AssertionFailure() << entry.first.Scalar() << ": " << text;
  }
  return ::testing::AssertionSuccess();
}

TEST(ExportTest, EasyHandeyeLoadsAndHasTheCameraOnTheEcmTip) {
  const ExactCell cell = MakeExactCell();
  ExportOptions options;
  options.format = "easy-handeye";
  const std::string text = ExportCalibration(cell.calibration, options);
  EXPECT_EQ(text.rfind("# rigidcal export", 0), 0u);
  EXPECT_NE(text.find("hand-eye method rigidcal"), std::string::npos) << "the method is a comment";
  const YAML::Node yaml = YAML::Load(text);
  EXPECT_EQ(KeysOf(yaml), (std::set<std::string>{"parameters", "transformation"}));
  EXPECT_TRUE(KeysWithin(yaml["parameters"], kEasyHandeyeParameters));
  EXPECT_TRUE(yaml["parameters"]["namespace"]) << "the one required argument";
  EXPECT_TRUE(yaml["parameters"]["eye_on_hand"].as<bool>());
  EXPECT_EQ(KeysOf(yaml["transformation"]),
            (std::set<std::string>{"x", "y", "z", "qx", "qy", "qz", "qw"}));
  EXPECT_TRUE(AllPyYamlFloats(yaml["transformation"]));
  // Eye on hand: the transformation is the tracking base frame (the camera) in the effector frame
  // (the ECM tip): X_KC of the truth, so that p_K = X_KC p_C.
  EXPECT_TRUE(::rigidcal::testing::CompareTransforms(EasyHandeyeTransform(yaml["transformation"]),
                                                     *cell.data.truth->X_KC, 1e-9, 1e-9));
  options.hand_eye_method = "opencv_li";  // refused on RCM motions by OpenCV 4.6
  EXPECT_THROW(ExportCalibration(cell.calibration, options), std::invalid_argument);
  ExpectGolden(ExportCalibration(TruthCalibration(), FormatOnly("easy-handeye")),
               kData / "easy_handeye.yaml");
}

TEST(ExportTest, TheIsiCameraFrameIsAHalfTurnAboutTheOpticalAxis) {
  const ExactCell cell = MakeExactCell();
  ExportOptions options;
  options.format = "easy-handeye";
  options.camera_convention = CameraConvention::kIsi;
  const YAML::Node yaml = YAML::Load(ExportCalibration(cell.calibration, options));
  EXPECT_EQ(yaml["parameters"]["tracking_base_frame"].as<std::string>(), "camera_isi");
  const Eigen::Isometry3d X_KI = EasyHandeyeTransform(yaml["transformation"]);
  const Eigen::Isometry3d X_KC = *cell.data.truth->X_KC;
  // x left, y up, z away from the viewer: a point 1 cm right of and below the optical axis (C) is
  // at negative x and y in I, at the same depth.
  const Eigen::Vector3d p_C(0.01, 0.01, 0.1);
  const Eigen::Vector3d p_I = X_KI.inverse() * (X_KC * p_C);
  EXPECT_TRUE(::rigidcal::testing::CompareMatrices(p_I, Eigen::Vector3d(-0.01, -0.01, 0.1), 1e-12));
  EXPECT_TRUE(::rigidcal::testing::CompareTransforms(X_CI() * X_CI(), Eigen::Isometry3d::Identity(),
                                                     1e-15, 1e-15));
}

// easy_handeye2's load_calibration: set_message_fields on easy_handeye2_msgs/HandeyeCalibration,
// which refuses a field the message does not have.
TEST(ExportTest, EasyHandeye2LoadsIntoItsMessage) {
  const ExactCell cell = MakeExactCell();
  ExportOptions options;
  options.format = "easy-handeye2";
  options.calibration_name = "dvrk_ecm_camera";
  const std::string text = ExportCalibration(cell.calibration, options);
  const YAML::Node yaml = YAML::Load(text);
  EXPECT_EQ(KeysOf(yaml), (std::set<std::string>{"parameters", "transform"}));
  EXPECT_TRUE(KeysWithin(yaml["parameters"],
                         {"name", "calibration_type", "robot_base_frame", "robot_effector_frame",
                          "tracking_base_frame", "tracking_marker_frame", "freehand_robot_movement",
                          "move_group_namespace", "move_group"}));
  EXPECT_EQ(yaml["parameters"]["name"].as<std::string>(), "dvrk_ecm_camera");
  EXPECT_EQ(yaml["parameters"]["calibration_type"].as<std::string>(), "eye_in_hand");
  EXPECT_EQ(KeysOf(yaml["transform"]), (std::set<std::string>{"translation", "rotation"}));
  EXPECT_EQ(KeysOf(yaml["transform"]["translation"]), (std::set<std::string>{"x", "y", "z"}));
  EXPECT_EQ(KeysOf(yaml["transform"]["rotation"]), (std::set<std::string>{"x", "y", "z", "w"}));
  const YAML::Node t = yaml["transform"]["translation"], q = yaml["transform"]["rotation"];
  EXPECT_TRUE(AllPyYamlFloats(t));
  EXPECT_TRUE(AllPyYamlFloats(q));
  const Eigen::Isometry3d X_KC = TransformFromXyzw(
      {t["x"].as<double>(), t["y"].as<double>(), t["z"].as<double>()},
      {q["x"].as<double>(), q["y"].as<double>(), q["z"].as<double>(), q["w"].as<double>()});
  EXPECT_TRUE(::rigidcal::testing::CompareTransforms(X_KC, *cell.data.truth->X_KC, 1e-9, 1e-9));
  ExpectGolden(ExportCalibration(TruthCalibration(), FormatOnly("easy-handeye2")),
               kData / "easy_handeye2.calib");
}

// camera_calibration_parsers' readCalibrationYml: image_width, image_height, camera_matrix,
// rectification_matrix, projection_matrix (each {rows, cols, data} of its size) and
// distortion_coefficients are read without a default; camera_name and distortion_model have one.
::testing::AssertionResult LoadsAsCameraCalibration(const std::string& text,
                                                    RosCameraCalibration* out) {
  const YAML::Node yaml = YAML::Load(text);
  for (const char* key :
       {"image_width", "image_height", "camera_matrix", "rectification_matrix", "projection_matrix",
        "distortion_coefficients", "camera_name", "distortion_model"}) {
    if (!yaml[key]) return ::testing::AssertionFailure() << "no " << key;
  }
  for (const char* flat : {"K", "D", "R", "P", "width", "height"}) {
    if (yaml[flat]) return ::testing::AssertionFailure() << "the message's flat key " << flat;
  }
  auto matrix = [&](const char* key, int rows, int cols,
                    double* data) -> ::testing::AssertionResult {
    const YAML::Node m = yaml[key];
    if (m["rows"].as<int>() != rows || (cols > 0 && m["cols"].as<int>() != cols)) {
      return ::testing::AssertionFailure() << key << " is not " << rows << " x " << cols;
    }
    if (static_cast<int>(m["data"].size()) != m["rows"].as<int>() * m["cols"].as<int>()) {
      return ::testing::AssertionFailure() << key << ": data size";
    }
    if (data != nullptr) {
      for (size_t i = 0; i < m["data"].size(); ++i) data[i] = m["data"][i].as<double>();
    }
    return ::testing::AssertionSuccess();
  };
  out->width = yaml["image_width"].as<int>();
  out->height = yaml["image_height"].as<int>();
  if (auto ok = matrix("camera_matrix", 3, 3, out->K.data()); !ok) return ok;
  if (auto ok = matrix("rectification_matrix", 3, 3, out->R.data()); !ok) return ok;
  if (auto ok = matrix("projection_matrix", 3, 4, out->P.data()); !ok) return ok;
  if (auto ok = matrix("distortion_coefficients", 1, 0, nullptr); !ok) return ok;
  out->D = yaml["distortion_coefficients"]["data"].as<std::vector<double>>();
  return ::testing::AssertionSuccess();
}

TEST(ExportTest, CameraInfoKeepsAStereoCalibrationsRectificationAndProjection) {
  ExportOptions options;
  options.format = "camera-info";
  EXPECT_THROW(ExportCalibration({}, options), std::invalid_argument);
  options.camera = ReadRosCameraCalibration(kData / "right_camera.yaml");
  const std::string text = ExportCalibration({}, options);
  ExpectGolden(text, kData / "right_camera.camera_info.yaml");
  RosCameraCalibration loaded;
  ASSERT_TRUE(LoadsAsCameraCalibration(text, &loaded));
  EXPECT_EQ(loaded.width, 1280);
  EXPECT_EQ(loaded.height, 1024);
  EXPECT_EQ(loaded.P[3], -4.35375) << "Tx = -fx B of the right camera";
  EXPECT_EQ(loaded.R[1], 0.0087) << "the rectification rotation";
  EXPECT_EQ(loaded.K[0], 1035.2);
  EXPECT_EQ(loaded.D, (std::vector<double>{-0.31, 0.12, 0.0004, -0.0002, 0}));
}

TEST(ExportTest, CameraInfoReadsTheMessageLayoutAndTheDatasetsIntrinsics) {
  ExportOptions options;
  options.format = "camera-info";
  options.camera = ReadRosCameraCalibration(kData / "camera_info_message.yaml");
  EXPECT_EQ(options.camera->camera_name, "camera_color_optical_frame");
  RosCameraCalibration loaded;
  ASSERT_TRUE(LoadsAsCameraCalibration(ExportCalibration({}, options), &loaded));
  EXPECT_EQ(loaded.K[4], 920.9);
  EXPECT_EQ(loaded.P[6], 361.8);
  // The dataset's camera.yaml (camera_calibration layout, no stereo): P = [K | 0].
  options.camera = ReadRosCameraCalibration("examples/synthetic/camera.yaml");
  ASSERT_TRUE(LoadsAsCameraCalibration(ExportCalibration({}, options), &loaded));
  EXPECT_EQ(loaded.P, (std::array<double, 12>{920, 0, 639.5, 0, 0, 920, 359.5, 0, 0, 0, 1, 0}));
  EXPECT_EQ(RosCameraCalibrationOf(dataset::ReadCameraYaml("examples/synthetic/camera.yaml")).P,
            loaded.P);
}

TEST(ExportTest, CameraInfoInputErrorsNameTheFileAndLine) {
  const fs::path folder = ::rigidcal::testing::TestTempPath("camera_info");
  fs::create_directories(folder);
  const fs::path file = folder / "bad.yaml";
  dataset::WriteFileAtomically(file,
                               "image_width: 1280\nimage_height: 720\ncamera_matrix:\n  rows: 3\n  "
                               "cols: 3\n  data: [1, 2]\n");
  try {
    ReadRosCameraCalibration(file);
    ADD_FAILURE() << "accepted";
  } catch (const dataset::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:6: camera_matrix.data: 2 numbers for 3 x 3"),
              std::string::npos)
        << e.what();
  }
  dataset::WriteFileAtomically(file, "fx: 920\n");
  EXPECT_THROW(ReadRosCameraCalibration(file), dataset::InputError);
}

TEST(ExportTest, UnknownFormatIsRefused) {
  ExportOptions options;
  options.format = "urdf";
  EXPECT_THROW(ExportCalibration({}, options), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::scenarios
