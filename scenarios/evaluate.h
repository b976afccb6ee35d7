#pragma once
// Ground-truth errors of a calibration (`rigidcal evaluate`): per transform and method, the rotation
// error (degrees, geodesic) and the translation error (mm).

#include <limits>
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
  /// For an arm's X_WB: RMS over the board centre and its dots of the distance between where the
  /// estimate and the truth put each point in the arm's base frame. This is the error that
  /// matters for reaching on the board (the translation error of X_WB is that of the base origin,
  /// far away at the RCM, and is dominated by the rotation error times that lever arm). NaN for
  /// the other transforms.
  double board_points_rms_mm = std::numeric_limits<double>::quiet_NaN();
};

/// One row per estimate that has a truth to compare with; unusable estimates are rows too, with
/// their reason (a method that fails says so rather than vanishing).
/// `board` gives the points of board_points_rms_mm.
std::vector<ErrorRow> EvaluateCalibration(const dataset::CalibrationFile& calibration, const dataset::Truth& truth,
                                          const Board& board = Board{});

/// A fixed-width table for the terminal.
std::string FormatErrorTable(const std::vector<ErrorRow>& rows);

/// {"meta": {...}, "errors": [{"transform", "method", "usable", "reason", "rotation_deg", "translation_mm"}]}
nlohmann::json ErrorsJson(const std::vector<ErrorRow>& rows, const dataset::Provenance& meta);

}  // namespace rigidcal::scenarios
