#pragma once
// The practitioner's AX = XB baseline beyond the linear solvers: outlier
// rejection on the AX = XB residuals, then a nonlinear refinement of X_KC and of the target's pose
// X_BkT in the ECM base over every capture's reprojection error of the target's corners,
// initialised by Tsai-Lenz. This is what a lab runs after a ChArUco hand-eye session (OpenCV's
// calibrateHandEye followed by a bundle adjustment of the camera-to-flange and target-to-base
// transforms, e.g. ROS's robot_cal_tools / industrial_calibration "extrinsic hand-eye" problem).
//
// Model: at capture j the ECM reports X_BkK_j and the camera sees target corner Q at pixel
//   u_jQ = project(K, X_CT_j * p_TQ),  X_CT_j = inverse(X_KC) * inverse(X_BkK_j) * X_BkT,
// with X_KC and X_BkT the unknowns (12 parameters), the intrinsics known.

#include <Eigen/Geometry>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "calib/camera_model.h"
#include "calib/hand_eye.h"

namespace rigidcal {

/// One capture's corner observations: the ECM's reading and the target corners seen.
struct CornerCapture {
  Eigen::Isometry3d X_BkK = Eigen::Isometry3d::Identity();  ///< ECM measured_cp.
  Eigen::Matrix3Xd p_TQ;  ///< The corners seen, in the target frame T (3 x n, metres).
  Eigen::Matrix2Xd uv;    ///< Where they were seen (2 x n, pixels), column by column.
};

/// Per-capture outlier rejection on the AX = XB residuals of a candidate X_KC: capture j's
/// residual is the median, over the other captures i, of pair (i, j)'s translation misfit
/// |R_A p_X + p_A - R_X p_B - p_X| (and, separately, its rotation misfit). A capture is rejected
/// when either residual exceeds median + 3 * 1.4826 * MAD over the captures (the usual robust
/// 3-sigma rule) and also the floor (kOutlierFloor*): exact or uniformly noisy data reject nothing;
/// one capture whose marker pose or ECM reading is off by much more than the others' spread goes.
/// The floors: 0.5 mm and 0.05 degrees, about 3 times the misfit that the ECM's own reading
/// (1 mm mean kinematic error over the workspace, facts.md, mostly common to nearby poses) and a
/// ChArUco pose at 0.37 m (0.1 mm, 0.02 degrees) leave between neighbouring captures.
inline constexpr double kOutlierFloorTranslation_m = 5e-4;
inline constexpr double kOutlierFloorRotation_rad = 0.05 * std::numbers::pi / 180.0;

struct OutlierRejection {
  std::vector<int> inliers;                    ///< Indices of the kept captures, ascending.
  std::vector<int> rejected;                   ///< Indices of the rejected ones, ascending.
  std::vector<double> translation_residual_m;  ///< Per capture, the median pair misfit.
  std::vector<double> rotation_residual_rad;
};

/// Throws std::invalid_argument when the motions' sizes differ or there are fewer than 3.
OutlierRejection RejectHandEyeOutliers(const HandEyeMotions& motions,
                                       const Eigen::Isometry3d& X_KC);

struct RefinementSummary {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool usable = false;
  std::string reason;  ///< Why not usable; empty when it is.
  int captures_used = 0;
  int corners_used = 0;
  int iterations = 0;
  double initial_rms_px = kNaN;  ///< Reprojection RMS (over all coordinates) at the start.
  double final_rms_px = kNaN;    ///< And at the end.
  /// The predicted error of X_KC (1 sigma, the root of the trace of its rotation and translation
  /// blocks of sigma^2 (J^T J)^-1, sigma^2 from the final residuals): the first-order Cramer-Rao
  /// bound for independent Gaussian corner noise.
  double predicted_rotation_sd_rad = kNaN;
  double predicted_translation_sd_m = kNaN;
};

struct RefinedHandEye {
  Eigen::Isometry3d X_KC = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_BkT = Eigen::Isometry3d::Identity();  ///< The target in the ECM base.
  RefinementSummary summary;
};

/// The mean pose of the target in the ECM base over the captures, X_BkK_j * X_KC * X_CT_j
/// (rotations averaged by the nearest rotation to their sum): the refinement's starting X_BkT.
/// Throws std::invalid_argument for empty or mismatched vectors.
Eigen::Isometry3d MeanTargetInBase(const std::vector<Eigen::Isometry3d>& X_BkK,
                                   const std::vector<Eigen::Isometry3d>& X_CT,
                                   const Eigen::Isometry3d& X_KC);

/// Levenberg-Marquardt on the 12 parameters (local updates X <- X * [exp(w), v]) minimising the
/// sum of squared reprojection errors of every corner of every capture, from (X_KC0, X_BkT0);
/// Jacobians by central differences (1e-7 rad, 1e-7 m). Stops when a step changes the cost by
/// less than 1e-12 of it or moves less than 1e-12, at most 100 iterations. Unusable (with the
/// reason) with fewer than 3 captures, fewer than 4 corners in a capture, invalid intrinsics, a
/// corner behind the camera at the start, or a non-finite result. Exact observations give back
/// the truth to round-off from any start within the basin (a Tsai-Lenz start is).
RefinedHandEye RefineHandEyeOnCorners(const CameraIntrinsics& camera,
                                      const std::vector<CornerCapture>& captures,
                                      const Eigen::Isometry3d& X_KC0,
                                      const Eigen::Isometry3d& X_BkT0);

}  // namespace rigidcal
