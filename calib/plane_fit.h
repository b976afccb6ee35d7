#pragma once
// The best-fitting plane of a point set (../shared/method.md, Step 0).

#include <Eigen/Core>

namespace rigidcal {

struct PlaneFit {
  Eigen::Vector3d centroid;         ///< c = (1/n) sum_i p_i, in the points' frame, metres.
  Eigen::Vector3d normal;           ///< Unit normal n = u_3; its sign is arbitrary.
  Eigen::Vector3d singular_values;  ///< Of A = [p_1 - c, ..., p_n - c], descending, metres.
  double rms_m = 0;                 ///< RMS distance of the points from the plane, s_3 / sqrt(n).
};

/// Fits the plane through the centroid minimising sum_i ((p_i - c)^T n)^2: n is the left singular
/// vector of A = [p_i - c] (3 x n) for the smallest singular value (method.md Step 0, eq. 1-3).
/// `points` is 3 x n, metres, any frame. Throws std::invalid_argument for fewer than 3 points or a
/// value that is not finite. Degenerate sets (coincident, collinear) are not rejected here: the
/// singular values say so, and the callers decide.
PlaneFit FitPlane(const Eigen::Matrix3Xd& points);

}  // namespace rigidcal
