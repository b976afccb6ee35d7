#include "scenarios/evaluate.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <variant>

#include "calib/error_theory.h"
#include "calib/frames.h"
#include "calib/metrics.h"
#include "scenarios/calibrate.h"

namespace rigidcal::scenarios {
namespace {

ErrorRow Compare(const std::string& transform, const std::string& method,
                 const dataset::Estimate& estimate, const Eigen::Isometry3d& truth) {
  ErrorRow row{transform, method, estimate.usable, estimate.reason, 0, 0};
  if (estimate.usable && estimate.X) {
    const TransformError error = CompareTransforms(*estimate.X, truth);
    row.rotation_deg = error.rotation_rad * 180.0 / std::numbers::pi;
    row.translation_mm = error.translation_m * 1e3;
  }
  return row;
}

// The board centre and its dots, in W: the points board_points_rms_mm is taken over.
Eigen::Matrix3Xd BoardPoints(const Board& board) {
  Eigen::Matrix3Xd p_W(3, board.dot_count() + 1);
  p_W << Eigen::Vector3d::Zero(), board.DotsInBoard();
  return p_W;
}

double BoardPointsRmsMm(const Eigen::Isometry3d& X_WB_estimate, const Eigen::Isometry3d& X_WB_truth,
                        const Board& board) {
  const Eigen::Matrix3Xd p_W = BoardPoints(board);
  const Eigen::Matrix3Xd difference = X_WB_estimate.inverse() * p_W - X_WB_truth.inverse() * p_W;
  return std::sqrt(difference.colwise().squaredNorm().mean()) * 1e3;
}

std::string Millimetres(double value) {
  if (!std::isfinite(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", value);
  return text;
}

}  // namespace

bool PredictionModelsKnob(const std::string& knob) {
  static const std::set<std::string> kModelled = {"touch_placement_mm",
                                                  "kinematic_error_mean_mm",
                                                  "depth_scale_bias",
                                                  "depth_drift_mm",
                                                  "depth_ripple_mm",
                                                  "depth_ripple_length_px",
                                                  "color_depth_extrinsic_mm",
                                                  "color_depth_extrinsic_deg",
                                                  "intrinsics_focal_px",
                                                  "intrinsics_principal_px",
                                                  "intrinsics_k1"};
  return kModelled.count(knob) > 0;
}

double PredictedBoardPointsRms(const Board& board, const std::string& method, double fle_m) {
  const Eigen::Matrix3Xd p_W = BoardPoints(board);
  double sum = 0;
  for (Eigen::Index i = 0; i < p_W.cols(); ++i) {
    const double tre = method == "rigidcal_procrustes"
                           ? PredictedTreRms(board.DotsInBoard(), fle_m, p_W.col(i))
                           : PredictedTreRmsDotOne(board, fle_m, p_W.col(i));
    sum += tre * tre;
  }
  return std::sqrt(sum / static_cast<double>(p_W.cols()));
}

std::optional<StatedNoiseModel> StatedNoiseModelOf(const dataset::Provenance& provenance) {
  std::optional<StatedNoiseModel> model;
  // A stated noise figure is a finite, non-negative length; anything else is refused by name (a
  // hand edit or a corrupted file), not read as a prediction.
  const auto length = [](const std::string& key, const std::string& value) {
    double metres = 0;
    const auto result = std::from_chars(value.data(), value.data() + value.size(), metres);
    if (result.ec != std::errc() || result.ptr != value.data() + value.size() ||
        !std::isfinite(metres) || metres < 0) {
      throw std::invalid_argument("dataset.yaml provenance." + key + ": '" + value +
                                  "' is not a length in metres (a finite number >= 0)");
    }
    return metres;
  };
  for (const auto& [key, value] : provenance) {
    if (key == kTouchFleKey) {
      if (!model) model = StatedNoiseModel{};
      model->touch_fle_m = length(key, value);
    } else if (key == kTouchSystematicKey) {
      if (!model) model = StatedNoiseModel{};
      model->touch_systematic_m = length(key, value);
    } else if (key == kCameraDepthPlaneKey) {
      if (!model) model = StatedNoiseModel{};
      model->camera_depth_plane_m = length(key, value);
    }
  }
  return model;
}

std::string SelectedHandEyeMethod(const dataset::CalibrationFile& calibration) {
  std::string arm_method = kArmMethodDotOne, camera_method = kCameraMethodDepthPlane;
  for (const auto& [key, value] : calibration.meta) {
    if (key == "arm_method") arm_method = value;
    if (key == "camera_method") camera_method = value;
  }
  return SelectedHandEyeName(arm_method, camera_method);
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A diagnostic as a number: as computed (double or int), or as read back from a file (text); NaN
// when it is neither.
double NumberOf(const dataset::DiagnosticValue& value) {
  if (const double* number = std::get_if<double>(&value)) return *number;
  if (const int* count = std::get_if<int>(&value)) return *count;
  if (const std::string* text = std::get_if<std::string>(&value)) {
    double number = kNaN;
    const auto result = std::from_chars(text->data(), text->data() + text->size(), number);
    if (result.ec == std::errc() && result.ptr == text->data() + text->size()) return number;
  }
  return kNaN;
}

// The larger of an arm estimate's predicted errors at the board centre and at dot 1, in metres; NaN
// when the file lacks either or one is not a finite number.
double PredictedTreOf(const dataset::Estimate* estimate) {
  if (estimate == nullptr) return kNaN;
  double centre_mm = kNaN, dot_1_mm = kNaN;
  for (const auto& [key, value] : estimate->diagnostics) {
    if (key == "predicted_tre_centre_mm") centre_mm = NumberOf(value);
    if (key == "predicted_tre_dot_1_mm") dot_1_mm = NumberOf(value);
  }
  if (!std::isfinite(centre_mm) || !std::isfinite(dot_1_mm)) return kNaN;
  return std::max(centre_mm, dot_1_mm) * 1e-3;
}

std::string Mm(double value_m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g mm", value_m * 1e3);
  return text;
}

}  // namespace

std::vector<std::string> FlagDisagreements(const dataset::CalibrationFile& calibration,
                                           const std::vector<ErrorRow>& rows,
                                           const PlausibilityBounds& bounds) {
  constexpr double kFloor_m = 1e-5;  // round-off of the file's numbers, far below any noise
  char factor[32];
  std::snprintf(factor, sizeof factor, "%g", bounds.disagreement_factor);
  // The bound of two registrations of one arm's touches against each other, and where it comes from.
  auto arm_bound = [&](const std::string& arm, const std::string& method,
                       double* bound_m) -> std::string {
    const dataset::EstimatesByMethod* estimates = dataset::Find(calibration.arms, arm);
    const double selected_m = estimates ? PredictedTreOf(estimates->Selected()) : kNaN;
    const double other_m =
        estimates ? PredictedTreOf(dataset::Find(estimates->by_method, method)) : kNaN;
    if (std::isfinite(selected_m) && std::isfinite(other_m)) {
      *bound_m = std::max(bounds.disagreement_factor * std::hypot(selected_m, other_m), kFloor_m);
      return std::string(factor) + " times the predicted errors in quadrature (" + Mm(selected_m) +
             " and " + Mm(other_m) + ", " + arm +
             "'s predicted_tre_* diagnostics; plausibility.disagreement_factor)";
    }
    *bound_m = bounds.disagreement_factor * bounds.touch_error_m;
    return "no predicted errors in the file: " + std::string(factor) +
           " times plausibility.touch_error_m";
  };
  std::vector<std::string> flags;
  const std::string selected_hand_eye = SelectedHandEyeMethod(calibration);
  for (const ErrorRow& row : rows) {
    if (!row.usable || !std::isfinite(row.board_points_rms_mm)) continue;
    double bound_m = 0;
    std::string basis, selected;
    if (row.transform == "camera.X_WC") {
      bound_m = bounds.max_camera_disagreement_m;
      basis =
          "plausibility.max_camera_disagreement_m: no predicted error for either camera "
          "registration";
      selected = calibration.camera ? calibration.camera->method : "";
    } else if (row.transform == "hand_eye.X_KC") {
      selected = selected_hand_eye;
      const bool chains = (row.method == kArmMethodDotOne || row.method == kArmMethodProcrustes) &&
                          (selected == kArmMethodDotOne || selected == kArmMethodProcrustes);
      if (chains) {
        basis = arm_bound(std::string(kEcm), row.method, &bound_m) +
                " (the chains differ by the ECM's registration)";
      } else {
        bound_m = bounds.max_hand_eye_disagreement_m;
        basis = "plausibility.max_hand_eye_disagreement_m: no predicted error for " + row.method;
      }
    } else {
      const std::string arm = row.transform.substr(0, row.transform.find('.'));
      if (const dataset::EstimatesByMethod* estimates = dataset::Find(calibration.arms, arm))
        selected = estimates->method;
      basis = arm_bound(arm, row.method, &bound_m);
    }
    const double disagreement_m = row.board_points_rms_mm * 1e-3;
    if (disagreement_m <= bound_m) continue;
    flags.push_back(row.transform + " " + row.method + " disagrees with the selected " + selected +
                    " by " + Mm(disagreement_m) + " at the board points, beyond " + Mm(bound_m) +
                    " (" + basis + ")");
  }
  return flags;
}

std::vector<ErrorRow> CompareWithSelected(const dataset::CalibrationFile& calibration,
                                          const Board& board) {
  // The selected estimates stand in for the truth: EvaluateCalibration's measures, relative to them.
  dataset::Truth reference;
  const auto selected =
      [](const dataset::EstimatesByMethod& estimates) -> std::optional<Eigen::Isometry3d> {
    const dataset::Estimate* estimate = estimates.Selected();
    if (!estimate || !estimate->usable || !estimate->X) return std::nullopt;
    return *estimate->X;
  };
  for (const auto& [arm, estimates] : calibration.arms) {
    if (const auto X_WB = selected(estimates)) reference.X_WB[arm] = *X_WB;
  }
  if (calibration.camera) reference.X_WC = selected(*calibration.camera);
  // The selected hand-eye is the paper's chain through the selected arm and camera methods (its key
  // is the arm method's, or rigidcal_colour_range's with that camera method: scenarios/calibrate.cc).
  const std::string hand_eye_method = SelectedHandEyeMethod(calibration);
  if (const dataset::Estimate* X_KC = dataset::Find(calibration.hand_eye, hand_eye_method);
      X_KC && X_KC->usable && X_KC->X && reference.X_WC) {
    reference.X_KC = *X_KC->X;
  }
  std::vector<ErrorRow> rows;
  for (ErrorRow& row : EvaluateCalibration(calibration, reference, board)) {
    const bool is_reference =
        (row.transform == "camera.X_WC" && calibration.camera &&
         row.method == calibration.camera->method) ||
        (row.transform == "hand_eye.X_KC" && reference.X_KC && row.method == hand_eye_method);
    bool is_arm_reference = false;
    for (const auto& [arm, estimates] : calibration.arms) {
      if (row.transform == arm + ".X_WB" && row.method == estimates.method) is_arm_reference = true;
    }
    if (!is_reference && !is_arm_reference) rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<ErrorRow> EvaluateCalibration(const dataset::CalibrationFile& calibration,
                                          const dataset::Truth& truth, const Board& board,
                                          std::optional<StatedNoiseModel> stated_noise) {
  std::vector<ErrorRow> rows;
  for (const auto& [arm, result] : calibration.arms) {
    const auto it = truth.X_WB.find(arm);
    if (it == truth.X_WB.end()) continue;
    for (const auto& [method, estimate] : result.by_method) {
      ErrorRow row = Compare(arm + ".X_WB", method, estimate, it->second);
      if (row.usable) row.board_points_rms_mm = BoardPointsRmsMm(*estimate.X, it->second, board);
      if (stated_noise) {
        const double random_m = PredictedBoardPointsRms(board, method, stated_noise->touch_fle_m);
        row.predicted_board_points_rms_mm =
            std::hypot(random_m, stated_noise->touch_systematic_m) * 1e3;
      }
      rows.push_back(row);
    }
  }
  // The camera and the hand-eye are judged at the same board points as seen by the true camera at
  // capture 0 (p_C = X_CW p_W): where the estimate puts them in W, and in K.
  const std::optional<Eigen::Matrix3Xd> p_C =
      truth.X_WC ? std::optional<Eigen::Matrix3Xd>(truth.X_WC->inverse() * BoardPoints(board))
                 : std::nullopt;
  auto rms_mm = [](const Eigen::Matrix3Xd& difference) {
    return std::sqrt(difference.colwise().squaredNorm().mean()) * 1e3;
  };
  const double camera_m = stated_noise && stated_noise->camera_depth_plane_m
                              ? *stated_noise->camera_depth_plane_m
                              : std::numeric_limits<double>::quiet_NaN();
  // The stereo camera methods predict their own error from their corners (predicted_dots_mm,
  // scenarios/stereo_calibrate.h: the generated dots and the point above, first order), by method.
  std::map<std::string, double> own_prediction_m;
  if (calibration.camera) {
    for (const auto& [method, estimate] : calibration.camera->by_method) {
      // In memory a number; read back from a calibration file, its text.
      for (const auto& [key, value] : estimate.diagnostics) {
        if (key != "predicted_dots_mm") continue;
        double mm = std::numeric_limits<double>::quiet_NaN();
        if (std::holds_alternative<double>(value)) {
          mm = std::get<double>(value);
        } else if (std::holds_alternative<std::string>(value)) {
          const std::string& text = std::get<std::string>(value);
          const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), mm);
          if (error != std::errc() || end != text.data() + text.size())
            mm = std::numeric_limits<double>::quiet_NaN();
        }
        if (std::isfinite(mm)) own_prediction_m[method] = mm * 1e-3;
      }
    }
  }
  auto predicted_camera_m = [&](const std::string& method) {
    const auto own = own_prediction_m.find(method);
    if (own != own_prediction_m.end()) return own->second;
    return method == "rigidcal" ? camera_m : std::numeric_limits<double>::quiet_NaN();
  };
  const double stereo_m = predicted_camera_m(kCameraMethodStereo);
  if (calibration.camera && truth.X_WC) {
    for (const auto& [method, estimate] : calibration.camera->by_method) {
      ErrorRow row = Compare("camera.X_WC", method, estimate, *truth.X_WC);
      if (row.usable) row.board_points_rms_mm = rms_mm(*estimate.X * *p_C - *truth.X_WC * *p_C);
      const double predicted_m = predicted_camera_m(method);
      if (std::isfinite(predicted_m)) row.predicted_board_points_rms_mm = predicted_m * 1e3;
      rows.push_back(row);
    }
  }
  if (truth.X_KC) {
    for (const auto& [method, estimate] : calibration.hand_eye) {
      ErrorRow row = Compare("hand_eye.X_KC", method, estimate, *truth.X_KC);
      if (row.usable && p_C)
        row.board_points_rms_mm = rms_mm(*estimate.X * *p_C - *truth.X_KC * *p_C);
      // A stereo dataset's paper chains go through the stereo registration; the chain named by
      // a stereo camera method through that method and the paper's ECM registration.
      const bool paper_chain = method == "rigidcal" || method == "rigidcal_procrustes";
      double chain_camera_m = std::numeric_limits<double>::quiet_NaN();
      if (paper_chain) {
        chain_camera_m = std::isfinite(stereo_m) ? stereo_m : camera_m;
      } else if (const auto own = own_prediction_m.find(method); own != own_prediction_m.end()) {
        chain_camera_m = own->second;
      }
      if (stated_noise && std::isfinite(chain_camera_m)) {
        const std::string ecm_method = paper_chain ? method : "rigidcal";
        const double ecm_m =
            std::hypot(PredictedBoardPointsRms(board, ecm_method, stated_noise->touch_fle_m),
                       stated_noise->touch_systematic_m);
        row.predicted_board_points_rms_mm = std::hypot(ecm_m, chain_camera_m) * 1e3;
      }
      rows.push_back(row);
    }
  }
  return rows;
}

std::string FormatErrorTable(const std::vector<ErrorRow>& rows) {
  std::string text;
  char line[512];
  std::snprintf(line, sizeof line, "%-15s %-20s %14s %14s %12s %14s\n", "transform", "method",
                "rotation_deg", "translation_mm", "board_mm", "predicted_mm");
  text += line;
  for (const ErrorRow& row : rows) {
    if (row.usable) {
      std::snprintf(line, sizeof line, "%-15s %-20s %14.4f %14.4f %12s %14s\n",
                    row.transform.c_str(), row.method.c_str(), row.rotation_deg, row.translation_mm,
                    Millimetres(row.board_points_rms_mm).c_str(),
                    Millimetres(row.predicted_board_points_rms_mm).c_str());
    } else {
      std::snprintf(line, sizeof line, "%-15s %-20s %29s  %s\n", row.transform.c_str(),
                    row.method.c_str(), "unusable", row.reason.c_str());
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
    nlohmann::json entry = {
        {"transform", row.transform}, {"method", row.method}, {"usable", row.usable}};
    if (row.usable) {
      entry["rotation_deg"] = row.rotation_deg;
      entry["translation_mm"] = row.translation_mm;
      if (std::isfinite(row.board_points_rms_mm))
        entry["board_points_rms_mm"] = row.board_points_rms_mm;
    } else {
      entry["reason"] = row.reason;
    }
    if (std::isfinite(row.predicted_board_points_rms_mm)) {
      entry["predicted_board_points_rms_mm"] = row.predicted_board_points_rms_mm;
    }
    json["errors"].push_back(entry);
  }
  return json;
}

}  // namespace rigidcal::scenarios
