#include "dataset/calibration_file.h"

#include <stdexcept>

#include "calib/frames.h"
#include "dataset/files.h"
#include "dataset/yaml_io.h"

namespace rigidcal::dataset {
namespace {

void EmitDiagnostics(YAML::Emitter& out, const Diagnostics& diagnostics) {
  // Two diagnostics of one name would be a file its own reader refuses (and a lost value).
  for (size_t i = 0; i < diagnostics.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (diagnostics[i].first == diagnostics[j].first) {
        throw std::logic_error("CalibrationYamlText: the diagnostic '" + diagnostics[i].first +
                               "' is given twice");
      }
    }
  }
  out << YAML::BeginMap;
  for (const auto& [key, value] : diagnostics) {
    out << YAML::Key << YamlSafeText(key) << YAML::Value;
    if (const bool* flag = std::get_if<bool>(&value)) out << *flag;
    if (const int* count = std::get_if<int>(&value)) out << *count;
    if (const double* number = std::get_if<double>(&value)) out << YamlNumber(*number);
    if (const std::string* text = std::get_if<std::string>(&value))
      out << YAML::DoubleQuoted << YamlSafeText(*text);
  }
  out << YAML::EndMap;
}

void EmitEstimate(YAML::Emitter& out, const Estimate& estimate, const char* transform_key) {
  out << YAML::BeginMap;
  out << YAML::Key << "usable" << YAML::Value << estimate.usable;
  out << YAML::Key << "reason" << YAML::Value << YAML::DoubleQuoted
      << YamlSafeText(estimate.reason);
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
  RejectUnknownKeys(node, {"usable", "reason", transform_key, "diagnostics"}, context);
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
    if (!diagnostics.IsMap()) context.Child("diagnostics").Fail(diagnostics, "expected a map");
    for (const auto& entry : diagnostics) {
      if (!entry.second.IsScalar()) {
        context.Child("diagnostics")
            .Child(entry.first.Scalar())
            .Fail(entry.second, "expected a value");
      }
      const std::string& text = entry.second.Scalar();
      // A text is written double-quoted (tag "!"), so a text "true" stays a text; a plain true is a flag.
      if (entry.second.Tag() != "!" && (text == "true" || text == "false")) {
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
  RejectUnknownKeys(node, {transform_key, "method", "by_method"}, context);
  EstimatesByMethod estimates;
  estimates.method = ReadString(Require(node, "method", context), context.Child("method"));
  const YAML::Node by_method = Require(node, "by_method", context);
  if (!by_method.IsMap() || by_method.size() == 0) {
    context.Child("by_method").Fail(by_method, "expected a map of the methods' estimates");
  }
  for (const auto& method : by_method) {
    estimates.by_method.emplace_back(
        method.first.Scalar(),
        ReadEstimate(method.second, transform_key,
                     context.Child("by_method").Child(method.first.Scalar())));
  }
  const Estimate* selected = estimates.Selected();
  if (selected == nullptr) {
    context.Child("method").Fail(node["method"],
                                 "'" + estimates.method + "' is not one of by_method's methods");
  }
  // The selected transform beside by_method is what users and exports read first: it must be the
  // selected estimate's (a hand edit of one and not the other is refused, not guessed).
  if (const YAML::Node top = node[transform_key]) {
    const Eigen::Isometry3d X = ReadTransform(top, context.Child(transform_key));
    // Both are written to the last digit from one value; 1e-9 (m, and in the rotation's entries)
    // is far below any calibration's meaning and far above rounding.
    if (!selected->X || !((X.matrix() - selected->X->matrix()).cwiseAbs().maxCoeff() <= 1e-9)) {
      context.Child(transform_key)
          .Fail(top, std::string("differs from by_method.") + estimates.method + "." +
                         transform_key + ", the selected method's: edit both, or remove this one");
    }
  } else if (selected->X) {
    context.Fail(node, std::string("missing key '") + transform_key + "' (the selected method's)");
  }
  return estimates;
}

}  // namespace

std::string CalibrationYamlText(const CalibrationFile& calibration) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kCalibrationFormatName;
  out << YAML::Key << "version" << YAML::Value << kCalibrationFormatVersion;
  out << YAML::Key << "meta" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, value] : calibration.meta) {
    // The meta copies command-line paths and the dataset's provenance, whatever bytes they hold.
    out << YAML::Key << YamlSafeText(key) << YAML::Value << YAML::DoubleQuoted
        << YamlSafeText(value);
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
  RejectUnknownKeys(root, {"format", "version", "meta", "arms", "camera", "hand_eye"}, context);
  if (ReadString(Require(root, "format", context), context.Child("format")) !=
      kCalibrationFormatName) {
    context.Child("format").Fail(root["format"],
                                 std::string("expected '") + kCalibrationFormatName + "'");
  }
  const int version = ReadInteger(Require(root, "version", context), context.Child("version"));
  if (version != kCalibrationFormatVersion) {
    context.Child("version").Fail(root["version"],
                                  "version " + std::to_string(version) +
                                      " is not supported (this rigidcal reads version " +
                                      std::to_string(kCalibrationFormatVersion) + ")");
  }
  CalibrationFile calibration;
  const YAML::Node meta = Require(root, "meta", context);
  if (!meta.IsMap()) context.Child("meta").Fail(meta, "expected a map");
  for (const auto& entry : meta) {
    if (!entry.second.IsScalar())
      context.Child("meta").Child(entry.first.Scalar()).Fail(entry.second, "expected a text value");
    calibration.meta.emplace_back(entry.first.Scalar(), entry.second.Scalar());
  }
  // A file cut short (a copy interrupted) must not read as a calibration of fewer arms: every
  // section is required, and the sections come in the order the writer puts them.
  const YAML::Node arms = Require(root, "arms", context);
  if (!arms.IsMap() || arms.size() == 0)
    context.Child("arms").Fail(arms, "expected a map of the arms' results");
  for (const auto& entry : arms) {
    const std::string arm = entry.first.Scalar();
    const YamlContext arm_context = context.Child("arms").Child(arm);
    if (!IsKnownArm(arm)) arm_context.Fail(entry.first, "unknown arm '" + arm + "'");
    calibration.arms.emplace_back(arm, ReadEstimatesByMethod(entry.second, "X_WB", arm_context));
  }
  if (const YAML::Node camera = root["camera"]) {
    calibration.camera = ReadEstimatesByMethod(camera, "X_WC", context.Child("camera"));
  }
  const YAML::Node hand_eye = Require(root, "hand_eye", context);
  if (!hand_eye.IsMap())
    context.Child("hand_eye").Fail(hand_eye, "expected a map of the methods' estimates");
  for (const auto& method : hand_eye) {
    calibration.hand_eye.emplace_back(
        method.first.Scalar(),
        ReadEstimate(method.second, "X_KC",
                     context.Child("hand_eye").Child(method.first.Scalar())));
  }
  return calibration;
}

}  // namespace rigidcal::dataset
