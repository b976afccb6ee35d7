#pragma once
// Camera registration from a rectified stereo pair on a planar target of many identified points,
// the ChArUco variant of method (a) (facts.md, "Stereo endoscopes"; calib/stereo_marker.h is the
// single marker's four corners): the board's ChArUco patch (calib/board.h) found in both eyes, the
// chessboard corners seen by both triangulated (calib/stereo_marker.h's equations), the board
// plane fitted to them (method.md Step 0), and the marker frame M placed in that plane by the
// in-plane rotation and shift that best fit the corners' printed positions (2-D Procrustes); then
// Step 1 on the dots generated from it, as every camera method.
//
// Why a patch: a triangulated point's depth error is Z^2 sigma_d / (f B), 3.2 mm per pixel of
// disparity at 120 mm for the Xi's scope, so the plane's orientation comes from averaging. Four
// marker corners 15 mm apart average little; N chessboard saddles spread over the patch average
// N of them, and a saddle refined by cornerSubPix has no outline whose blur or sin(4 theta) bias
// moves it (vision/aruco_detection.h).

#include <Eigen/Geometry>
#include <limits>
#include <string>

#include "calib/board.h"
#include "calib/marker_pose_error.h"
#include "calib/stereo_marker.h"

namespace rigidcal {

/// The points of a planar target found in both eyes of a rectified pair, column k one point:
/// where it is printed (in M, z = 0) and where each eye sees it.
struct StereoTargetPoints {
  Eigen::Matrix3Xd p_MQ;      ///< Printed positions, metres, z = 0.
  Eigen::Matrix2Xd left_px;   ///< In the left eye (C).
  Eigen::Matrix2Xd right_px;  ///< In the right eye.
  int size() const { return static_cast<int>(p_MQ.cols()); }
};

struct StereoTargetEstimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool usable = false;
  std::string reason;  ///< Why it is not usable; empty when it is.
  /// M in C: z the normal of the plane fitted to the triangulated points turned towards the
  /// camera; the in-plane rotation and the shift that best fit the printed points (the header).
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
  Eigen::Matrix3Xd p_CQ;               ///< The triangulated points, in C.
  double depth_m = kNaN;               ///< Z of M's origin.
  double min_disparity_px = kNaN;      ///< The smallest of the points' disparities.
  double epipolar_rms_px = kNaN;       ///< RMS of v_L - v_R over the points.
  double plane_rms_m = kNaN;           ///< RMS distance of the points from their plane.
  double fit_rms_m = kNaN;             ///< RMS in-plane distance of the points from the fit.
  double depth_sigma_per_px_m = kNaN;  ///< Z^2 / (f B) at depth_m.
};

struct StereoTargetOptions {
  /// At least this many points: 6 spread over a plane is what the plane and the in-plane fit need
  /// with a margin (3 would fix both, with nothing to check them by).
  int min_points = 6;
  /// Rows must agree to this (as StereoMarkerOptions's: 2 px means not rectified, or mismatched).
  double max_epipolar_rms_px = 2.0;
  /// The triangulated points must fit their printed layout to this, as a fraction of the span of
  /// the printed points (the RMS distance from their centroid): a wrong baseline, focal length
  /// or patch size scales the triangulated layout, and a scale error e leaves an RMS misfit of
  /// e times the span. 10 %, as the single marker's side check; honest 0.1 px corners at 120 mm
  /// leave about 0.1 %.
  double max_fit_fraction = 0.1;
};

/// X_CM from `points` (the header's method). Degenerate but valid input (too few points, a point
/// at or beyond infinity, rows that disagree, a layout that does not fit) comes back with
/// usable = false and the reason. Throws std::invalid_argument for an invalid pair, columns that
/// disagree in number, or a point that is not finite.
StereoTargetEstimate EstimateTargetFromStereo(const StereoTargetPoints& points,
                                              const RectifiedStereo& stereo,
                                              const StereoTargetOptions& options = {});

/// The predicted error of the board frame EstimateTargetFromStereo and Step 1 give, for
/// independent Gaussian errors of sigma_px on each of the 4N pixel coordinates (first order,
/// central differences, as PredictStereoMarkerError). Throws std::invalid_argument as
/// EstimateTargetFromStereo, or when `points` give no usable estimate.
MarkerPosePrediction PredictStereoTargetError(const StereoTargetPoints& points,
                                              const RectifiedStereo& stereo, const Board& board,
                                              double sigma_px);

}  // namespace rigidcal
