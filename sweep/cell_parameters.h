#pragma once
// The cell's geometry as a sweep axis: parameters of the simulated cell that are not noise (where
// the camera works, how far apart the stereo eyes are), swept like a noise knob (`sources:` in a
// sweep file, sweep/README.md) to ask "at which working distance does which method win". Each
// parameter sets the configuration the trial's cell is drawn from (TrialCell); the noise knobs keep
// their levels, and the error theory's predictions follow each level's geometry.
//
//   working_distance_m  the calibration capture's distance from the camera to the board, metres:
//                       along the camera's optical axis (C's z) from its centre to the board plane
//                       (W's z = 0). Set by the ECM's insertion: every capture of the procedure
//                       (capture 0, the AX = XB captures, the benchmarks' moving-ECM poses, which
//                       are offsets from capture 0) moves along the endoscope's shaft by the same
//                       amount, so the views keep their turns; the board and its marker stay as
//                       configured, and so does the ChArUco session (its own target, sized for
//                       the cell's view: procedure.charuco_reference_jp is the cell's pose).
//   baseline_m          the stereo endoscope's baseline (camera.baseline_m), metres; a stereo
//                       cell's only (the D435's depth baseline is the noise knob depth_baseline_m).

#include <string>
#include <string_view>
#include <vector>

#include "sim/config.h"

namespace rigidcal::sweep {

struct CellParameter {
  const char* name;         ///< "working_distance_m" (the unit in the name, as the knobs')
  const char* description;  ///< A line for reports.
  /// The parameter's value in `cell` (what an unswept cell has).
  double (*value)(const sim::SimulationConfig& cell);
  /// `cell` with the parameter at `level`; throws std::invalid_argument saying why a level cannot
  /// be had in this cell (the ECM out of its insertion range, a baseline on a D435 cell).
  void (*set)(sim::SimulationConfig& cell, double level);
};

/// Every cell parameter, in report order.
const std::vector<CellParameter>& CellParameters();
/// The parameter called `name`, or nullptr.
const CellParameter* FindCellParameter(std::string_view name);

/// The calibration capture's working distance (working_distance_m above) of the cell as designed:
/// the ECM's nominal kinematics (kinematics::NominalEcm, the straight endoscope) on its designed
/// base, the camera mount X_KC. Throws std::invalid_argument when the camera does not look at the
/// board plane (its axis parallel to it or pointing away).
double CalibrationWorkingDistance(const sim::SimulationConfig& cell);

}  // namespace rigidcal::sweep
