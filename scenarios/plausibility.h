#pragma once
// Plausibility gates (docs/plausibility.md): what a calibration of a dVRK cell can be, whatever the
// data say. The readers check that every number is well formed; these check that the numbers are
// those of a dVRK, a camera on its endoscope and a touching adapter, so that a reading 1 km off, a
// mistyped adapter offset or a hand-eye solution that does not fit its motions is a reason in the
// calibration's verdict rather than a "usable" result. Library code: each gate returns its reason
// (empty when the value passes), the caller decides what it makes unusable.

#include <Eigen/Geometry>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>

#include "dataset/dataset.h"

namespace rigidcal::scenarios {

/// The bounds, with their defaults and where they come from. Readable from a YAML file
/// (ReadPlausibilityBounds; docs/plausibility.md lists the keys), recorded in the calibration's
/// meta (PlausibilityMeta).
struct PlausibilityBounds {
  /// Added to each arm's nominal reach, the largest distance of its tip from its RCM within its
  /// joint limits (kinematics::MaxTipDistance_m: PSM 0.2335 m, ECM 0.2557 m from facts.md's DH
  /// table). The dVRK reports the nominal kinematics of its joint readings, so a reading of an arm
  /// relative to its RCM is within the nominal reach; the margin covers readings a little past the
  /// soft joint limits and instruments a few centimetres longer than the Large Needle Driver.
  double reach_margin_m = 0.05;
  /// |p_KC|, the camera's distance from the ECM tip, for every hand-eye estimate. The camera rides
  /// on a 3-D printed mount on the endoscope (method.md): the simulated cell's sits 0.156 m from
  /// the tip; half a metre is beyond any mount on a 0.4 m endoscope.
  double max_camera_offset_m = 0.5;
  /// |p_KA|, the touching adapter tip's distance from the ECM tip (dataset.yaml ecm_adapter.X_KA):
  /// a fine tip fitted to the endoscope's end (the simulated cell's is 0.03 m).
  double max_adapter_offset_m = 0.1;
  /// The 3-D RMS touch error assumed when the dataset states none (predicted.touch_fle_m) or a
  /// smaller one: the dVRK's largest error reaching fiducials, 2.72 mm (Kwartowitz et al. 2006,
  /// facts.md), taken as an RMS, so conservative against its 1.02 mm mean.
  double touch_error_m = 2.72e-3;
  /// Layout residual bounds, in units of that touch error FLE: the all-dots (Procrustes) fit's
  /// layout RMS at most layout_rms_factor times the expected FRE, sqrt(1 - 2/N) FLE (Fitzpatrick
  /// et al., calib/error_theory.h), and any one dot at most layout_max_factor times FLE. For
  /// Gaussian touches the RMS bound is exceeded with probability below 1e-20 (chi-square with
  /// 3N - 6 = 18 degrees of freedom at 9 times its mean, N = 8), one dot's bound (6.9 sigma per
  /// axis) below 1e-9.
  double layout_rms_factor = 3.0;
  double layout_max_factor = 4.0;
  /// The AX = XB estimates' RMS residuals over all capture pairs (calib/hand_eye.h). Their misfit
  /// is the marker pose's tilt error (about 0.5 degrees at the D435's range, README) and the ECM's
  /// kinematic error (about 1 mm): the rendered default cell gives 0.54 degrees and 3.1 mm, the
  /// noise sweeps' 5500 fast-mode trials at most 2.0 degrees and 12.4 mm (docs/plausibility.md).
  double max_hand_eye_rotation_residual_rad = 5.0 * std::numbers::pi / 180.0;
  double max_hand_eye_translation_residual_m = 0.03;
  /// `evaluate` without a truth: an estimate disagreeing with the selected one of its transform
  /// (RMS over the board points, scenarios/evaluate.h) by more than disagreement_factor times the
  /// predicted errors of both in quadrature (the arms' predicted_tre_* diagnostics, the larger of
  /// centre and dot 1) is flagged; floor 0.01 mm for round-off.
  double disagreement_factor = 3.0;
  /// Where no prediction exists: the camera registrations against each other (they differ by the
  /// depth scale bias times the range: the D435 is specified to 2 % of range, 7.4 mm at the cell's
  /// 0.37 m; the sweeps' -4 % level gives 18 mm), and any hand-eye estimate against the selected
  /// chain (the AX = XB methods' error depends on the ECM's small RCM motions: 6-8 mm on the
  /// rendered default cell, up to 44 mm over the sweeps' fast-mode trials).
  double max_camera_disagreement_m = 0.025;
  double max_hand_eye_disagreement_m = 0.1;
};

/// Reads the bounds from a YAML file: a map `plausibility:` holding any of the keys of
/// docs/plausibility.md (those not given keep their defaults). Throws dataset::InputError for a
/// missing or malformed file, an unknown key, a number that is not finite or not positive.
PlausibilityBounds ReadPlausibilityBounds(const std::filesystem::path& file);

/// The bounds as meta entries "plausibility.KEY" (the YAML keys), for the calibration file.
dataset::Provenance PlausibilityMeta(const PlausibilityBounds& bounds);

/// Why a reading of `arm` (measured_cp of its tip, in its base frame: metres) cannot be one of a
/// dVRK arm relative to its RCM: not finite, or farther from the base than the arm's nominal reach
/// plus bounds.reach_margin_m. Empty when it can. `where` names the reading ("touches.csv:5
/// (PSM1, dot 3)"). Throws std::invalid_argument for an arm that is not PSM1, PSM2 or ECM.
std::string WhyOutOfReach(const std::string& arm, const Eigen::Isometry3d& X_BTip,
                          const std::string& where, const PlausibilityBounds& bounds);

/// Why the adapter tip offset X_KA cannot be a touching adapter on the endoscope: not finite, or
/// |p_KA| above bounds.max_adapter_offset_m. Empty when it can.
std::string WhyAdapterImplausible(const Eigen::Isometry3d& X_KA, const PlausibilityBounds& bounds);

/// Why X_KC cannot be the camera's pose on the ECM tip: not finite, or |p_KC| above
/// bounds.max_camera_offset_m. Empty when it can.
std::string WhyCameraOffsetImplausible(const Eigen::Isometry3d& X_KC,
                                       const PlausibilityBounds& bounds);

/// Why an AX = XB estimate does not fit its motions: a residual that is not finite or above its
/// bound (radians, metres: HandEyeSummary's RMS residuals). Empty when it fits.
std::string WhyHandEyeResidualsImplausible(double rotation_residual_rad,
                                           double translation_residual_m,
                                           const PlausibilityBounds& bounds);

/// The touch error the layout bounds use: the larger of the stated one (metres; absent when the
/// dataset states none) and bounds.touch_error_m.
double LayoutTouchError_m(std::optional<double> stated_touch_fle_m,
                          const PlausibilityBounds& bounds);

/// Why the touches of one arm do not fit the board's layout: the all-dots fit's layout RMS or its
/// largest dot residual (metres, over `dots` dots) beyond the bounds for touch error fle_m. Empty
/// when they fit.
std::string WhyLayoutImplausible(double layout_rms_m, double layout_max_m, int dots, double fle_m,
                                 const PlausibilityBounds& bounds);

}  // namespace rigidcal::scenarios
