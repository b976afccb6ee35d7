#include "scenarios/export.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "calib/transform.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "dataset/yaml_io.h"

namespace rigidcal::scenarios {
namespace {

using dataset::YamlContext;

Eigen::Isometry3d SelectedX(const dataset::EstimatesByMethod& result, const std::string& what) {
  const dataset::Estimate* selected = result.Selected();
  if (selected == nullptr || !selected->usable || !selected->X) {
    throw std::invalid_argument(what + " has no usable estimate for its method '" + result.method +
                                "'");
  }
  return *selected->X;
}

std::string DvrkFragmentJson(const dataset::CalibrationFile& calibration,
                             const ExportOptions& options, bool legacy_keys) {
  nlohmann::json arms = nlohmann::json::array();
  for (const DvrkArmFrame& frame :
       ExportBaseFrames(calibration, options.reference, options.camera_convention)) {
    if (options.reference == ExportReference::kEcm && frame.arm == "ECM") continue;  // the identity
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) {
      rows.push_back({frame.X.matrix()(r, 0), frame.X.matrix()(r, 1), frame.X.matrix()(r, 2),
                      frame.X.matrix()(r, 3)});
    }
    nlohmann::json base = {
        {legacy_keys ? "reference-frame" : "reference_frame", options.reference_frame_name},
        {"transform", rows}};
    arms.push_back({{"name", frame.arm}, {legacy_keys ? "base-frame" : "base_frame", base}});
  }
  return nlohmann::json{{"arms", arms}}.dump(4) + "\n";
}

const dataset::Estimate& HandEyeEstimate(const dataset::CalibrationFile& calibration,
                                         const std::string& method) {
  const dataset::Estimate* estimate = dataset::Find(calibration.hand_eye, method);
  if (estimate == nullptr || !estimate->usable || !estimate->X) {
    throw std::invalid_argument("hand-eye method '" + method +
                                "' has no usable X_KC in the calibration");
  }
  return *estimate;
}

std::string TrackingFrame(const ExportOptions& options) {
  if (!options.tracking_base_frame.empty()) return options.tracking_base_frame;
  return options.camera_convention == CameraConvention::kIsi ? "camera_isi"
                                                             : "camera_color_optical_frame";
}

std::string ConventionName(CameraConvention convention) {
  return convention == CameraConvention::kIsi
             ? "the dVRK's ISI camera frame (x left, y up, z away from the viewer)"
             : "the OpenCV optical frame (x right, y down, z forward)";
}

// The camera on the ECM tip, in the axes asked for: X_KC or X_KI = X_KC X_CI.
Eigen::Isometry3d CameraOnEcmTip(const dataset::CalibrationFile& calibration,
                                 const ExportOptions& options) {
  return *HandEyeEstimate(calibration, options.hand_eye_method).X *
         CameraAxesInOpenCv(options.camera_convention);
}

std::string HandEyeComment(const ExportOptions& options, const std::string& loader) {
  // The method is a comment: easy_handeye's loader refuses any parameter it does not know.
  return "# rigidcal export (" + loader + "): the camera on the ECM tip, hand-eye method " +
         options.hand_eye_method +
         ",\n# camera axes: " + ConventionName(options.camera_convention) + ".\n";
}

// A float as PyYAML (easy_handeye's yaml.safe_load, YAML 1.1) reads a float: its resolver needs a
// '.' in the mantissa and a sign in the exponent, else "1e-04" is a string and "0" an int, which
// rospy then cannot serialise. The shortest exact decimal, with ".0" added where needed.
std::string PyYamlFloat(double value) {
  std::string text = dataset::FormatNumber(value);
  if (!std::isfinite(value)) return dataset::YamlNumber(value);
  const std::size_t e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  if (mantissa.find('.') == std::string::npos)
    text.insert(e == std::string::npos ? text.size() : e, ".0");
  const std::size_t exponent = text.find_first_of("eE");
  if (exponent != std::string::npos && text[exponent + 1] != '-' && text[exponent + 1] != '+') {
    text.insert(exponent + 1, "+");
  }
  return text;
}

void Number(YAML::Emitter& out, const char* key, double value) {
  out << YAML::Key << key << YAML::Value << PyYamlFloat(value);
}

// easy_handeye (ROS 1), handeye_calibration.py: HandeyeCalibration.from_dict builds
// HandeyeCalibrationParameters(**parameters), whose arguments are namespace, move_group_namespace,
// move_group, eye_on_hand, robot_base_frame, robot_effector_frame, tracking_base_frame,
// tracking_marker_frame, freehand_robot_movement; the transformation is the tracking base frame in
// the effector frame for eye on hand.
std::string EasyHandeyeYaml(const dataset::CalibrationFile& calibration,
                            const ExportOptions& options) {
  const Eigen::Isometry3d X_KC = CameraOnEcmTip(calibration, options);
  const Eigen::Vector3d p = X_KC.translation();
  const Eigen::Vector4d q = XyzwFromTransform(X_KC);
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "namespace" << YAML::Value << "/" + options.calibration_name + "/";
  out << YAML::Key << "eye_on_hand" << YAML::Value << true;
  out << YAML::Key << "robot_base_frame" << YAML::Value << options.robot_base_frame;
  out << YAML::Key << "robot_effector_frame" << YAML::Value << options.robot_effector_frame;
  out << YAML::Key << "tracking_base_frame" << YAML::Value << TrackingFrame(options);
  out << YAML::Key << "tracking_marker_frame" << YAML::Value << options.tracking_marker_frame;
  out << YAML::Key << "freehand_robot_movement" << YAML::Value << false;
  out << YAML::EndMap;
  out << YAML::Key << "transformation" << YAML::Value << YAML::BeginMap;
  Number(out, "x", p.x());
  Number(out, "y", p.y());
  Number(out, "z", p.z());
  Number(out, "qx", q[0]);
  Number(out, "qy", q[1]);
  Number(out, "qz", q[2]);
  Number(out, "qw", q[3]);
  out << YAML::EndMap << YAML::EndMap;
  return HandEyeComment(options, "easy_handeye, eye on hand") + out.c_str() + "\n";
}

// easy_handeye2 (ROS 2), handeye_calibration.py: load_calibration fills an
// easy_handeye2_msgs/HandeyeCalibration with set_message_fields (an unknown field raises):
// parameters {name, calibration_type, robot_base_frame, robot_effector_frame, tracking_base_frame,
// tracking_marker_frame, freehand_robot_movement, move_group_namespace, move_group} and transform
// (geometry_msgs/Transform). The publisher reads the transform as the tracking base frame in the
// effector frame for calibration_type eye_in_hand.
std::string EasyHandeye2Yaml(const dataset::CalibrationFile& calibration,
                             const ExportOptions& options) {
  const Eigen::Isometry3d X_KC = CameraOnEcmTip(calibration, options);
  const Eigen::Vector3d p = X_KC.translation();
  const Eigen::Vector4d q = XyzwFromTransform(X_KC);
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << dataset::YamlSafeText(options.calibration_name);
  out << YAML::Key << "calibration_type" << YAML::Value << "eye_in_hand";
  out << YAML::Key << "robot_base_frame" << YAML::Value << options.robot_base_frame;
  out << YAML::Key << "robot_effector_frame" << YAML::Value << options.robot_effector_frame;
  out << YAML::Key << "tracking_base_frame" << YAML::Value << TrackingFrame(options);
  out << YAML::Key << "tracking_marker_frame" << YAML::Value << options.tracking_marker_frame;
  out << YAML::Key << "freehand_robot_movement" << YAML::Value << false;
  out << YAML::Key << "move_group_namespace" << YAML::Value << "/";
  out << YAML::Key << "move_group" << YAML::Value << "manipulator";
  out << YAML::EndMap;
  out << YAML::Key << "transform" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "translation" << YAML::Value << YAML::BeginMap;
  Number(out, "x", p.x());
  Number(out, "y", p.y());
  Number(out, "z", p.z());
  out << YAML::EndMap;
  out << YAML::Key << "rotation" << YAML::Value << YAML::BeginMap;
  Number(out, "x", q[0]);
  Number(out, "y", q[1]);
  Number(out, "z", q[2]);
  Number(out, "w", q[3]);
  out << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  return HandEyeComment(options, "easy_handeye2, eye in hand; ~/.ros2/easy_handeye2/calibrations/" +
                                     options.calibration_name + ".calib") +
         out.c_str() + "\n";
}

// camera_calibration_parsers' writeCalibrationYml layout (parse_yml.cpp), which its reader and so
// every camera_info_url loads: image_width, image_height, camera_name, camera_matrix,
// distortion_model, distortion_coefficients, rectification_matrix, projection_matrix.
std::string CameraInfoYaml(const ExportOptions& options) {
  if (!options.camera)
    throw std::invalid_argument("camera-info needs the intrinsics: pass --camera camera.yaml");
  const RosCameraCalibration& c = *options.camera;
  YAML::Emitter out;
  auto matrix = [&out](const char* name, int rows, int cols, const std::vector<double>& data) {
    out << YAML::Key << name << YAML::Value << YAML::BeginMap << YAML::Key << "rows" << YAML::Value
        << rows << YAML::Key << "cols" << YAML::Value << cols << YAML::Key << "data" << YAML::Value;
    dataset::EmitNumbers(out, data);
    out << YAML::EndMap;
  };
  out << YAML::BeginMap;
  out << YAML::Key << "image_width" << YAML::Value << c.width;
  out << YAML::Key << "image_height" << YAML::Value << c.height;
  out << YAML::Key << "camera_name" << YAML::Value << dataset::YamlSafeText(c.camera_name);
  matrix("camera_matrix", 3, 3, std::vector<double>(c.K.begin(), c.K.end()));
  out << YAML::Key << "distortion_model" << YAML::Value << c.distortion_model;
  matrix("distortion_coefficients", 1, static_cast<int>(c.D.size()), c.D);
  matrix("rectification_matrix", 3, 3, std::vector<double>(c.R.begin(), c.R.end()));
  matrix("projection_matrix", 3, 4, std::vector<double>(c.P.begin(), c.P.end()));
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

template <std::size_t N>
void ReadFixed(const YAML::Node& node, const YamlContext& context, std::array<double, N>* out) {
  const std::vector<double> values = dataset::ReadNumbers(node, context);
  if (values.size() != N) {
    context.Fail(
        node, "expected " + std::to_string(N) + " numbers, found " + std::to_string(values.size()));
  }
  std::copy(values.begin(), values.end(), out->begin());
}

// A {rows, cols, data} matrix of the camera_calibration layout, of the expected shape.
std::vector<double> ReadRowsColsData(const YAML::Node& node, const YamlContext& context, int rows,
                                     int cols) {
  const int r =
      dataset::ReadInteger(dataset::Require(node, "rows", context), context.Child("rows"));
  const int c =
      dataset::ReadInteger(dataset::Require(node, "cols", context), context.Child("cols"));
  const YAML::Node data = dataset::Require(node, "data", context);
  std::vector<double> values = dataset::ReadNumbers(data, context.Child("data"));
  if ((rows > 0 && r != rows) || (cols > 0 && c != cols)) {
    context.Fail(node, "expected " + std::to_string(rows) + " x " + std::to_string(cols) +
                           ", found " + std::to_string(r) + " x " + std::to_string(c));
  }
  if (static_cast<int>(values.size()) != r * c) {
    context.Child("data").Fail(data, std::to_string(values.size()) + " numbers for " +
                                         std::to_string(r) + " x " + std::to_string(c));
  }
  return values;
}

}  // namespace

Eigen::Isometry3d X_CI() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  return X;
}

