#include "bench/spiral.h"

#include <cmath>
#include <limits>

#include "bench/camera_measurements.h"
#include "calib/frames.h"

namespace rigidcal::bench {

std::vector<Eigen::Vector3d> SpiralWaypoints(const SpiralOptions& options) {
  std::vector<Eigen::Vector3d> waypoints;
  for (int i = 0; i < options.frames; ++i) {
    const double t = options.frames == 1 ? options.t_start
                                         : options.t_start + (options.t_end - options.t_start) * i /
                                                                 (options.frames - 1);
    const double kt = options.k_m * t;
    waypoints.emplace_back(kt * std::cos(options.w_rad * t), kt * std::sin(options.w_rad * t), kt);
  }
  return waypoints;
}

double SpiralFrame::finder_error_m() const {
  if (!reached || !marker.found) return std::numeric_limits<double>::quiet_NaN();
  return (X_WC_true * marker.p_C - p_W_true).norm();
}

SpiralRow SpiralErrors(const Method& method, const SpiralFrame& frame, SpiralFinder finder) {
  const vision::TipMarkerDetection& marker =
      finder == SpiralFinder::kSphereFit ? frame.marker : frame.marker_at_centroid;
  SpiralRow row;
  row.method = method.name;
  row.frame = frame.index;
  row.p_W_true = frame.p_W_true;
  if (!method.usable) {
    row.reason = "method unusable: " + method.reason;
    return row;
  }
  if (!frame.reached) {
    row.reason = frame.reason;
    return row;
  }
  row.p_W_kinematic = method.X_WB.at(std::string(kPsm1)) * frame.X_B1E1.translation();
  row.kinematic_vs_true_m = (row.p_W_kinematic - row.p_W_true).norm();
  if (!marker.found) {
    row.reason = "marker not found: " + marker.reason;
    return row;
  }
  row.p_W_camera = method.CameraPointInW(frame.X_BkK, marker.p_C);
  row.kinematic_vs_camera_m = (row.p_W_kinematic - row.p_W_camera).norm();
  row.camera_vs_true_m = (row.p_W_camera - row.p_W_true).norm();
  row.measured = true;
  return row;
}

SpiralResult RunSpiral(BenchCell& cell, const std::vector<Method>& methods,
                       const SpiralOptions& options, const Eigen::VectorXd& park_psm2_jp,
                       const Eigen::VectorXd& ready_psm1_jp, const ProgressFn& progress) {
  ImageMeasurements images;
  return RunSpiral(cell, images, methods, options, park_psm2_jp, ready_psm1_jp, progress);
}

SpiralResult RunSpiral(BenchCell& cell, CameraMeasurements& measurements,
                       const std::vector<Method>& methods, const SpiralOptions& options,
                       const Eigen::VectorXd& park_psm2_jp, const Eigen::VectorXd& ready_psm1_jp,
                       const ProgressFn& progress) {
  SpiralResult result;
  rig::Rig& rig = cell.rig();
  const std::string psm1(kPsm1), psm2(kPsm2);
  rig.arm(psm2).move_jp(park_psm2_jp);
  rig.arm(psm1).move_jp(ready_psm1_jp);
  const Method* driver = nullptr;
  for (const Method& method : methods) {
    if (method.usable) {
      driver = &method;
      break;
    }
  }
  const std::vector<Eigen::Vector3d> waypoints = SpiralWaypoints(options);
  const int total = static_cast<int>(waypoints.size());
  for (int i = 0; i < total; ++i) {
    SpiralFrame frame;
    frame.index = i;
    frame.p_W_goal = waypoints[static_cast<size_t>(i)];
    if (!driver) {
      frame.reason = "no usable method to command the arm with";
    } else {
      try {
        rig.arm(psm1).move_cp(ReachGoal(*driver, psm1, frame.p_W_goal));
        frame.reached = true;
      } catch (const rig::UnreachableError& e) {
        frame.reason = std::string("unreachable: ") + e.what();
      }
    }
    if (frame.reached) {
      frame.X_B1E1 = rig.arm(psm1).measured_cp().X_BTip;
      frame.X_BkK = rig.arm(kEcm).measured_cp().X_BTip;
      frame.p_W_true = cell.TrueTipInW(psm1);
      frame.X_WC_true = cell.TrueCameraInW();
      TipMarkerMeasurement marker = measurements.MeasureTipMarker(cell);
      frame.marker = std::move(marker.sphere_fit);
      frame.marker_at_centroid = std::move(marker.centroid);
      if (i == total / 2) {
        result.overlay_frame = measurements.TakeLastFrame();
        if (!result.overlay_frame.rgb.empty()) {  // images only
          result.overlay_index = i;
          result.X_WC_true_overlay = cell.TrueCameraInW();
        }
      }
    }
    for (const Method& method : methods) {
      result.rows.push_back(SpiralErrors(method, frame, SpiralFinder::kSphereFit));
      result.centroid_rows.push_back(SpiralErrors(method, frame, SpiralFinder::kCentroid));
    }
    result.frames.push_back(std::move(frame));
    if (progress) progress("spiral", i + 1, total);
  }
  // Rows grouped method by method.
  const auto by_method = [&methods](const std::vector<SpiralRow>& rows) {
    std::vector<SpiralRow> sorted;
    for (const Method& method : methods) {
      for (const SpiralRow& row : rows) {
        if (row.method == method.name) sorted.push_back(row);
      }
    }
    return sorted;
  };
  result.rows = by_method(result.rows);
  result.centroid_rows = by_method(result.centroid_rows);
  return result;
}

}  // namespace rigidcal::bench
