#include "scenarios/export.h"

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "calib/transform.h"
#include "dataset/yaml_io.h"

namespace rigidcal::scenarios {
namespace {

nlohmann::json MatrixJson(const Eigen::Isometry3d& X) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({X.matrix()(r, 0), X.matrix()(r, 1), X.matrix()(r, 2), X.matrix()(r, 3)});
  return rows;
}

// Each arm's base in the reference frame, in the calibration's arm order.
std::vector<std::pair<std::string, Eigen::Isometry3d>> BaseFrames(const dataset::CalibrationFile& calibration,
                                                                  ExportReference reference) {
  auto X_WB_of = [&](const std::string& arm) -> Eigen::Isometry3d {
    const dataset::EstimatesByMethod* result = dataset::Find(calibration.arms, arm);
    if (result == nullptr) throw std::invalid_argument("the calibration has no arm " + arm);
    const dataset::Estimate* selected = result->Selected();
    if (selected == nullptr || !selected->usable || !selected->X) {
      throw std::invalid_argument(arm + " has no usable estimate for its method '" + result->method + "'");
    }
    return *selected->X;
  };
  std::vector<std::pair<std::string, Eigen::Isometry3d>> frames;
  const std::optional<Eigen::Isometry3d> X_WBk =
      reference == ExportReference::kEcm ? std::optional(X_WB_of("ECM")) : std::nullopt;
  for (const auto& [arm, result] : calibration.arms) {
    if (X_WBk && arm == "ECM") continue;
    frames.emplace_back(arm, X_WBk ? X_WBk->inverse() * X_WB_of(arm) : X_WB_of(arm));
  }
  return frames;
}

std::string DvrkJson(const dataset::CalibrationFile& calibration, const ExportOptions& options, bool legacy_keys) {
  nlohmann::json arms = nlohmann::json::array();
  for (const auto& [arm, X] : BaseFrames(calibration, options.reference)) {
    nlohmann::json frame = {{legacy_keys ? "reference-frame" : "reference_frame", options.reference_frame_name},
                            {"transform", MatrixJson(X)}};
    arms.push_back({{"name", arm}, {legacy_keys ? "base-frame" : "base_frame", frame}});
  }
  return nlohmann::json{{"arms", arms}}.dump(4) + "\n";
}

std::string SujFixedJson(const dataset::CalibrationFile& calibration, const ExportOptions& options) {
  nlohmann::json arms = nlohmann::json::array();
  for (const auto& [arm, X] : BaseFrames(calibration, options.reference)) {
    arms.push_back({{"name", arm}, {"measured_cp", MatrixJson(X)}});
  }
  return nlohmann::json{{"arms", arms}}.dump(4) + "\n";
}

std::string EasyHandeyeYaml(const dataset::CalibrationFile& calibration, const ExportOptions& options) {
  const dataset::Estimate* estimate = dataset::Find(calibration.hand_eye, options.hand_eye_method);
  if (estimate == nullptr || !estimate->usable || !estimate->X) {
    throw std::invalid_argument("hand-eye method '" + options.hand_eye_method + "' has no usable X_KC in the calibration");
  }
  const Eigen::Vector3d p = estimate->X->translation();
  const Eigen::Vector4d q = XyzwFromTransform(*estimate->X);
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "eye_on_hand" << YAML::Value << true;
  out << YAML::Key << "namespace" << YAML::Value << "/rigidcal_eye_on_hand/";
  out << YAML::Key << "robot_base_frame" << YAML::Value << "ECM_base";
  out << YAML::Key << "robot_effector_frame" << YAML::Value << "ECM";
  out << YAML::Key << "tracking_base_frame" << YAML::Value << "camera_color_optical_frame";
  out << YAML::Key << "tracking_marker_frame" << YAML::Value << "aruco_marker";
  out << YAML::Key << "freehand_robot_movement" << YAML::Value << false;
  out << YAML::Key << "calibration_method" << YAML::Value << options.hand_eye_method;
  out << YAML::EndMap;
  out << YAML::Key << "transformation" << YAML::Value << YAML::BeginMap;
  const char* names[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
  const double values[] = {p.x(), p.y(), p.z(), q[0], q[1], q[2], q[3]};
  for (int i = 0; i < 7; ++i) out << YAML::Key << names[i] << YAML::Value << dataset::YamlNumber(values[i]);
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string CameraInfoYaml(const ExportOptions& options) {
  if (!options.camera) throw std::invalid_argument("camera-info needs the intrinsics: pass --camera camera.yaml");
  const CameraIntrinsics& c = *options.camera;
  const std::vector<double> D = c.distortion.empty() ? std::vector<double>(5, 0.0) : c.distortion;
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "header" << YAML::Value << YAML::BeginMap << YAML::Key << "frame_id" << YAML::Value
      << "camera_color_optical_frame" << YAML::EndMap;
  out << YAML::Key << "height" << YAML::Value << c.height;
  out << YAML::Key << "width" << YAML::Value << c.width;
  out << YAML::Key << "distortion_model" << YAML::Value << "plumb_bob";
  out << YAML::Key << "D" << YAML::Value;
  dataset::EmitNumbers(out, D);
  out << YAML::Key << "K" << YAML::Value;
  dataset::EmitNumbers(out, {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1});
  out << YAML::Key << "R" << YAML::Value;
  dataset::EmitNumbers(out, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  out << YAML::Key << "P" << YAML::Value;
  dataset::EmitNumbers(out, {c.fx, 0, c.cx, 0, 0, c.fy, c.cy, 0, 0, 0, 1, 0});
  out << YAML::Key << "binning_x" << YAML::Value << 0 << YAML::Key << "binning_y" << YAML::Value << 0;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

const std::vector<std::string>& ExportFormats() {
  static const std::vector<std::string> formats = {"dvrk-2.4", "dvrk-2.3", "suj-fixed", "easy-handeye", "camera-info"};
  return formats;
}

std::string ExportCalibration(const dataset::CalibrationFile& calibration, const ExportOptions& options) {
  if (options.format == "dvrk-2.4") return DvrkJson(calibration, options, false);
  if (options.format == "dvrk-2.3") return DvrkJson(calibration, options, true);
  if (options.format == "suj-fixed") return SujFixedJson(calibration, options);
  if (options.format == "easy-handeye") return EasyHandeyeYaml(calibration, options);
  if (options.format == "camera-info") return CameraInfoYaml(options);
  throw std::invalid_argument("unknown export format '" + options.format + "'");
}

}  // namespace rigidcal::scenarios
