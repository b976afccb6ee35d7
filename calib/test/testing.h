#pragma once
// Test utilities shared by every layer's tests: transform comparisons that print both values
// (after Drake's CompareMatrices) and seeded generators of poses and hand-eye data.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <random>
#include <string>

#include "calib/board.h"
#include "calib/hand_eye.h"
#include "calib/marker_pose_error.h"
#include "calib/stereo_marker.h"

namespace rigidcal::testing {

/// Succeeds when |a - b| (max norm of the difference) is at most `tolerance`.
::testing::AssertionResult CompareMatrices(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                           double tolerance);

/// Succeeds when the rotation angle between the two is at most `rotation_tolerance_rad` and the
/// translations differ by at most `translation_tolerance_m`.
::testing::AssertionResult CompareTransforms(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                             double rotation_tolerance_rad,
                                             double translation_tolerance_m);

/// A path in the temporary folder unique to the running test case (ctest runs test cases in
/// parallel processes): TMP/rigidcal_<suite>_<test>_<name>. Nothing is created.
std::filesystem::path TestTempPath(const std::string& name);

/// A rotation uniformly distributed on SO(3).
Eigen::Matrix3d RandomRotation(std::mt19937& rng);

/// A rotation by `angle_rad` about a uniformly random axis.
Eigen::Matrix3d RandomRotationByAngle(std::mt19937& rng, double angle_rad);

/// A pose with a uniform random rotation and a translation uniform in [-extent, extent]^3.
Eigen::Isometry3d RandomTransform(std::mt19937& rng, double extent_m);

/// Exact hand-eye data: m captures of an ECM-like motion (each capture the calibration pose turned
/// by up to `max_angle_rad` about a random axis through the RCM-like base), a camera at X_KC and a
/// marker fixed at X_BkM.
HandEyeMotions MakeHandEyeMotions(std::mt19937& rng, int m, const Eigen::Isometry3d& X_KC,
                                  const Eigen::Isometry3d& X_BkM, double max_angle_rad);

/// The Xi's scope (facts.md, "Stereo endoscopes"), rectified: 1280 x 1024, fx 1035 px, B 4.3 mm.
RectifiedStereo XiScope();

/// The endoscope cell's board (models/cell_endoscope.yaml): a 15 mm marker, dots at 35 mm.
Board EndoscopeBoard();

/// A marker 120 mm away, facing the camera (M's z towards it, so R_CM turns z around), tilted
/// 15 degrees and turned 20 degrees about its normal.
Eigen::Isometry3d EndoscopeMarkerAt120mm();

/// The measured counterpart of a MarkerPosePrediction: a Monte Carlo's RMS errors of a marker pose
/// estimator against the true X_CM, of the marker centre, of the rotation (angle) and of the board
/// points Step 1 generates from it (the dots and the point above).
class MarkerPoseErrors {
 public:
  MarkerPoseErrors(const Eigen::Isometry3d& X_CM_true, const Board& board);
  /// One trial's estimate.
  void Add(const Eigen::Isometry3d& X_CM);
  /// The RMS errors over the trials added (NaN before the first).
  MarkerPosePrediction Rms() const;
  /// Succeeds when each RMS error is within `relative_tolerance` of the predicted one; the
  /// message prints all three pairs (mm and degrees), `label` first.
  ::testing::AssertionResult Match(const MarkerPosePrediction& predicted, double relative_tolerance,
                                   const std::string& label) const;

 private:
  Eigen::Isometry3d X_CM_true_;
  Board board_;
  Eigen::Matrix3Xd p_C_true_;  // The generated points of the truth, dots then the point above.
  double centre_ = 0, rotation_ = 0, points_ = 0;
  int trials_ = 0;
};

}  // namespace rigidcal::testing
