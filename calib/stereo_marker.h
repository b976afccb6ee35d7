#pragma once
// Camera registration from a rectified stereo pair, method (a) of the stereo endoscope (facts.md,
// "Stereo endoscopes"): the board's marker corners, found in both eyes, triangulated; the board
// plane fitted to them; the marker pose X_CM built from that plane and the corners; then Step 1
// on the dots generated from it (calib/camera_registration.h), as the RGB-D path does after its
// depth alignment (method.md, Step 2).
//
// The pair is rectified (the simulated endoscope's is, as rendered; a real one after
// stereo_image_proc): both eyes have the left's fx, fy, cy and parallel axes, the right's optical
// centre at +B along the left's x (C, OpenCV axes). A point p_C = (X, Y, Z) appears at
// u_L = fx X / Z + cx_L, v = fy Y / Z + cy in the left and at u_R = fx (X - B) / Z + cx_R, v in
// the right, so the disparity d = (u_L - cx_L) - (u_R - cx_R) = fx B / Z and
//   Z = fx B / d,  X = (u_L - cx_L) Z / fx,  Y = (v - cy) Z / fy,  v = (v_L + v_R) / 2.
// Its depth error from a disparity error sigma_d (px) is sigma_Z = Z^2 sigma_d / (fx B): 3.2 mm
// per pixel at 120 mm for the Xi's scope (fx 1035 px, B 4.3 mm), so corners refined to a tenth
// of a pixel are what makes this method usable at all (facts.md).

#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <string>

#include "calib/board.h"
#include "calib/camera_model.h"
#include "calib/marker_pose_error.h"

namespace rigidcal {

/// A rectified stereo pair: the left eye (the camera frame C), the right eye's principal point
/// column, and the baseline.
struct RectifiedStereo {
  CameraIntrinsics left;   ///< fx, fy, cx, cy of both eyes except the right's cx; no distortion.
  double right_cx_px = 0;  ///< The right eye's cx (a rectification may shift it).
  double baseline_m = 0;   ///< B > 0.
  /// Why the pair is unusable (the left's intrinsics, distortion left, B not finite and > 0), or
  /// empty.
  std::string WhyInvalid() const;
};

/// The point seen at `left_px` in the left eye and `right_px` in the right (the equations above),
/// in C, metres. Throws std::invalid_argument for an invalid pair or a disparity that is not > 0
/// (the point at or beyond infinity).
Eigen::Vector3d TriangulateRectified(const RectifiedStereo& stereo, const Eigen::Vector2d& left_px,
                                     const Eigen::Vector2d& right_px);

/// sigma_Z = Z^2 sigma_d / (f B): the depth error of a point at depth z_m for a disparity error
/// sigma_d_px (facts.md, "Stereo endoscopes").
double StereoDepthSigma(double z_m, double focal_px, double baseline_m, double sigma_d_px);

/// The marker's four corners in both eyes, OpenCV's order (vision/aruco_detection.h: in M,
/// 0 (-s/2, +s/2), 1 (+s/2, +s/2), 2 (+s/2, -s/2), 3 (-s/2, -s/2)).
struct StereoCorners {
  std::array<Eigen::Vector2d, 4> left_px{}, right_px{};
};

/// The RMS over the four corners of v_L - v_R, the rows' disagreement between the eyes: 0 for a
/// rectified pair and exact corners, sqrt(2) sigma for corners with sigma per coordinate.
double EpipolarRmsPx(const StereoCorners& corners);

/// Why corners whose rows disagree by epipolar_rms_px cannot be used (more than max_px), or empty.
std::string WhyRowsDisagree(double epipolar_rms_px, double max_px);

struct StereoMarkerEstimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool usable = false;
  std::string reason;  ///< Why it is not usable; empty when it is.
  /// The marker pose: origin at the triangulated corners' centroid, z the normal of the plane
  /// fitted to them (method.md Step 0) turned towards the camera, x the direction from the
  /// corners 0, 3 to the corners 1, 2 projected onto that plane. Metres.
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 3, 4> p_CQ = Eigen::Matrix<double, 3, 4>::Zero();  ///< The corners, in C.
  double depth_m = kNaN;               ///< Z of the marker centre.
  double min_disparity_px = kNaN;      ///< The smallest of the four corners' disparities.
  double epipolar_rms_px = kNaN;       ///< RMS of v_L - v_R over the corners (0 when rectified).
  double plane_rms_m = kNaN;           ///< RMS distance of the corners from their plane.
  double side_rms_m = kNaN;            ///< RMS of the four triangulated sides minus the marker's.
  double depth_sigma_per_px_m = kNaN;  ///< Z^2 / (f B) at depth_m: sigma_Z per pixel of disparity.
};

/// Limits of StereoMarkerEstimate's checks.
struct StereoMarkerOptions {
  /// Rows must agree to this (RMS of v_L - v_R): a calibrated pair's epipolar error is below
  /// 0.1 px when ideal and about 1.3 px on an old scope (facts.md); 2 px means the pair is not
  /// rectified or a corner is another's.
  double max_epipolar_rms_px = 2.0;
  /// The triangulated sides must match the marker's to this (RMS, relative): a wrong baseline,
  /// focal length or marker size shows here. 10 %: at 120 mm a corner's depth error is 3.2 mm per
  /// pixel of disparity, so honest 0.1 px corners leave the 15 mm sides within about 2 %.
  double max_side_error_fraction = 0.1;
};

/// The marker pose from its corners in both eyes (the header's method). Degenerate but valid
/// input (corners at or beyond infinity, rows that do not agree, a triangulated square of the
/// wrong size) comes back with usable = false and the reason. Throws std::invalid_argument for an
/// invalid pair or board, or corners that are not finite.
StereoMarkerEstimate EstimateMarkerFromStereo(const StereoCorners& corners,
                                              const RectifiedStereo& stereo, const Board& board,
                                              const StereoMarkerOptions& options = {});

/// The predicted error of the board frame in the camera that EstimateMarkerFromStereo and Step 1
/// give, for independent Gaussian errors of sigma_px on each of the 16 corner coordinates: the
/// first-order propagation (the estimator's Jacobian by central differences, J sigma^2 J^T) at
/// `corners`. Throws std::invalid_argument as EstimateMarkerFromStereo, or when `corners` give no
/// usable estimate.
MarkerPosePrediction PredictStereoMarkerError(const StereoCorners& corners,
                                              const RectifiedStereo& stereo, const Board& board,
                                              double sigma_px);

}  // namespace rigidcal
