#pragma once
// Ground-truth errors of a calibration (`rigidcal evaluate`): per transform and method, the
// rotation error (degrees, geodesic) and the translation error (mm).

#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dataset/calibration_file.h"
#include "dataset/dataset.h"
#include "scenarios/plausibility.h"

namespace rigidcal::scenarios {

struct ErrorRow {
  std::string transform;  ///< "PSM1.X_WB", "camera.X_WC", "hand_eye.X_KC".
  std::string method;
  bool usable = false;
  std::string reason;
  double rotation_deg = 0;
  double translation_mm = 0;
  /// RMS over the board centre and its dots of the distance between where the estimate and the
  /// truth put each point: for an arm's X_WB in the arm's base frame, for X_WC in W and for X_KC in
  /// K (the points as the true camera sees them at capture 0). This is the error that matters for
  /// reaching on the board: a transform's translation error is that of a far-away origin (the RCM,
  /// the camera) and is dominated by its rotation error times that lever arm.
  double board_points_rms_mm = std::numeric_limits<double>::quiet_NaN();
  /// What the error theory predicts for board_points_rms_mm from the noise settings (facts.md):
  /// Fitzpatrick-West for rigidcal_procrustes, this project's first-order derivation for the paper's
  /// construction (calib/error_theory.h), RMS over the same points. NaN when the dataset does not
  /// state its touch error (provenance keys below). For the paper's camera registration
  /// (camera rigidcal) the depth-bias term below; for the paper's hand-eye chains (rigidcal,
  /// rigidcal_procrustes) the ECM registration's and the camera's predictions in quadrature (first
  /// order, independent errors). NaN where no theory applies (the AX = XB methods, whose error
  /// depends on the motions: the sweeps measure it).
  double predicted_board_points_rms_mm = std::numeric_limits<double>::quiet_NaN();
};

/// What a generator states of its own noise model in the dataset provenance, in metres: the 3-D RMS
/// of the independent part of each touch's error, sqrt(<FLE^2>), and the RMS of a systematic part
/// common to all touches of an arm (its kinematic error over the small board), which adds to the
/// registration error in quadrature and is not reduced by more dots.
inline constexpr const char* kTouchFleKey = "predicted.touch_fle_m";
inline constexpr const char* kTouchSystematicKey = "predicted.touch_systematic_m";

/// And the error of the paper's camera registration (the depth-plane alignment) at the board, in
/// metres: the depth scale bias times the range, which dominates it.
inline constexpr const char* kCameraDepthPlaneKey = "predicted.camera_depth_plane_m";

/// What the noise settings predict, as a dataset's generator states them.
struct StatedNoiseModel {
  double touch_fle_m = 0;                      ///< kTouchFleKey
  double touch_systematic_m = 0;               ///< kTouchSystematicKey
  std::optional<double> camera_depth_plane_m;  ///< Absent when the generator does not say.
};

/// One row per estimate that has a truth to compare with; unusable estimates are rows too, with
/// their reason (a method that fails says so rather than vanishing).
/// `board` gives the points of board_points_rms_mm.
/// `board` gives the points of board_points_rms_mm; `stated_noise`, when known, the predictions
/// sqrt(theory(fle)^2 + systematic^2).
std::vector<ErrorRow> EvaluateCalibration(
    const dataset::CalibrationFile& calibration, const dataset::Truth& truth,
    const Board& board = Board{}, std::optional<StatedNoiseModel> stated_noise = std::nullopt);

/// Without a truth (a dataset recorded on a real robot): what the calibration says about itself.
/// Every estimate is compared with the selected one of its transform (the file's `method` of each
/// arm, of the camera and of the hand-eye), with the same measures as against a truth. It bounds
/// nothing by itself, but methods that should agree and do not (the paper's chain against
/// Tsai-Lenz by many millimetres, two arm registrations of the same touches by more than their
/// predicted errors) say that something in the data is wrong. Rows of the selected estimates
/// themselves are left out; an arm or camera without a usable selection has no reference and is
/// left out too.
std::vector<ErrorRow> CompareWithSelected(const dataset::CalibrationFile& calibration,
                                          const Board& board = Board{});

/// The key of the selected hand-eye estimate: the paper's chain through the file's arm and camera
/// methods (meta arm_method, camera_method): the arm method's key, or rigidcal_colour_range's.
std::string SelectedHandEyeMethod(const dataset::CalibrationFile& calibration);

/// The disagreements of CompareWithSelected's rows (`rows`, of `calibration`) beyond their bounds,
/// each in words with its value, its bound and where the bound comes from; empty when none is.
/// The measure is board_points_rms_mm. Bounds (docs/plausibility.md):
///   - an arm's other registration, and the paper's chain through the other arm method:
///     bounds.disagreement_factor times the predicted errors of both in quadrature (the arm's
///     predicted_tre_centre_mm and predicted_tre_dot_1_mm diagnostics, the larger of the two; the
///     ECM's for the chains), at least 0.01 mm; without predictions in the file, the factor times
///     bounds.touch_error_m;
///   - the other camera registration: bounds.max_camera_disagreement_m;
///   - every other hand-eye estimate (AX = XB, the colour-range chain): no theory predicts their
///     error, bounds.max_hand_eye_disagreement_m.
std::vector<std::string> FlagDisagreements(const dataset::CalibrationFile& calibration,
                                           const std::vector<ErrorRow>& rows,
                                           const PlausibilityBounds& bounds = {});

/// Whether the predictions above model the effect of the cell's noise knob `knob` (sim/config.h's
/// NoiseConfig names): the touches' placement and the arms' kinematic error (the arm
/// registrations), the depth scale bias and the camera unit's systematic errors (the paper's
/// camera registration, calib/error_theory.h). Every other knob's effect is left out of them (the
/// backlash, the servo's repeatability, the touch bias, the board's print scale, the white depth
/// and colour noise, the depth image's validity masks, the stereo knobs: the stereo methods'
/// predictions assume 0.1 px corners whatever the cell), so a sweep over it shows the theory at
/// the other knobs' prediction.
bool PredictionModelsKnob(const std::string& knob);

/// The touch error model a dataset's provenance states, if it does.
std::optional<StatedNoiseModel> StatedNoiseModelOf(const dataset::Provenance& provenance);

/// The predicted RMS error over the board centre and dots of an arm registration by `method`
/// (rigidcal or rigidcal_procrustes) with touches of 3-D RMS error fle_m; metres.
double PredictedBoardPointsRms(const Board& board, const std::string& method, double fle_m);

/// A fixed-width table for the terminal.
std::string FormatErrorTable(const std::vector<ErrorRow>& rows);

/// {"meta": {...}, "errors": [{"transform", "method", "usable", "reason", "rotation_deg",
/// "translation_mm"}]}
nlohmann::json ErrorsJson(const std::vector<ErrorRow>& rows, const dataset::Provenance& meta);

}  // namespace rigidcal::scenarios