Eigen::Isometry3d CameraAxesInOpenCv(CameraConvention convention) {
  return convention == CameraConvention::kIsi ? X_CI() : Eigen::Isometry3d::Identity();
}

RosCameraCalibration RosCameraCalibrationOf(const CameraIntrinsics& camera) {
  RosCameraCalibration c;
  c.camera_name = camera.camera_name;
  c.width = camera.width;
  c.height = camera.height;
  c.distortion_model = camera.distortion_model;
  c.D = camera.distortion.empty() ? std::vector<double>(5, 0.0) : camera.distortion;
  c.K = {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
  c.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  c.P = {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0};
  return c;
}

RosCameraCalibration ReadRosCameraCalibration(const std::filesystem::path& file) {
  const YAML::Node root = dataset::LoadYamlFile(file);
  const YamlContext context{file, ""};
  RosCameraCalibration c;
  bool has_R = false, has_P = false;
  if (root["camera_matrix"] || root["image_width"]) {
    // camera_calibration_parsers' layout.
    c.width = dataset::ReadInteger(dataset::Require(root, "image_width", context),
                                   context.Child("image_width"));
    c.height = dataset::ReadInteger(dataset::Require(root, "image_height", context),
                                    context.Child("image_height"));
    if (const YAML::Node name = root["camera_name"])
      c.camera_name = dataset::ReadString(name, context.Child("camera_name"));
    const std::vector<double> K = ReadRowsColsData(dataset::Require(root, "camera_matrix", context),
                                                   context.Child("camera_matrix"), 3, 3);
    std::copy(K.begin(), K.end(), c.K.begin());
    if (const YAML::Node model = root["distortion_model"]) {
      c.distortion_model = dataset::ReadString(model, context.Child("distortion_model"));
    }
    if (const YAML::Node D = root["distortion_coefficients"]) {
      c.D = ReadRowsColsData(D, context.Child("distortion_coefficients"), 1, 0);
    }
    if (const YAML::Node R = root["rectification_matrix"]) {
      const std::vector<double> values =
          ReadRowsColsData(R, context.Child("rectification_matrix"), 3, 3);
      std::copy(values.begin(), values.end(), c.R.begin());
      has_R = true;
    }
    if (const YAML::Node P = root["projection_matrix"]) {
      const std::vector<double> values =
          ReadRowsColsData(P, context.Child("projection_matrix"), 3, 4);
      std::copy(values.begin(), values.end(), c.P.begin());
      has_P = true;
    }
  } else if (root["K"] || root["k"]) {
    // sensor_msgs/CameraInfo as echoed (ROS 1 upper case, ROS 2 lower case).
    const bool upper = static_cast<bool>(root["K"]);
    auto key = [upper](const char* name) {
      return upper ? std::string(name) : std::string(1, static_cast<char>(std::tolower(name[0])));
    };
    c.width =
        dataset::ReadInteger(dataset::Require(root, "width", context), context.Child("width"));
    c.height =
        dataset::ReadInteger(dataset::Require(root, "height", context), context.Child("height"));
    if (const YAML::Node header = root["header"]; header && header.IsMap() && header["frame_id"]) {
      c.camera_name = dataset::ReadString(header["frame_id"], context.Child("header.frame_id"));
    }
    ReadFixed(root[key("K")], context.Child(key("K")), &c.K);
    if (const YAML::Node model = root["distortion_model"]) {
      c.distortion_model = dataset::ReadString(model, context.Child("distortion_model"));
    }
    if (const YAML::Node D = root[key("D")]) c.D = dataset::ReadNumbers(D, context.Child(key("D")));
    if (const YAML::Node R = root[key("R")]) {
      ReadFixed(R, context.Child(key("R")), &c.R);
      has_R = true;
    }
    if (const YAML::Node P = root[key("P")]) {
      ReadFixed(P, context.Child(key("P")), &c.P);
      has_P = true;
    }
  } else {
    context.Fail(
        root,
        "neither a camera_calibration YAML (camera_matrix, image_width, ...) nor a CameraInfo "
        "message (K, width, ...)");
  }
  if (c.width <= 0 || c.height <= 0) context.Fail(root, "the image size must be positive");
  if (!(c.K[0] > 0) || !(c.K[4] > 0))
    context.Fail(root, "the focal lengths K[0] and K[4] must be positive");
  if (!has_R) c.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (!has_P)
    c.P = {c.K[0], c.K[1], c.K[2], 0, c.K[3], c.K[4], c.K[5], 0, c.K[6], c.K[7], c.K[8], 0};
  return c;
}

const std::vector<std::string>& ExportFormats() {
  static const std::vector<std::string> formats = {"dvrk-2.4",     "dvrk-2.3",      "suj-fixed",
                                                   "easy-handeye", "easy-handeye2", "camera-info"};
  return formats;
}

std::vector<DvrkArmFrame> ExportBaseFrames(const dataset::CalibrationFile& calibration,
                                           ExportReference reference, CameraConvention convention) {
  auto X_WB_of = [&](const std::string& arm) -> Eigen::Isometry3d {
    const dataset::EstimatesByMethod* result = dataset::Find(calibration.arms, arm);
    if (result == nullptr) throw std::invalid_argument("the calibration has no arm " + arm);
    return SelectedX(*result, arm);
  };
  // X_WR: the reference frame R in W.
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  if (reference == ExportReference::kEcm) X_WR = X_WB_of("ECM");
  if (reference == ExportReference::kCamera) {
    if (!calibration.camera)
      throw std::invalid_argument("the calibration has no camera registration (X_WC)");
    X_WR =
        SelectedX(*calibration.camera, "the camera registration") * CameraAxesInOpenCv(convention);
  }
  std::vector<DvrkArmFrame> frames;
  for (const auto& [arm, result] : calibration.arms) {
    frames.push_back({arm, X_WR.inverse() * X_WB_of(arm)});
  }
  return frames;
}

std::string ExportCalibration(const dataset::CalibrationFile& calibration,
                              const ExportOptions& options) {
  if (options.format == "dvrk-2.4") return DvrkFragmentJson(calibration, options, false);
  if (options.format == "dvrk-2.3") return DvrkFragmentJson(calibration, options, true);
  if (options.format == "suj-fixed") {
    return SujFixedText(
        ExportBaseFrames(calibration, options.reference, options.camera_convention),
        "rigidcal export: each arm's RCM in the cart frame (" + options.reference_frame_name + ")");
  }
  if (options.format == "easy-handeye") return EasyHandeyeYaml(calibration, options);
  if (options.format == "easy-handeye2") return EasyHandeye2Yaml(calibration, options);
  if (options.format == "camera-info") return CameraInfoYaml(options);
  throw std::invalid_argument("unknown export format '" + options.format + "'");
}

}  // namespace rigidcal::scenarios
