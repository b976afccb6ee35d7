#pragma once
// A plane found by RANSAC in a point set: the one wrapper of PCL's SampleConsensusModelPlane and
// RandomSampleConsensus (PCL stays inside ransac_plane.cc). PCL's own log lines for degenerate
// samples are silenced: library code prints nothing.

#include <Eigen/Core>
#include <vector>

namespace rigidcal::vision {

struct RansacPlaneOptions {
  double threshold_m = 0;  ///< A point within this distance of the plane is an inlier.
  int max_iterations = 500;
  double probability = 0.99;  ///< Of drawing one all-inlier sample (PCL's stopping rule).
  /// At most this many points, evenly strided, are handed to RANSAC; 0: every point.
  int max_points = 0;
};

struct RansacPlane {
  bool found = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< The plane's point nearest the origin.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< Unit; its sign is RANSAC's.
  /// Indices into the points handed to RANSAC (after the stride: index k is column k * stride).
  std::vector<int> inliers;
};

/// RANSAC's plane through the columns of `p` (3 x N, metres). Not found for fewer than 3 points or
/// when RANSAC finds no model. Deterministic: PCL's sampler starts from a fixed seed every call.
RansacPlane FindPlaneRansac(const Eigen::Matrix3Xd& p, const RansacPlaneOptions& options);

}  // namespace rigidcal::vision
