#include "dataset/calibration_file.h"

#include "calib/frames.h"
#include "dataset/yaml_io.h"

namespace rigidcal::dataset {
namespace {

void EmitDiagnostics(YAML::Emitter& out, const Diagnostics& diagnostics) {
  out << YAML::BeginMap;
  for (const auto& [key, value] : diagnostics) {
    out << YAML::Key << key << YAML::Value;
    if (const bool* flag = std::get_if<bool>(&value)) out << *flag;
    if (const int* count = std::get_if<int>(&value)) out << *count;
    if (const double* number = std::get_if<double>(&value)) out << YamlNumber(*number);
    if (const std::string* text = std::get_if<std::string>(&value))
      out << YAML::DoubleQuoted << *text;
  }
  out << YAML::EndMap;
}

void EmitEstimate(YAML::Emitter& out, const Estimate& estimate, const char* transform_key) {
  out << YAML::BeginMap;
  out << YAML::Key << "usable" << YAML::Value << estimate.usable;
  out << YAML::Key << "reason" << YAML::Value << YAML::DoubleQuoted << estimate.reason;
  if (estimate.X) {
    out << YAML::Key << transform_key << YAML::Value;
    EmitTransform(out, *estimate.X);
  }
  out << YAML::Key << "diagnostics" << YAML::Value;
  EmitDiagnostics(out, estimate.diagnostics);
  out << YAML::EndMap;
}

Estimate ReadEstimate(const YAML::Node& node, const char* transform_key,
                      const YamlContext& context) {
  Estimate estimate;
  const YAML::Node usable = Require(node, "usable", context);
  if (!usable.IsScalar() || (usable.Scalar() != "true" && usable.Scalar() != "false")) {
    context.Child("usable").Fail(usable, "expected true or false");
  }
  estimate.usable = usable.Scalar() == "true";
  if (node["reason"]) estimate.reason = ReadString(node["reason"], context.Child("reason"));
  if (node[transform_key])
    estimate.X = ReadTransform(node[transform_key], context.Child(transform_key));
  if (estimate.usable && !estimate.X)
    context.Fail(node, std::string("usable but without ") + transform_key);
  if (const YAML::Node diagnostics = node["diagnostics"]) {
    for (const auto& entry : diagnostics) {
      const std::string& text = entry.second.Scalar();
      if (text == "true" || text == "false") {
        estimate.diagnostics.emplace_back(entry.first.Scalar(), text == "true");
      } else {
        estimate.diagnostics.emplace_back(entry.first.Scalar(), text);
      }
    }
  }
  return estimate;
}

// {X: T (the selected method's), method: M, by_method: {<method>: estimate}}.
void EmitEstimatesByMethod(YAML::Emitter& out, const EstimatesByMethod& estimates,
                           const char* transform_key) {
  out << YAML::BeginMap;
  if (const Estimate* selected = estimates.Selected(); selected && selected->X) {
    out << YAML::Key << transform_key << YAML::Value;
    EmitTransform(out, *selected->X);
  }
  out << YAML::Key << "method" << YAML::Value << estimates.method;
  out << YAML::Key << "by_method" << YAML::Value << YAML::BeginMap;
  for (const auto& [method, estimate] : estimates.by_method) {
    out << YAML::Key << method << YAML::Value;
    EmitEstimate(out, estimate, transform_key);
  }
  out << YAML::EndMap << YAML::EndMap;
}

EstimatesByMethod ReadEstimatesByMethod(const YAML::Node& node, const char* transform_key,
                                        const YamlContext& context) {
  EstimatesByMethod estimates;
  estimates.method = ReadString(Require(node, "method", context), context.Child("method"));
  for (const auto& method : Require(node, "by_method", context)) {
    estimates.by_method.emplace_back(
        method.first.Scalar(),
        ReadEstimate(method.second, transform_key, context.Child("by_method").Child(method.first.Scalar())));
  }
  return estimates;
}

}  // namespace

std::string CalibrationYamlText(const CalibrationFile& calibration) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kCalibrationFormatName;
  out << YAML::Key << "version" << YAML::Value << 1;
  out << YAML::Key << "meta" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, value] : calibration.meta) {
    out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << value;
  }
  out << YAML::EndMap;
  out << YAML::Key << "arms" << YAML::Value << YAML::BeginMap;
  for (const auto& [arm, result] : calibration.arms) {
    out << YAML::Key << arm << YAML::Value;
    EmitEstimatesByMethod(out, result, "X_WB");
  }
  out << YAML::EndMap;
  if (calibration.camera) {
    out << YAML::Key << "camera" << YAML::Value;
    EmitEstimatesByMethod(out, *calibration.camera, "X_WC");
  }
  out << YAML::Key << "hand_eye" << YAML::Value << YAML::BeginMap;
  for (const auto& [method, estimate] : calibration.hand_eye) {
    out << YAML::Key << method << YAML::Value;
    EmitEstimate(out, estimate, "X_KC");
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

CalibrationFile ReadCalibrationFile(const std::filesystem::path& file) {
  const YAML::Node root = LoadYamlFile(file);
  const YamlContext context{file, ""};
  if (ReadString(Require(root, "format", context), context.Child("format")) !=
      kCalibrationFormatName) {
    context.Child("format").Fail(root["format"],
                                 std::string("expected '") + kCalibrationFormatName + "'");
  }
  CalibrationFile calibration;
  if (const YAML::Node meta = root["meta"]) {
    for (const auto& entry : meta)
      calibration.meta.emplace_back(entry.first.Scalar(), entry.second.Scalar());
  }
  if (const YAML::Node arms = root["arms"]) {
    for (const auto& entry : arms) {
      const std::string arm = entry.first.Scalar();
      const YamlContext arm_context = context.Child("arms").Child(arm);
      if (!IsKnownArm(arm)) arm_context.Fail(entry.first, "unknown arm '" + arm + "'");
      calibration.arms.emplace_back(arm, ReadEstimatesByMethod(entry.second, "X_WB", arm_context));
    }
  }
  if (const YAML::Node camera = root["camera"]) {
    calibration.camera = ReadEstimatesByMethod(camera, "X_WC", context.Child("camera"));
  }
  if (const YAML::Node hand_eye = root["hand_eye"]) {
    for (const auto& method : hand_eye) {
      calibration.hand_eye.emplace_back(
          method.first.Scalar(),
          ReadEstimate(method.second, "X_KC",
                       context.Child("hand_eye").Child(method.first.Scalar())));
    }
  }
  return calibration;
}

}  // namespace rigidcal::dataset
