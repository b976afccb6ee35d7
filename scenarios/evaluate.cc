#include "scenarios/evaluate.h"

#include <cstdio>
#include <numbers>

#include "calib/metrics.h"

namespace rigidcal::scenarios {
namespace {

ErrorRow Compare(const std::string& transform, const std::string& method, const dataset::Estimate& estimate,
                 const Eigen::Isometry3d& truth) {
  ErrorRow row{transform, method, estimate.usable, estimate.reason, 0, 0};
  if (estimate.usable && estimate.X) {
    const TransformError error = CompareTransforms(*estimate.X, truth);
    row.rotation_deg = error.rotation_rad * 180.0 / std::numbers::pi;
    row.translation_mm = error.translation_m * 1e3;
  }
  return row;
}

}  // namespace

std::vector<ErrorRow> EvaluateCalibration(const dataset::CalibrationFile& calibration, const dataset::Truth& truth) {
  std::vector<ErrorRow> rows;
  for (const auto& [arm, result] : calibration.arms) {
    const auto it = truth.X_WB.find(arm);
    if (it == truth.X_WB.end()) continue;
    for (const auto& [method, estimate] : result.by_method) rows.push_back(Compare(arm + ".X_WB", method, estimate, it->second));
  }
  if (calibration.camera && truth.X_WC) rows.push_back(Compare("camera.X_WC", "rigidcal", *calibration.camera, *truth.X_WC));
  if (truth.X_KC) {
    for (const auto& [method, estimate] : calibration.hand_eye) rows.push_back(Compare("hand_eye.X_KC", method, estimate, *truth.X_KC));
  }
  return rows;
}

std::string FormatErrorTable(const std::vector<ErrorRow>& rows) {
  std::string text;
  char line[512];
  std::snprintf(line, sizeof line, "%-15s %-20s %14s %14s\n", "transform", "method", "rotation_deg", "translation_mm");
  text += line;
  for (const ErrorRow& row : rows) {
    if (row.usable) {
      std::snprintf(line, sizeof line, "%-15s %-20s %14.4f %14.4f\n", row.transform.c_str(), row.method.c_str(),
                    row.rotation_deg, row.translation_mm);
    } else {
      std::snprintf(line, sizeof line, "%-15s %-20s %29s  %s\n", row.transform.c_str(), row.method.c_str(), "unusable",
                    row.reason.c_str());
    }
    text += line;
  }
  return text;
}

nlohmann::json ErrorsJson(const std::vector<ErrorRow>& rows, const dataset::Provenance& meta) {
  nlohmann::json json;
  json["meta"] = nlohmann::json::object();
  for (const auto& [key, value] : meta) json["meta"][key] = value;
  json["errors"] = nlohmann::json::array();
  for (const ErrorRow& row : rows) {
    nlohmann::json entry = {{"transform", row.transform}, {"method", row.method}, {"usable", row.usable}};
    if (row.usable) {
      entry["rotation_deg"] = row.rotation_deg;
      entry["translation_mm"] = row.translation_mm;
    } else {
      entry["reason"] = row.reason;
    }
    json["errors"].push_back(entry);
  }
  return json;
}

}  // namespace rigidcal::scenarios
