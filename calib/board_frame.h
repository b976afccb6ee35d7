#pragma once
// The board frame W from points on the board's dots (../shared/method.md, Step 1), as the paper
// builds it and as the all-dots variant does. The points are measured in some frame F: an arm's
// base B when the arm touched them, the camera C when they were generated from the marker pose
// (Step 2.3).

#include <Eigen/Geometry>
#include <limits>
#include <string>

#include "calib/board.h"

namespace rigidcal {

/// The board's dots and one point above the board, measured in a frame F.
struct BoardPoints {
  Eigen::Matrix3Xd p_FD;     ///< Dot i in column i - 1 (3 x n, metres, expressed in F).
  Eigen::Vector3d p_FAbove;  ///< A point anywhere above the board (it fixes the normal's sign).
};

/// Diagnostics of one board-frame estimate (ceres-style: the estimator reports, the caller
/// decides).
struct BoardFrameSummary {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool usable = false;
  std::string reason;  ///< Why the estimate is not usable; empty when it is.
  int dots_used = 0;
  double plane_rms_m = kNaN;  ///< RMS distance of the dots from their best plane.
  Eigen::Vector3d singular_values_m = Eigen::Vector3d::Constant(kNaN);  ///< Of the centred dots.
  double layout_rms_m =
      kNaN;  ///< RMS distance between the dots mapped into W and the board layout.
  double layout_max_m = kNaN;      ///< The largest of those distances.
  double above_distance_m = kNaN;  ///< Distance of the point above from the dots' plane.
};

struct BoardFrameEstimate {
  Eigen::Isometry3d X_FW = Eigen::Isometry3d::Identity();  ///< The board frame W, in F.
  BoardFrameSummary summary;
};

/// The paper's construction (method.md Step 1, points 1-4): plane fit to the dots, the normal
/// oriented towards the point above, x towards dot 1 projected onto the plane, origin at the dots'
/// centroid.
BoardFrameEstimate EstimateBoardFrameByDotOne(const BoardPoints& points, const Board& board);

/// The all-dots variant (method.md, "What the harness adds"): the rigid transform that best maps
/// the board's known dot layout onto the measured dots in the least-squares sense (orthogonal
/// Procrustes / Kabsch with det(R) = +1). The point above only checks the normal's sign.
BoardFrameEstimate EstimateBoardFrameByProcrustes(const BoardPoints& points, const Board& board);

/// Minimum distance of the point above from the dots' plane for the normal's sign to be trusted.
inline constexpr double kMinAboveDistance_m = 1e-3;

/// Throws std::invalid_argument unless the board is valid (Board::WhyInvalid) and `points` has one
/// finite column per board dot and a finite point above. The checks both estimators share.
void CheckBoardPoints(const BoardPoints& points, const Board& board);

}  // namespace rigidcal
