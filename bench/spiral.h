#pragma once
// Benchmark 3, 2-D/3-D projection (../shared/method.md, Benchmarks): PSM1, with its coloured marker
// sphere at the tip, follows the spiral
//   x = k t cos(w t),  y = k t sin(w t),  z = k t          (in W; t from t_start to t_end)
// one camera frame per waypoint. The arm is commanded once per waypoint (through the first usable
// method's X_WB1: the path only has to be followed, the errors compare positions at the same
// instant), and the frame is rendered once; then for every method
//   kinematic  p_W = X_WB1 * measured_cp(PSM1)                  (the arm's trajectory in W)
//   camera     p_W = X_WBk * X_BkK * X_KC * p_C(marker centre)  (the camera's trajectory in W)
// and the errors are |kinematic - camera|, and, in simulation, each against the truth (the
// sphere's true centre, which is PSM1's true tip).

#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "bench/cell.h"
#include "bench/methods.h"
#include "vision/object_finders.h"

namespace rigidcal::bench {

struct SpiralOptions {
  int frames = 80;
  double k_m = 0.01;     ///< The spiral's k: metres per unit of t.
  double w_rad = 4.712;  ///< The spiral's w: radians per unit of t (3 turns over t in 1..5).
  double t_start = 1.0;  ///< z from k t_start = 10 mm ...
  double t_end = 5.0;    ///< ... to k t_end = 50 mm.
};

/// The spiral's waypoints in W, `frames` of them evenly in t.
std::vector<Eigen::Vector3d> SpiralWaypoints(const SpiralOptions& options);

/// One frame: what the rig reported and what the camera found.
struct SpiralFrame {
  int index = 0;
  Eigen::Vector3d p_W_goal = Eigen::Vector3d::Zero();
  bool reached = false;
  std::string reason;
  Eigen::Isometry3d X_B1E1 = Eigen::Isometry3d::Identity();  ///< PSM1's measured_cp.
  Eigen::Isometry3d X_BkK = Eigen::Isometry3d::Identity();   ///< The ECM's measured_cp.
  vision::TipMarkerDetection marker;  ///< FindTipMarker (the sphere fit): the benchmark's finder.
  vision::TipMarkerDetection
      marker_at_centroid;  ///< FindTipMarkerAtCentroid: the paper's observable.
  Eigen::Vector3d p_W_true = Eigen::Vector3d::Zero();           ///< The marker's true centre.
  Eigen::Isometry3d X_WC_true = Eigen::Isometry3d::Identity();  ///< The camera's true pose.
  /// The finder's own error: |X_WC_true * p_C - p_W_true| (NaN when not found).
  double finder_error_m() const;
};

struct SpiralRow {
  std::string method;
  int frame = 0;
  bool measured = false;  ///< The method is usable, the arm got there and the camera saw it.
  std::string reason;
  Eigen::Vector3d p_W_kinematic = Eigen::Vector3d::Zero(), p_W_camera = Eigen::Vector3d::Zero(),
                  p_W_true = Eigen::Vector3d::Zero();
  double kinematic_vs_camera_m = std::numeric_limits<double>::quiet_NaN();
  double kinematic_vs_true_m = std::numeric_limits<double>::quiet_NaN();
  double camera_vs_true_m = std::numeric_limits<double>::quiet_NaN();
};

/// Which of a frame's marker measurements a row uses.
enum class SpiralFinder { kSphereFit, kCentroid };

/// The errors of one frame for one method (the chains above), on `finder`'s measurement.
SpiralRow SpiralErrors(const Method& method, const SpiralFrame& frame,
                       SpiralFinder finder = SpiralFinder::kSphereFit);

struct SpiralResult {
  std::vector<SpiralFrame> frames;
  std::vector<SpiralRow> rows;           ///< Method by method, frame by frame (the sphere fit).
  std::vector<SpiralRow> centroid_rows;  ///< The same on the paper's centroid observable.
  /// The colour image of the middle frame (rgb8), for the reprojection figure.
  rig::RgbdFrame overlay_frame;
  int overlay_index = -1;
  Eigen::Isometry3d X_WC_true_overlay = Eigen::Isometry3d::Identity();
};

class CameraMeasurements;  // bench/camera_measurements.h

/// Runs the benchmark: PSM2 parks at `park_psm2_jp` (out of view), PSM1 starts from
/// `ready_psm1_jp` and follows the spiral; `measurements` finds the tip marker in every frame
/// (images, or the fast mode's analytic sensor model, which leaves overlay_frame empty).
SpiralResult RunSpiral(BenchCell& cell, CameraMeasurements& measurements,
                       const std::vector<Method>& methods, const SpiralOptions& options,
                       const Eigen::VectorXd& park_psm2_jp, const Eigen::VectorXd& ready_psm1_jp,
                       const ProgressFn& progress = {});

/// The same on images (ImageMeasurements: a capture and FindTipMarker per frame).
SpiralResult RunSpiral(BenchCell& cell, const std::vector<Method>& methods,
                       const SpiralOptions& options, const Eigen::VectorXd& park_psm2_jp,
                       const Eigen::VectorXd& ready_psm1_jp, const ProgressFn& progress = {});

}  // namespace rigidcal::bench
