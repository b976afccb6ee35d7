#pragma once
// The predicted error of a marker pose measured by a camera, for Gaussian errors of its corners:
// what the camera registration (Step 2) hands to Step 1 and the hand-eye. Three estimators have
// one: the marker's corners triangulated from a rectified stereo pair (calib/stereo_marker.h), the
// pose from one image's four corners (the perspective-n-point pose, below) and the pose fitted to
// both eyes' corners at once (calib/stereo_pose.h), whose covariance has the same form with both
// eyes' projections in J.
//
// The one-image pose, X_CM = (R, t), is the maximum-likelihood fit of the square's four corners
// to their projections u_k = pi(R p_Mk + t) (vision/aruco_detection.h: IPPE refined by
// Levenberg-Marquardt on the reprojection error). For independent errors of sigma per image
// coordinate its first-order covariance is sigma^2 (J^T J)^-1, J the 8 x 6 Jacobian of the
// projections in the pose's parameters (a turn dtheta, R' = exp([dtheta]x) R, and a shift dt,
// t' = t + dt). A point p_M moves by dtheta x (R p_M) + dt. The range is fixed by the square's
// apparent size (Z = f s / s_px), well; its tilt by the perspective difference between near and
// far sides, poorly for a small marker far away: a tilt error sigma_theta moves the dots at
// distance r from the marker centre by r sigma_theta, and that is what limits the method.
#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <string>

#include "calib/board.h"
#include "calib/camera_model.h"

namespace rigidcal {

/// The predicted error of a measured marker pose X_CM and of the board frame Step 1 builds on it.
/// Each is the RMS of the error's norm.
struct MarkerPosePrediction {
  double centre_m = std::numeric_limits<double>::quiet_NaN();      ///< Of the marker centre.
  double rotation_rad = std::numeric_limits<double>::quiet_NaN();  ///< Of R_CM (angle).
  /// Of the dots and the point above generated from X_CM (the RMS over them): what Step 1 and
  /// the hand-eye inherit.
  double dots_m = std::numeric_limits<double>::quiet_NaN();
};

/// The first-order error (the header's sigma^2 (J^T J)^-1) of the one-image pose X_CM of the
/// board's marker for independent Gaussian errors of sigma_px on each of its 8 corner coordinates,
/// the projection with the camera's distortion. Throws std::invalid_argument for invalid
/// intrinsics or board, a sigma that is not finite and >= 0, a corner behind the camera, or a
/// pose whose corners do not determine it (J^T J numerically singular: the marker too far away for
/// its size).
MarkerPosePrediction PredictMonocularMarkerError(const Eigen::Isometry3d& X_CM,
                                                 const CameraIntrinsics& camera, const Board& board,
                                                 double sigma_px);

/// The chance that independent Gaussian errors of sigma_px on the 8 corner coordinates turn the
/// one-image pose X_CM past face-on, to the mirror side of the planar ambiguity (the tilt the other
/// way, the two that weak perspective cannot tell apart): Phi(-a / sigma_a), a the angle between
/// the marker's normal and the ray from its centre to the camera, sigma_a the first-order
/// sigma of the pose's turn about n x v (the turn that changes a; from sigma^2 (J^T J)^-1). The
/// shift's effect on the ray is left out: 0.1 mm at 120 mm turns it by 0.05 degrees, a fourteenth
/// of the endoscope board's tilt sigma (0.7 degrees near face-on at 120 mm for 0.1 px corners).
/// A pose seen exactly face-on has chance 1/2. Throws std::invalid_argument as
/// PredictMonocularMarkerError, or for a sigma that is not > 0.
double PredictMirrorTiltChance(const Eigen::Isometry3d& X_CM, const CameraIntrinsics& camera,
                               const Board& board, double sigma_px);

/// The covariance sigma^2 (J^T J)^-1 of a pose X_CM fitted to image coordinates whose Jacobian in
/// the pose's parameters (a turn dtheta, R' = exp([dtheta]x) R, then a shift dt, t' = t + dt: the
/// columns) is J, mapped to the marker centre, the rotation and the board points Step 1 generates
/// from X_CM. `who` names the caller in the errors. Throws std::invalid_argument for a sigma that
/// is not finite and >= 0, or a J^T J whose smallest eigenvalue is below 1e-12 of its largest
/// (the coordinates do not determine the pose).
MarkerPosePrediction MarkerPoseErrorFromJacobian(const Eigen::Matrix<double, Eigen::Dynamic, 6>& J,
                                                 const Eigen::Isometry3d& X_CM, const Board& board,
                                                 double sigma_px, const std::string& who);

/// The first-order error of a marker pose estimated from n pixel coordinates with independent
/// Gaussian errors of sigma_px, and of the board points Step 1 generates from it: `estimate` maps
/// the coordinates to X_CM; its Jacobian is taken by central differences at `coordinates`. The
/// stereo estimators' shared propagation.
MarkerPosePrediction PropagatePixelErrorToBoard(
    const Eigen::VectorXd& coordinates,
    const std::function<Eigen::Isometry3d(const Eigen::VectorXd&)>& estimate, const Board& board,
    double sigma_px);

}  // namespace rigidcal
