#pragma once
// Camera registration from a rectified stereo pair, the joint fit (camera method stereo_joint):
// the marker pose X_CM fitted to both eyes' corners at once, the maximum-likelihood pose for
// independent Gaussian corner errors. Its 16 residuals are the corners' projections
//   left:  u = fx X / Z + cx_L,        v = fy Y / Z + cy
//   right: u = fx (X - B) / Z + cx_R,  v = fy Y / Z + cy      (p_C = (X, Y, Z) = R p_MQ + t)
// (calib/stereo_marker.h's rectified pair) minus the detected corners, minimised by
// Levenberg-Marquardt over a turn dtheta (R' = exp([dtheta]x) R) and a shift dt (t' = t + dt).
//
// Why it beats the other two stereo methods (facts.md, "Stereo endoscopes"): the triangulation
// (stereo_aruco) fixes the marker's tilt through its corners' depths alone, 3.2 mm per pixel of
// disparity at 120 mm across a 15 mm square; one eye's pose (stereo_left) through the square's
// perspective, several times better at that distance. The joint fit uses both eyes'
// perspective and the disparity between them: its first-order covariance is the monocular one's
// (calib/marker_pose_error.h) with the right eye's 8 rows added to J, so its tilt error is about
// 1 / sqrt(2) of one eye's.

#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "calib/board.h"
#include "calib/marker_pose_error.h"
#include "calib/stereo_marker.h"
#include "calib/stereo_target.h"

namespace rigidcal {

/// The marker's 4 corners projected into both eyes of `stereo` for the pose X_CM: the left's 8
/// coordinates (u, v per corner, OpenCV's corner order), then the right's. Throws
/// std::invalid_argument for an invalid pair or a corner that is not in front of the camera
/// (Z <= 0).
Eigen::Matrix<double, 16, 1> ProjectMarkerCornersStereo(const Eigen::Isometry3d& X_CM,
                                                        const RectifiedStereo& stereo,
                                                        double marker_size_m);

struct StereoPoseFit {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool usable = false;
  std::string reason;  ///< Why it is not usable; empty when it is.
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();  ///< The fitted pose. Metres.
  double reprojection_rms_px = kNaN;  ///< RMS over the 16 corner coordinates at X_CM.
  double left_rms_px = kNaN;          ///< RMS over the left eye's 8.
  double right_rms_px = kNaN;         ///< RMS over the right eye's 8.
  double epipolar_rms_px = kNaN;      ///< EpipolarRmsPx of the corners.
  int iterations = 0;                 ///< Levenberg-Marquardt's, from the start that won.
  int start = -1;                     ///< Which of the starts the fit converged from.
};

struct StereoPoseOptions {
  /// The 16 corners must fit the pose's projections this well (RMS): as for one eye
  /// (vision/aruco_detection.h's max_reprojection_rms_px), a flat square seen by a calibrated
  /// pair fits to about 0.1 px; 1.5 px means a wrong baseline or focal length, a pair that is
  /// not rectified, or a corner that is another's.
  double max_reprojection_rms_px = 1.5;
  /// The rows must agree to this (EpipolarRmsPx), as for the triangulation
  /// (StereoMarkerOptions::max_epipolar_rms_px): a row offset between the eyes is half absorbed
  /// in each eye's residuals, so the reprojection limit alone would pass 3 px of it.
  double max_epipolar_rms_px = 2.0;
  int max_iterations = 50;
};

/// The pose X_CM that best fits N points of a planar target seen by both eyes (the header's method
/// with 4N residuals: `points`' printed positions in M and where each eye sees them), from each
/// pose of `starts`, keeping the fit of least squared residual; the checks as below. Throws
/// std::invalid_argument for an invalid pair, no starts, no points, columns that disagree in
/// number, or a point that is not finite.
StereoPoseFit FitPoseToStereoPoints(const StereoTargetPoints& points, const RectifiedStereo& stereo,
                                    const std::vector<Eigen::Isometry3d>& starts,
                                    const StereoPoseOptions& options = {});

/// The pose X_CM that best fits `corners` (the header's method), from each pose of `starts` (e.g.
/// the left eye's one-image pose and the triangulated one, calib/stereo_marker.h), keeping the
/// fit of least squared residual. Corners whose rows disagree beyond the options, a fit that
/// does not converge to residuals within them, or no start in front of the camera come back with
/// usable = false and the reason. Throws
/// std::invalid_argument for an invalid pair or board, no starts, or corners that are not finite.
StereoPoseFit FitMarkerPoseToStereoCorners(const StereoCorners& corners,
                                           const RectifiedStereo& stereo, const Board& board,
                                           const std::vector<Eigen::Isometry3d>& starts,
                                           const StereoPoseOptions& options = {});

/// The first-order error sigma^2 (J^T J)^-1 of the joint fit at X_CM (J 16 x 6: both eyes'
/// projections, calib/marker_pose_error.h) for independent Gaussian errors of sigma_px on each
/// corner coordinate, mapped to the marker centre, the rotation and the dots. Throws
/// std::invalid_argument as ProjectMarkerCornersStereo and MarkerPoseErrorFromJacobian.
MarkerPosePrediction PredictStereoPoseError(const Eigen::Isometry3d& X_CM,
                                            const RectifiedStereo& stereo, const Board& board,
                                            double sigma_px);

/// The same for a target of N points printed at p_MQ (3 x N, in M): the joint fit's error, or with
/// `left_eye_only` that of a pose fitted to the left eye's 2N coordinates alone (one image's
/// perspective-n-point pose, calib/marker_pose_error.h's form). Throws as PredictStereoPoseError.
MarkerPosePrediction PredictStereoPointsPoseError(const Eigen::Isometry3d& X_CM,
                                                  const Eigen::Matrix3Xd& p_MQ,
                                                  const RectifiedStereo& stereo, const Board& board,
                                                  double sigma_px, bool left_eye_only = false);

}  // namespace rigidcal
