#pragma once
// Benchmark 2, dual-arm manipulation (../shared/method.md, Benchmarks): both PSMs hold the same ring
// and follow, at the same time, circles centred on W's z axis `centre_height_m` above the board,
// radius r; each circle first in W's x-z plane, then in planes turned about z in `plane_step_deg`
// steps, so that each radius sweeps a sphere. Each arm gets the waypoints through its own X_BiW
// (the method's). With perfect calibration and kinematics the tips keep a constant offset: the
// error of a waypoint is |d - mean(d)|, d = p_E1 - p_E2 (true tips, in W), the mean over the
// radius's reached waypoints. Kinematic moves only (no rendering).
//
// Circle point (plane angle phi, circle angle theta):
//   p_W = c + r (cos(theta) (cos(phi), sin(phi), 0) + sin(theta) (0, 0, 1)),  c = (0, 0, h).

#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "bench/cell.h"
#include "bench/methods.h"

namespace rigidcal::bench {

struct DualArmOptions {
  std::vector<double> radii_m = {0.010, 0.020, 0.030, 0.040};
  double centre_height_m = 0.045;
  double plane_step_deg = 10;   ///< Planes at 0, step, ... < 180 degrees about z.
  double circle_step_deg = 15;  ///< Waypoints at 0, step, ... < 360 degrees around each circle.
  /// Where both PSMs start each method's sweep (grasping.h DefaultReadyJp), so that every method
  /// follows the waypoints from the same joints.
  std::map<std::string, Eigen::VectorXd> ready_jp;
};

struct DualArmWaypoint {
  double radius_m = 0, plane_deg = 0, circle_deg = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  /// Where the waypoint lies on its sphere: longitude (atan2 of its direction from the centre,
  /// radians, in (-pi, pi]) and the sine of its latitude (the Lambert cylindrical equal-area map's
  /// coordinates).
  double longitude_rad = 0, sin_latitude = 0;
};

/// Every waypoint, radius by radius, plane by plane, around each circle.
std::vector<DualArmWaypoint> DualArmWaypoints(const DualArmOptions& options);

struct DualArmRow {
  std::string method;
  DualArmWaypoint waypoint;
  bool reached = false;
  std::string reason;
  Eigen::Vector3d p_W_E1 = Eigen::Vector3d::Zero(), p_W_E2 = Eigen::Vector3d::Zero();  ///< True.
  double deviation_m = std::numeric_limits<double>::quiet_NaN();
};

/// |d_i - mean(d)| for each offset d_i (metres).
std::vector<double> DeviationsFromMean(const std::vector<Eigen::Vector3d>& offsets);

/// Fills deviation_m of the reached rows: per method and radius, from the mean offset of that
/// method's reached waypoints of that radius.
void ComputeDualArmDeviations(std::vector<DualArmRow>& rows);

/// Runs the benchmark for every method (unusable ones are rows with their reason). A waypoint that
/// either arm cannot reach is a row with reached = false (counted in the report).
std::vector<DualArmRow> RunDualArm(BenchCell& cell, const std::vector<Method>& methods,
                                   const DualArmOptions& options, const ProgressFn& progress = {});

}  // namespace rigidcal::bench
