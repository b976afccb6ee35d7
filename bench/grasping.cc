#include "bench/grasping.h"

#include <limits>

#include "bench/camera_measurements.h"
#include "calib/frames.h"

namespace rigidcal::bench {

double RingObservation::finder_error_m() const {
  if (!ring.found) return std::numeric_limits<double>::quiet_NaN();
  return (X_WC_true * ring.p_C - p_W_ring_true).norm();
}

std::vector<GraspRow> ReachObservedRing(BenchCell& cell, const std::vector<Method>& methods,
                                        const RingObservation& observation,
                                        const std::vector<std::string>& arms,
                                        const std::map<std::string, Eigen::VectorXd>& ready_jp) {
  std::vector<GraspRow> rows;
  for (const Method& method : methods) {
    for (const std::string& arm : arms) {
      GraspRow row;
      row.ecm_pose = observation.ecm_pose;
      row.location = observation.location;
      row.reach = observation.reach;
      row.method = method.name;
      row.arm = arm;
      row.p_W_ring_true = observation.p_W_ring_true;
      row.p_W_ring_known = observation.p_W_ring_known;
      if (!method.usable) {
        row.reason = "method unusable: " + method.reason;
      } else if (!observation.ring.found) {
        row.reason = "ring not found: " + observation.ring.reason;
      } else {
        row.p_W_goal = method.CameraPointInW(observation.X_BkK, observation.ring.p_C);
        try {
          if (const auto ready = ready_jp.find(arm); ready != ready_jp.end()) {
            cell.rig().arm(arm).move_jp(ready->second);
          }
          MoveTipTo(cell.rig().arm(arm), method, row.p_W_goal);
          row.p_W_tip_true = cell.TrueTipInW(arm);
          row.error_m = (row.p_W_tip_true - row.p_W_ring_true).norm();
          row.p_W_tip_reported =
              method.X_WB.at(arm) * cell.rig().arm(arm).measured_cp().X_BTip.translation();
          row.known_location_error_m = (row.p_W_tip_reported - row.p_W_ring_known).norm();
          row.reached = true;
        } catch (const rig::UnreachableError& e) {
          row.reason = std::string("unreachable: ") + e.what();
        }
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::map<std::string, Eigen::VectorXd> DefaultReadyJp() {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[2] = 0.12;
  return {{std::string(kPsm1), q}, {std::string(kPsm2), q}};
}

GraspingResult RunGrasping(BenchCell& cell, const std::vector<Method>& methods,
                           const GraspingOptions& options, const std::string& stage,
                           const ProgressFn& progress) {
  ImageMeasurements images;
  return RunGrasping(cell, images, methods, options, stage, progress);
}

GraspingResult RunGrasping(BenchCell& cell, CameraMeasurements& measurements,
                           const std::vector<Method>& methods, const GraspingOptions& options,
                           const std::string& stage, const ProgressFn& progress) {
  GraspingResult result;
  const int total = static_cast<int>(options.ecm_jp.size() * options.locations.size()) *
                    options.reaches_per_location;
  int done = 0;
  rig::Rig& rig = cell.rig();
  for (size_t pose = 0; pose < options.ecm_jp.size(); ++pose) {
    rig.arm(kEcm).move_jp(options.ecm_jp[pose]);
    for (int location : options.locations) {
      cell.PlaceRing(location);
      for (int reach = 0; reach < options.reaches_per_location; ++reach) {
        for (const auto& [arm, q] : options.park_jp) rig.arm(arm).move_jp(q);
        RingObservation observation;
        observation.ecm_pose = static_cast<int>(pose);
        observation.location = location;
        observation.reach = reach;
        observation.p_W_ring_true = cell.TrueRingCentreInW();
        observation.p_W_ring_known = cell.RingLocationInW(location);
        observation.X_BkK = rig.arm(kEcm).measured_cp().X_BTip;
        observation.X_WC_true = cell.TrueCameraInW();
        observation.ring = measurements.MeasureRing(cell);
        std::vector<GraspRow> rows =
            ReachObservedRing(cell, methods, observation, options.arms, options.ready_jp);
        result.rows.insert(result.rows.end(), rows.begin(), rows.end());
        result.observations.push_back(std::move(observation));
        if (progress) progress(stage, ++done, total);
      }
    }
  }
  for (const auto& [arm, q] : options.park_jp) rig.arm(arm).move_jp(q);
  cell.PlaceRing(0);
  return result;
}

}  // namespace rigidcal::bench
