#pragma once
// AX = XB hand-eye calibration: the classic baseline the paper compares against
// (../shared/method.md, "The baseline"). The ECM moves the camera through m captures; at capture j
// the ECM reports X_BkK_j and the camera sees the marker at X_CM_j. For a pair (i, j)
//   A = inverse(X_BkK_i) * X_BkK_j   (the ECM tip's motion, in K_i)
//   B = X_CM_i * inverse(X_CM_j)     (the camera's motion, in C_i)
// and A X = X B with X = X_KC.

#include <Eigen/Geometry>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace rigidcal {

/// The captures an AX = XB method works from; element j of both vectors belongs to capture j.
struct HandEyeMotions {
  std::vector<Eigen::Isometry3d> X_BkK;  ///< ECM measured_cp at each capture.
  std::vector<Eigen::Isometry3d> X_CM;   ///< Marker pose in the camera at each capture.
};

struct HandEyeSummary {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool usable = false;
  std::string reason;  ///< Why the estimate is not usable; empty when it is.
  int captures_used = 0;
  int pairs_used = 0;
  double rotation_condition = kNaN;  ///< Condition number of the stacked rotation equations.
  /// RMS over all pairs of the angle between R_A R_X and R_X R_B (the rotation equation's misfit).
  double rotation_residual_rad = kNaN;
  /// RMS over all pairs of |R_A p_X + p_A - R_X p_B - p_X| (the translation equation's misfit).
  double translation_residual_m = kNaN;
};

struct HandEyeEstimate {
  Eigen::Isometry3d X_KC = Eigen::Isometry3d::Identity();
  HandEyeSummary summary;
};

/// A pair's motion is informative for the rotation when it turns by at least this angle; two such
/// motions must have axes at least kMinAxisSeparation_rad apart. Below them AX = XB has no unique
/// solution to speak of (Tsai-Lenz: rotation error grows as 1 / angle; parallel axes leave the
/// rotation about them free).
inline constexpr double kMinMotionAngle_rad = std::numbers::pi / 180.0;
inline constexpr double kMinAxisSeparation_rad = 5.0 * std::numbers::pi / 180.0;

/// Why these captures cannot determine X_KC, or empty if they can: fewer than 3 captures (2
/// motions), sizes that differ, no two informative motions about non-parallel axes. Names the
/// captures by their index in the vectors.
std::string WhyMotionsDegenerate(const HandEyeMotions& motions);

/// Tsai and Lenz, "A new technique for fully autonomous and efficient 3D robotics hand/eye
/// calibration", IEEE Trans. Robotics and Automation 5(3), 1989, over all pairs i < j:
/// rotation through modified Rodrigues parameters P = 2 sin(theta / 2) axis,
///   skew(P_A + P_B) P' = P_B - P_A (linear least squares; eq. 12 of the paper),
///   P_X = 2 P' / sqrt(1 + |P'|^2),
/// then translation (R_A - I) p_X = R_X p_B - p_A (linear least squares; eq. 15).
/// Written with Eigen; tested on exact synthetic data. A degenerate motion set is returned as
/// unusable with WhyMotionsDegenerate's reason. Throws std::invalid_argument for non-finite poses.
HandEyeEstimate SolveHandEyeTsaiLenz(const HandEyeMotions& motions);

/// Fills captures_used, pairs_used and the rotation and translation residuals of a candidate X_KC
/// over all pairs (any method's; used to judge the OpenCV solvers by the same yardstick).
void ComputeHandEyeResiduals(const HandEyeMotions& motions, const Eigen::Isometry3d& X_KC,
                             HandEyeSummary* summary);

}  // namespace rigidcal
