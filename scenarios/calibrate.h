#pragma once
// The calibration job (`rigidcal calibrate`): every method of ../shared/method.md run on one
// dataset, with each estimate's diagnostics. Library code: it returns what it found, the command
// line decides what to print and whether to write.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dataset/calibration_file.h"
#include "dataset/dataset.h"
#include "scenarios/plausibility.h"

namespace rigidcal::scenarios {

/// Arm registration methods: the paper's construction and the all-dots variant.
inline constexpr const char* kArmMethodDotOne = "rigidcal";
inline constexpr const char* kArmMethodProcrustes = "rigidcal_procrustes";

/// The extra comparison row: the project's Tsai-Lenz on depth-aligned marker poses.
inline constexpr const char* kTsaiDepth = "tsai_depth";

/// The practitioner's AX = XB baseline: the ChArUco session's captures
/// (charuco_captures.csv), each target pose X_CT from its corners. Tsai-Lenz and OpenCV's Park on
/// all of them; the refinement after outlier rejection on Tsai-Lenz's AX = XB residuals
/// (calib/hand_eye_refinement.h), over every kept capture's corner reprojection error.
inline constexpr const char* kTsaiCharuco = "tsai_charuco";
inline constexpr const char* kOpenCvParkCharuco = "opencv_park_charuco";
inline constexpr const char* kRefinedCharuco = "refined_charuco";

/// Hand-eye methods, in table order: the paper's chain through each arm method, the project's
/// Tsai-Lenz, then OpenCV 4.6's solvers (and, with images, rigidcal_colour_range and tsai_depth
/// after them).
const std::vector<std::string>& HandEyeMethods();

/// Camera registration methods (Step 2), by how the marker pose at capture 0 is measured:
///   rigidcal               method.md Step 2.2: the marker centre where its viewing ray meets the
///                          depth plane, the plane's normal as the marker's z (or, without images,
///                          the marker pose given in captures.csv)
///   rigidcal_colour_range  the depth plane's orientation, the colour pose's range: immune to a
///                          depth scale bias (the D435's absolute accuracy is 2 % of range)
///   stereo_aruco           a stereo dataset's (no depth): the marker's corners triangulated from
///                          the rectified pair, the plane fitted to them (scenarios/stereo_calibrate.h);
///                          its default method, and the paper's chain goes through it
///   stereo_sgbm            a stereo dataset's second: the paper's depth alignment on the depth of
///                          the rectified pair's dense matching (vision/stereo_depth.h)
///   stereo_left            a stereo dataset's third: the left eye alone, the marker's pose from
///                          its four corners (what a monocular camera has; its predicted error
///                          in calib/marker_pose_error.h)
///   stereo_joint           a stereo dataset's fourth: the marker's pose fitted to both eyes'
///                          corners at once (calib/stereo_pose.h)
///   stereo_charuco         a stereo dataset's on a board with the ChArUco pattern, in
///                          stereo_aruco's place (its default, the paper's chain through it):
///                          the patch's chessboard corners triangulated, the plane and the
///                          in-plane fit of their layout (calib/stereo_target.h); stereo_left
///                          and stereo_joint then read the patch's corners, stereo_sgbm's
///                          alignment (it reads the single marker) refuses such a board
inline constexpr const char* kCameraMethodDepthPlane = "rigidcal";
inline constexpr const char* kCameraMethodColourRange = "rigidcal_colour_range";
inline constexpr const char* kCameraMethodStereo = "stereo_aruco";
inline constexpr const char* kCameraMethodStereoDense = "stereo_sgbm";
inline constexpr const char* kCameraMethodStereoLeft = "stereo_left";
inline constexpr const char* kCameraMethodStereoJoint = "stereo_joint";
inline constexpr const char* kCameraMethodStereoCharuco = "stereo_charuco";

/// The hand-eye estimate that a calibration with these arm and camera methods selects: the
/// paper's chain through the arm method and the dataset's first camera method (rigidcal, or
/// stereo_aruco for a stereo dataset), named by the arm method; through another camera method
/// (rigidcal_colour_range, stereo_sgbm, stereo_left, stereo_joint), the chain named by that camera
/// method.
std::string SelectedHandEyeName(const std::string& arm_method, const std::string& camera_method);

/// One measurement of the marker pose at the calibration capture.
struct CameraMeasurement {
  std::string method;                     ///< One of the kCameraMethod names.
  std::optional<Eigen::Isometry3d> X_CM;  ///< Absent when it could not be measured.
  std::string source;                     ///< In words, for the result's meta data.
  dataset::Diagnostics diagnostics;
  std::string reason;  ///< Why X_CM is absent.
};

/// One ChArUco capture as the camera measured it.
struct CharucoObservation {
  std::vector<int> ids;         ///< Corner ids seen (calib/charuco_target.h), ascending.
  Eigen::Matrix2Xd corners_px;  ///< Where (column k: corner ids[k]); empty without an image.
  std::optional<Eigen::Isometry3d> X_CT;  ///< The target's pose from them; absent when unusable.
  std::string reason;                     ///< Why X_CT is absent.
};

/// The camera's measurements of the marker.
struct MarkerPoses {
  /// Capture 0, one entry per camera method available (the first is the paper's).
  std::vector<CameraMeasurement> calibration;
  /// For AX = XB: one marker pose per capture (colour only, as those methods are used in practice).
  std::vector<std::optional<Eigen::Isometry3d>> X_CM_per_capture;
  /// The same, aligned on depth: the extra row `tsai_depth`. Empty when the captures have no depth.
  std::vector<std::optional<Eigen::Isometry3d>> X_CM_depth_per_capture;
  /// The ChArUco session, one per charuco_captures.csv row: from the images (corners and pose) or
  /// the file's target columns (pose only). Empty without a session.
  std::vector<CharucoObservation> charuco;
};

/// The marker poses given in captures.csv.
MarkerPoses MarkerPosesFromCaptures(const dataset::Dataset& dataset);

/// The marker poses measured on the images of the captures (vision/camera_pipeline.h): capture 0
/// by both camera methods, every capture colour-only for AX = XB and depth-aligned for tsai_depth.
/// Captures without images fall back to their captures.csv marker pose. Draws the calibration
/// report of capture 0 (the paper's method) into `report_image` when it is not empty. Throws
/// vision::ImageError for a missing, unreadable or mismatched image (bad input).
MarkerPoses MarkerPosesFromImages(const dataset::Dataset& dataset,
                                  const std::filesystem::path& report_image = {});

/// Whether a hand-eye estimate of that name is the paper's chain (Step 3: X_KC from the ECM's and
/// the camera's registrations on the board): the arm methods' (rigidcal, rigidcal_procrustes) and
/// those named by a camera method other than the dataset's first (rigidcal_colour_range,
/// stereo_sgbm, stereo_left, stereo_joint); not the AX = XB methods.
bool IsChainHandEye(const std::string& hand_eye_method);

/// The camera method a calibration of `dataset` uses unless one is named: the paper's depth plane
/// (kCameraMethodDepthPlane), or kCameraMethodStereo for a stereo dataset (one with camera_right),
/// which has no depth.
std::string DefaultCameraMethod(const dataset::Dataset& dataset);

struct CalibrateOptions {
  std::string arm_method = kArmMethodDotOne;  ///< Whose estimate becomes each arm's X_WB.
  std::string camera_method =
      kCameraMethodDepthPlane;      ///< Whose estimate becomes the camera's X_WC.
  PlausibilityBounds plausibility;  ///< The gates' bounds (scenarios/plausibility.h).
};

struct CalibrationOutcome {
  dataset::CalibrationFile file;
  /// What makes the calibration unusable (the selected arm method on some arm, the camera, a
  /// degenerate AX = XB data set, a plausibility gate); empty when the result may be used and
  /// written. Every reason is listed, each naming what it is about.
  std::vector<std::string> failures;
};

/// Runs every method on the dataset, then the plausibility gates (docs/plausibility.md) with
/// options.plausibility's bounds:
///   - every touch and every capture's ECM reading within its arm's reach: a failure per reading
///     out of it (touches.csv or captures.csv line, the arm, the value), and the estimates built on
///     it unusable (the arm's registrations; the hand-eye estimates using that capture);
///   - the adapter offset X_KA within its bound: a failure, and the ECM's registrations unusable;
///   - each arm's touches fitting the board's layout (the all-dots residual against the touch
///     error, stated in the provenance or assumed): both registrations of the arm unusable;
///   - every hand-eye estimate's X_KC within the camera offset bound, and every AX = XB estimate's
///     residuals finite and within their bounds: the estimate unusable.
/// The selected estimates' unusability is a failure (an arm's, the camera's, the selected hand-eye
/// chain's); the other methods' stays in the file with its reason.
/// Throws std::invalid_argument for an unknown arm method.
CalibrationOutcome Calibrate(const dataset::Dataset& dataset, const MarkerPoses& marker_poses,
                             const CalibrateOptions& options);

}  // namespace rigidcal::scenarios
