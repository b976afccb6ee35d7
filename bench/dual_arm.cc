#include "bench/dual_arm.h"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "calib/frames.h"
#include "calib/units.h"

namespace rigidcal::bench {

std::vector<DualArmWaypoint> DualArmWaypoints(const DualArmOptions& options) {
  std::vector<DualArmWaypoint> waypoints;
  const int planes = static_cast<int>(std::ceil(180.0 / options.plane_step_deg - 1e-9));
  const int steps = static_cast<int>(std::ceil(360.0 / options.circle_step_deg - 1e-9));
  const Eigen::Vector3d c(0, 0, options.centre_height_m);
  for (double r : options.radii_m) {
    for (int i = 0; i < planes; ++i) {
      const double phi = i * options.plane_step_deg;
      const Eigen::Vector3d e_phi(std::cos(phi * kRadPerDeg), std::sin(phi * kRadPerDeg), 0);
      for (int j = 0; j < steps; ++j) {
        const double theta = j * options.circle_step_deg;
        DualArmWaypoint w;
        w.radius_m = r;
        w.plane_deg = phi;
        w.circle_deg = theta;
        const Eigen::Vector3d direction = std::cos(theta * kRadPerDeg) * e_phi +
                                          std::sin(theta * kRadPerDeg) * Eigen::Vector3d::UnitZ();
        w.p_W = c + r * direction;
        w.sin_latitude = direction.z();
        w.longitude_rad = std::hypot(direction.x(), direction.y()) < 1e-12
                              ? phi * kRadPerDeg
                              : std::atan2(direction.y(), direction.x());
        waypoints.push_back(w);
      }
    }
  }
  return waypoints;
}

std::vector<double> DeviationsFromMean(const std::vector<Eigen::Vector3d>& offsets) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& d : offsets) mean += d;
  if (!offsets.empty()) mean /= static_cast<double>(offsets.size());
  std::vector<double> deviations;
  for (const Eigen::Vector3d& d : offsets) deviations.push_back((d - mean).norm());
  return deviations;
}

void ComputeDualArmDeviations(std::vector<DualArmRow>& rows) {
  std::map<std::pair<std::string, double>, std::vector<size_t>> groups;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].reached) groups[{rows[i].method, rows[i].waypoint.radius_m}].push_back(i);
  }
  for (const auto& [key, indices] : groups) {
    std::vector<Eigen::Vector3d> offsets;
    for (size_t i : indices) offsets.push_back(rows[i].p_W_E1 - rows[i].p_W_E2);
    const std::vector<double> deviations = DeviationsFromMean(offsets);
    for (size_t k = 0; k < indices.size(); ++k) rows[indices[k]].deviation_m = deviations[k];
  }
}

std::vector<DualArmRow> RunDualArm(BenchCell& cell, const std::vector<Method>& methods,
                                   const DualArmOptions& options, const ProgressFn& progress) {
  const std::vector<DualArmWaypoint> waypoints = DualArmWaypoints(options);
  std::vector<DualArmRow> rows;
  rig::Rig& rig = cell.rig();
  const std::string psm1(kPsm1), psm2(kPsm2);
  const int total = static_cast<int>(methods.size() * waypoints.size());
  int done = 0;
  for (const Method& method : methods) {
    for (const auto& [arm, q] : options.ready_jp) rig.arm(arm).move_jp(q);
    for (const DualArmWaypoint& waypoint : waypoints) {
      DualArmRow row;
      row.method = method.name;
      row.waypoint = waypoint;
      if (!method.usable) {
        row.reason = "method unusable: " + method.reason;
      } else {
        try {
          MoveTipTo(rig.arm(psm1), method, waypoint.p_W);
          MoveTipTo(rig.arm(psm2), method, waypoint.p_W);
          row.p_W_E1 = cell.TrueTipInW(psm1);
          row.p_W_E2 = cell.TrueTipInW(psm2);
          row.reached = true;
        } catch (const rig::UnreachableError& e) {
          row.reason = std::string("unreachable: ") + e.what();
        }
      }
      rows.push_back(std::move(row));
      if (progress && (++done % 50 == 0 || done == total)) progress("dual_arm", done, total);
    }
  }
  ComputeDualArmDeviations(rows);
  return rows;
}

}  // namespace rigidcal::bench
