#include "scenarios/calibrate.h"

#include <map>
#include <numbers>
#include <string_view>
#include <sstream>
#include <stdexcept>

#include "calib/board_frame.h"
#include "calib/camera_registration.h"
#include "calib/error_theory.h"
#include "calib/hand_eye.h"
#include "calib/opencv/opencv_hand_eye.h"
#include "calib/version.h"

namespace rigidcal::scenarios {
namespace {

using dataset::Diagnostics;
using dataset::Estimate;

constexpr double kMm = 1e3;
constexpr double kDeg = 180.0 / std::numbers::pi;

// The points an arm recorded, in its base frame. The ECM touches with its adapter: p = X_BkK p_KA.
BoardPoints ArmPoints(const dataset::Dataset& dataset, const std::string& arm) {
  const std::vector<dataset::Touch> touches = dataset.TouchesOf(arm);
  BoardPoints points;
  points.p_FD.resize(3, dataset.board.dot_count());
  for (const dataset::Touch& touch : touches) {
    const Eigen::Vector3d p_B = arm == "ECM" ? AdapterTipInBase(touch.X_BTip, dataset.X_KA)
                                             : Eigen::Vector3d(touch.X_BTip.translation());
    if (touch.dot == 0) {
      points.p_FAbove = p_B;
    } else {
      points.p_FD.col(touch.dot - 1) = p_B;
    }
  }
  return points;
}

Diagnostics BoardFrameDiagnostics(const BoardFrameSummary& s) {
  return {{"dots_used", s.dots_used},
          {"plane_rms_mm", s.plane_rms_m * kMm},
          {"singular_value_1_mm", s.singular_values_m[0] * kMm},
          {"singular_value_2_mm", s.singular_values_m[1] * kMm},
          {"singular_value_3_mm", s.singular_values_m[2] * kMm},
          {"layout_rms_mm", s.layout_rms_m * kMm},
          {"layout_max_mm", s.layout_max_m * kMm},
          {"above_distance_mm", s.above_distance_m * kMm}};
}

Estimate ToEstimate(const BoardFrameEstimate& estimate, bool invert) {
  Estimate out;
  out.usable = estimate.summary.usable;
  out.reason = estimate.summary.reason;
  if (out.usable) out.X = invert ? estimate.X_FW.inverse() : estimate.X_FW;
  out.diagnostics = BoardFrameDiagnostics(estimate.summary);
  return out;
}

Estimate ToEstimate(const HandEyeEstimate& estimate) {
  Estimate out;
  out.usable = estimate.summary.usable;
  out.reason = estimate.summary.reason;
  if (out.usable) out.X = estimate.X_KC;
  const HandEyeSummary& s = estimate.summary;
  out.diagnostics = {{"captures_used", s.captures_used},
                     {"pairs_used", s.pairs_used},
                     {"rotation_condition", s.rotation_condition},
                     {"rotation_residual_deg", s.rotation_residual_rad * kDeg},
                     {"translation_residual_mm", s.translation_residual_m * kMm}};
  return out;
}

// Adds the error the data themselves predict: the localisation error estimated from the
// all-dots fit's residual (<FRE^2> = (1 - 2/N) <FLE^2>, Fitzpatrick et al.), and the target
// registration error that FLE implies at the board centre and at a dot (facts.md).
void AddPredictedErrors(const Board& board, const BoardFrameSummary& procrustes, bool dot_one, Estimate* estimate) {
  if (!procrustes.usable) return;
  const int n = board.dot_count();
  const double fle_m = procrustes.layout_rms_m / std::sqrt(1.0 - 2.0 / n);
  const Eigen::Vector3d dot_1 = board.DotsInBoard().col(0);
  auto predict = [&](const Eigen::Vector3d& target) {
    return dot_one ? PredictedTreRmsDotOne(board, fle_m, target) : PredictedTreRms(board.DotsInBoard(), fle_m, target);
  };
  estimate->diagnostics.emplace_back("fle_estimate_mm", fle_m * kMm);
  estimate->diagnostics.emplace_back("predicted_tre_centre_mm", predict(Eigen::Vector3d::Zero()) * kMm);
  estimate->diagnostics.emplace_back("predicted_tre_dot_1_mm", predict(dot_1) * kMm);
}

Estimate NotRun(const std::string& reason) { return Estimate{false, reason, std::nullopt, {}}; }

}  // namespace

const std::vector<std::string>& HandEyeMethods() {
  static const std::vector<std::string> methods = [] {
    std::vector<std::string> all = {kArmMethodDotOne, kArmMethodProcrustes, "tsai"};
    for (OpenCvHandEyeMethod method : AllOpenCvHandEyeMethods()) all.emplace_back(OpenCvHandEyeKey(method));
    return all;
  }();
  return methods;
}

MarkerPoses MarkerPosesFromCaptures(const dataset::Dataset& dataset) {
  MarkerPoses poses;
  poses.source = "captures.csv marker columns";
  for (const dataset::Capture& capture : dataset.captures) poses.X_CM_per_capture.push_back(capture.X_CM);
  if (!dataset.captures.empty()) {
    poses.X_CM_calibration = dataset.captures[0].X_CM;
    if (!poses.X_CM_calibration) poses.reason = "capture 0 has no marker pose";
  } else {
    poses.reason = "captures.csv has no capture";
  }
  return poses;
}

CalibrationOutcome Calibrate(const dataset::Dataset& dataset, const MarkerPoses& marker_poses,
                             const CalibrateOptions& options) {
  if (options.arm_method != kArmMethodDotOne && options.arm_method != kArmMethodProcrustes) {
    throw std::invalid_argument("unknown arm method '" + options.arm_method + "' (rigidcal or rigidcal_procrustes)");
  }
  CalibrationOutcome outcome;
  dataset::CalibrationFile& file = outcome.file;
  file.meta = {{"generator", "rigidcal calibrate"},
               {"version", Version()},
               {"source_revision", SourceRevision()},
               {"dataset", dataset.folder.string()},
               {"arm_method", options.arm_method},
               {"marker_poses", marker_poses.source}};
  for (const auto& [key, value] : dataset.provenance) file.meta.emplace_back("dataset_provenance." + key, value);

  // Step 1 for every arm, both methods. X_BW from the touches; the file keeps X_WB.
  std::map<std::string, std::map<std::string, BoardFrameEstimate>> arm_estimates;
  for (const std::string& arm : dataset.arms) {
    const BoardPoints points = ArmPoints(dataset, arm);
    auto& estimates = arm_estimates[arm];
    estimates[kArmMethodDotOne] = EstimateBoardFrameByDotOne(points, dataset.board);
    estimates[kArmMethodProcrustes] = EstimateBoardFrameByProcrustes(points, dataset.board);
    dataset::ArmCalibration result;
    result.method = options.arm_method;
    for (const char* method : {kArmMethodDotOne, kArmMethodProcrustes}) {
      Estimate estimate = ToEstimate(estimates[method], /*invert=*/true);
      AddPredictedErrors(dataset.board, estimates[kArmMethodProcrustes].summary, std::string_view(method) == kArmMethodDotOne, &estimate);
      result.by_method.emplace_back(method, std::move(estimate));
    }
    const BoardFrameSummary& selected = estimates[options.arm_method].summary;
    if (!selected.usable) outcome.failures.push_back(arm + " (" + options.arm_method + "): " + selected.reason);
    file.arms.emplace_back(arm, std::move(result));
  }

  // Step 2: the board in the camera at capture 0.
  std::optional<BoardFrameEstimate> camera;
  if (marker_poses.X_CM_calibration) {
    camera = EstimateBoardFrameInCamera(*marker_poses.X_CM_calibration, dataset.board);
    Estimate estimate = ToEstimate(*camera, /*invert=*/true);
    estimate.diagnostics.emplace_back("marker_pose_source", marker_poses.source);
    for (const auto& entry : marker_poses.diagnostics) estimate.diagnostics.push_back(entry);
    if (!estimate.usable) outcome.failures.push_back("camera: " + estimate.reason);
    file.camera = std::move(estimate);
  } else if (!dataset.captures.empty()) {
    file.camera = NotRun(marker_poses.reason);
    file.camera->diagnostics = marker_poses.diagnostics;
    outcome.failures.push_back("camera: " + marker_poses.reason);
  }

  // Step 3: the paper's hand-eye, through each arm method's ECM registration.
  const bool has_ecm = arm_estimates.count("ECM") > 0;
  for (const char* method : {kArmMethodDotOne, kArmMethodProcrustes}) {
    if (!has_ecm || !camera) {
      file.hand_eye.emplace_back(method, NotRun(!has_ecm ? "the dataset has no ECM touches" : "no camera registration"));
      continue;
    }
    const BoardFrameEstimate& ecm = arm_estimates["ECM"][method];
    if (!ecm.summary.usable || !camera->summary.usable) {
      file.hand_eye.emplace_back(method, NotRun(!ecm.summary.usable ? "ECM registration unusable: " + ecm.summary.reason
                                                                    : "camera registration unusable"));
      continue;
    }
    Estimate estimate;
    estimate.usable = true;
    estimate.X = HandEyeFromBoard(ecm.X_FW, dataset.captures[0].X_BkK, camera->X_FW);
    estimate.diagnostics = {{"captures_used", 1}};
    file.hand_eye.emplace_back(method, std::move(estimate));
  }

  // The AX = XB baselines, on every capture's colour-only marker pose.
  HandEyeMotions motions;
  std::string why_no_motions;
  for (size_t j = 0; j < dataset.captures.size(); ++j) {
    if (!marker_poses.X_CM_per_capture[j]) {
      why_no_motions = "capture " + std::to_string(j) + " has no marker pose";
      break;
    }
    motions.X_BkK.push_back(dataset.captures[j].X_BkK);
    motions.X_CM.push_back(*marker_poses.X_CM_per_capture[j]);
  }
  if (why_no_motions.empty() && dataset.captures.size() <= 1) {
    why_no_motions = "not run: captures.csv has no ECM motions (AX = XB needs at least 3 captures)";
  } else if (why_no_motions.empty()) {
    const std::string degenerate = WhyMotionsDegenerate(motions);
    if (!degenerate.empty()) {
      why_no_motions = degenerate;
      outcome.failures.push_back("AX = XB (captures.csv rows 0.." + std::to_string(dataset.captures.size() - 1) + "): " + degenerate);
    }
  }
  if (!why_no_motions.empty()) {
    for (size_t k = 2; k < HandEyeMethods().size(); ++k) file.hand_eye.emplace_back(HandEyeMethods()[k], NotRun(why_no_motions));
  } else {
    file.hand_eye.emplace_back("tsai", ToEstimate(SolveHandEyeTsaiLenz(motions)));
    for (OpenCvHandEyeMethod method : AllOpenCvHandEyeMethods()) {
      file.hand_eye.emplace_back(std::string(OpenCvHandEyeKey(method)), ToEstimate(SolveHandEyeOpenCv(motions, method)));
    }
  }
  return outcome;
}

}  // namespace rigidcal::scenarios
