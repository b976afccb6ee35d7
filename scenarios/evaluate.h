#pragma once
// Ground-truth errors of a calibration (`rigidcal evaluate`): per transform and method, the rotation
// error (degrees, geodesic) and the translation error (mm).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dataset/calibration_file.h"
#include "dataset/dataset.h"

namespace rigidcal::scenarios {

struct ErrorRow {
  std::string transform;  ///< "PSM1.X_WB", "camera.X_WC", "hand_eye.X_KC".
  std::string method;
  bool usable = false;
  std::string reason;
  double rotation_deg = 0;
  double translation_mm = 0;
};

/// One row per estimate that has a truth to compare with; unusable estimates are rows too, with
/// their reason (a method that fails says so rather than vanishing).
std::vector<ErrorRow> EvaluateCalibration(const dataset::CalibrationFile& calibration, const dataset::Truth& truth);

/// A fixed-width table for the terminal.
std::string FormatErrorTable(const std::vector<ErrorRow>& rows);

/// {"meta": {...}, "errors": [{"transform", "method", "usable", "reason", "rotation_deg", "translation_mm"}]}
nlohmann::json ErrorsJson(const std::vector<ErrorRow>& rows, const dataset::Provenance& meta);

}  // namespace rigidcal::scenarios
