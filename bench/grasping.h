#pragma once
// Benchmark 1, localization and grasping (../shared/method.md, Benchmarks), and benchmark 4, the
// moving endoscope, which repeats it with the ECM at poses it never had during calibration.
//
// For each ECM pose, ring location and reach: the PSMs park out of view, the ring is placed, the
// camera captures (fresh capture noise every reach) and FindRing measures the ring's centre p_C;
// then for every method both PSMs are commanded to
//   p_Bi = inverse(X_WBi) * X_WBk * X_BkK(q') * X_KC * p_C        (method.md, Step 3)
// with X_BkK(q') the ECM's measured_cp at the capture, and the error is the distance from where
// each tool tip truly ends (the cell's truth) to the ring's true centre. The camera measurement is
// the same for every method; only the motions differ. Everything goes through the rig interface.

#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "bench/cell.h"
#include "bench/methods.h"
#include "vision/object_finders.h"

namespace rigidcal::bench {

/// One capture of the ring.
struct RingObservation {
  int ecm_pose = 0;  ///< Index into GraspingOptions::ecm_jp.
  int location = 0;  ///< 1..9.
  int reach = 0;     ///< 0..reaches-1.
  vision::RingDetection ring;
  Eigen::Isometry3d X_BkK = Eigen::Isometry3d::Identity();  ///< The ECM's measured_cp then.
  Eigen::Vector3d p_W_ring_true = Eigen::Vector3d::Zero();
  /// Where the ring was put: its location on the board as designed (BenchCell::RingLocationInW).
  Eigen::Vector3d p_W_ring_known = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WC_true = Eigen::Isometry3d::Identity();  ///< The camera's true pose then.
  /// The finder's own error, method-independent: |X_WC_true * p_C - p_W_ring_true| (NaN when not
  /// found).
  double finder_error_m() const;
};

/// One reach of one arm by one method.
struct GraspRow {
  int ecm_pose = 0, location = 0, reach = 0;
  std::string method, arm;
  bool reached = false;
  std::string
      reason;  ///< Why no error was measured (method unusable, ring not found, unreachable).
  Eigen::Vector3d p_W_goal = Eigen::Vector3d::Zero();  ///< Where the method puts the ring, in W.
  Eigen::Vector3d p_W_tip_true = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_ring_true = Eigen::Vector3d::Zero();
  double error_m = std::numeric_limits<double>::quiet_NaN();  ///< |tip_true - ring_true|.
  /// The same reach scored as a lab can without a tracker: the tip as the arm reports it, mapped
  /// into W through the method's own X_WB, against the ring's known location,
  ///   |X_WBi * measured_cp(arm) - p_W_ring_known|.
  /// The same X_WBi maps the goal in and the tip out, so this sees the camera chain's error (the
  /// goal's) and the arm's servo residual, but neither the arm's registration error nor its
  /// kinematic error: a lower bound that a lab can measure, beside the truth's full error.
  Eigen::Vector3d p_W_tip_reported = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_ring_known = Eigen::Vector3d::Zero();
  double known_location_error_m = std::numeric_limits<double>::quiet_NaN();
};

/// Commands each of `arms` to the observed ring centre through each method's chain and measures
/// the error against the truth; before each method's reach the arm moves to its `ready_jp` (when
/// given), so that every method starts from the same joints (the PSM's IK has a redundant roll, so
/// where it starts decides the joints it ends at, and with them the arm's kinematic error). Rows in
/// method order, then arm order. An unusable method, a ring
/// that was not found and an unreachable goal are rows with reached = false and the reason.
std::vector<GraspRow> ReachObservedRing(
    BenchCell& cell, const std::vector<Method>& methods, const RingObservation& observation,
    const std::vector<std::string>& arms,
    const std::map<std::string, Eigen::VectorXd>& ready_jp = {});

/// The PSMs' start of every reach: joints at zero, inserted 0.12 m (the IK's seed away from the
/// RCM, where a PSM's Jacobian is singular).
std::map<std::string, Eigen::VectorXd> DefaultReadyJp();

struct GraspingOptions {
  std::vector<int> locations = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  int reaches_per_location = 10;
  /// The ECM's joint goals, one block of the benchmark each (the calibration pose for benchmark 1,
  /// new poses for benchmark 4).
  std::vector<Eigen::VectorXd> ecm_jp;
  /// Where the PSMs wait while the camera captures (out of its view).
  std::map<std::string, Eigen::VectorXd> park_jp;
  /// Where each PSM starts every reach from (DefaultReadyJp()).
  std::map<std::string, Eigen::VectorXd> ready_jp;
  std::vector<std::string> arms = {"PSM1", "PSM2"};
};

struct GraspingResult {
  std::vector<RingObservation> observations;
  std::vector<GraspRow> rows;
};

class CameraMeasurements;  // bench/camera_measurements.h

/// Runs the benchmark, the ring measured by `measurements` at every reach (images or the fast
/// mode's analytic sensor model). `progress` (may be empty) gets `stage` and the captures done.
GraspingResult RunGrasping(BenchCell& cell, CameraMeasurements& measurements,
                           const std::vector<Method>& methods, const GraspingOptions& options,
                           const std::string& stage, const ProgressFn& progress = {});

/// The same on images (ImageMeasurements: a capture and FindRing per reach).
GraspingResult RunGrasping(BenchCell& cell, const std::vector<Method>& methods,
                           const GraspingOptions& options, const std::string& stage,
                           const ProgressFn& progress = {});

}  // namespace rigidcal::bench
