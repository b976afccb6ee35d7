#pragma once
// The benchmark's figures (PNG, written atomically):
//   grasping_per_location.png     error per ring location and method (mean, min-max bars)
//   moving_ecm_per_location.png   the same with the ECM at its new poses
//   dual_arm_rNN.png              per radius, each method's deviation on the sphere in the Lambert
//                                 cylindrical equal-area projection (longitude, sine of latitude)
//   spiral_3d.png                 per method, the kinematic and camera trajectories (and truth)
//   spiral_reprojection.png       the tool positions reprojected onto a colour frame, per method
// Shared colour scales and units (mm) on every panel.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bench/bench.h"

namespace rigidcal::bench {

/// A written figure: its file name (in the output folder) and a caption for report.md.
struct Figure {
  std::string file;
  std::string caption;
};

/// Draws and writes every figure into `out_dir`; returns them in report order.
std::vector<Figure> WriteFigures(const BenchResult& result, const std::filesystem::path& out_dir);

/// The point in the Lambert cylindrical equal-area map of a direction (unit, any length > 0) from a
/// sphere's centre: (longitude in degrees (-180, 180], sine of latitude [-1, 1]).
std::pair<double, double> LambertCylindrical(double x, double y, double z);

}  // namespace rigidcal::bench
