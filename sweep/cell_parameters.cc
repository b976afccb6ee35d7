#include "sweep/cell_parameters.h"

#include <cmath>
#include <stdexcept>

#include "dataset/files.h"
#include "kinematics/dvrk_kinematics.h"

namespace rigidcal::sweep {
namespace {

constexpr Eigen::Index kInsertion = 2;  // The ECM's joints: yaw, pitch, insertion, roll.

// Along C's optical axis from its centre to the board plane (W's z = 0) with the ECM at q_ecm.
double WorkingDistanceAt(const sim::SimulationConfig& cell, const Eigen::VectorXd& q_ecm) {
  const Eigen::Isometry3d X_WC = sim::DesignedBasePose(cell.cell.arms.at("ECM")) *
                                 kinematics::ForwardKinematics(kinematics::NominalEcm(), q_ecm) *
                                 cell.cell.X_KC;
  const double axis_z = X_WC.linear().col(2).z();  // C's z in W: negative when it looks down
  const double distance = -X_WC.translation().z() / axis_z;
  if (!(axis_z < -1e-6) || !(distance > 0)) {
    throw std::invalid_argument(
        "working_distance_m: the camera at the calibration pose does not look at the board plane");
  }
  return distance;
}

}  // namespace

double CalibrationWorkingDistance(const sim::SimulationConfig& cell) {
  return WorkingDistanceAt(cell, cell.procedure.ecm_calibration_jp);
}

namespace {

// The camera's position moves along the shaft linearly with the insertion and its orientation does
// not change, so the distance along its axis to the plane is linear in the insertion: two
// evaluations give the exact step.
void SetWorkingDistance(sim::SimulationConfig& cell, double level) {
  if (!(level > 0)) throw std::invalid_argument("levels must be > 0 (a distance)");
  Eigen::VectorXd q = cell.procedure.ecm_calibration_jp;
  const double now = WorkingDistanceAt(cell, q);
  constexpr double kProbe_m = 0.01;
  q[kInsertion] += kProbe_m;
  const double per_metre = (WorkingDistanceAt(cell, q) - now) / kProbe_m;
  if (!(std::abs(per_metre) > 1e-3)) {
    throw std::invalid_argument(
        "working_distance_m: the ECM's insertion does not move the camera towards the board");
  }
  const double step_m = (level - now) / per_metre;
  const kinematics::ArmModel ecm = kinematics::NominalEcm();
  const auto move = [&](Eigen::VectorXd& jp, const std::string& which) {
    jp[kInsertion] += step_m;
    if (const std::string why = kinematics::WhyOutOfLimits(ecm, jp); !why.empty()) {
      throw std::invalid_argument("working distance " + dataset::FormatNumber(level) +
                                  " m puts the ECM's " + which + " out of its range (" + why + ")");
    }
  };
  // The ChArUco session is a session of its own, its target sized for the cell's view: it stays
  // at the cell's calibration pose (sim/config.h's charuco_reference_jp).
  if (!cell.procedure.charuco_reference_jp) {
    cell.procedure.charuco_reference_jp = cell.procedure.ecm_calibration_jp;
  }
  move(cell.procedure.ecm_calibration_jp, "calibration pose");
  for (Eigen::VectorXd& jp : cell.procedure.ecm_further_jp) move(jp, "further capture's pose");
}

double Baseline(const sim::SimulationConfig& cell) { return cell.camera.baseline_m; }

void SetBaseline(sim::SimulationConfig& cell, double level) {
  if (!cell.camera.stereo()) {
    throw std::invalid_argument("baseline_m is the stereo endoscope's (camera.model " +
                                std::string(sim::kCameraModelStereo) +
                                "); the D435's depth baseline is the knob depth_baseline_m");
  }
  if (!(level > 0)) throw std::invalid_argument("levels must be > 0 (a baseline)");
  cell.camera.baseline_m = level;
}

}  // namespace

const std::vector<CellParameter>& CellParameters() {
  static const std::vector<CellParameter> parameters = {
      {"working_distance_m",
       "the calibration capture's distance from the camera to the board along its axis (the ECM's "
       "insertion), m",
       CalibrationWorkingDistance, SetWorkingDistance},
      {"baseline_m", "the stereo endoscope's baseline, m", Baseline, SetBaseline},
  };
  return parameters;
}

const CellParameter* FindCellParameter(std::string_view name) {
  for (const CellParameter& parameter : CellParameters()) {
    if (name == parameter.name) return &parameter;
  }
  return nullptr;
}

}  // namespace rigidcal::sweep
