#pragma once
// The touching procedure on the rig (../shared/method.md, Step 1, and the captures of Steps 2-3 and
// of the Tsai-Lenz baseline): each arm's tip is placed on dots 1..n and on a point above the board
// by the operator, and what the arm reports is recorded; then the ECM moves the camera to the
// calibration pose and to m further poses, and the camera captures at each. Backend-neutral: it
// runs the same on the simulator and on a real dVRK.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "rig/rig.h"

namespace rigidcal::rig {

struct TouchingPlan {
  std::vector<std::string> arms = {"PSM1", "PSM2", "ECM"};  ///< Touching order.
  int dot_count = 8;                                        ///< Dots 1..n, then "above".
  /// Joint goals each arm moves to after its touches, out of the camera's view (arms not listed
  /// stay).
  std::map<std::string, Eigen::VectorXd> park_jp;
  /// The ECM's joint goal for the calibration capture (capture 0).
  Eigen::VectorXd ecm_calibration_jp;
  /// Further ECM joint goals for the AX = XB captures (captures 1..m).
  std::vector<Eigen::VectorXd> ecm_further_jp;
};

/// One recorded touch: the arm's measured_cp with the tip on a target.
struct RecordedTouch {
  std::string arm;
  TouchTarget target;
  CartesianState measured_cp;
  JointState measured_js;
};

/// One capture with the ECM's reported pose at the time.
struct RecordedCapture {
  int id = 0;
  CartesianState ecm_measured_cp;  ///< X_BkK.
  JointState ecm_measured_js;
  RgbdFrame frame;
};

struct TouchingRecord {
  std::vector<RecordedTouch> touches;     ///< In the order touched.
  std::vector<RecordedCapture> captures;  ///< 0: the calibration pose, then the further poses.
};

/// Why `plan` cannot run on `rig` (an arm it lacks, fewer than 3 dots, an ECM joint goal of the
/// wrong size), or empty.
std::string WhyPlanInvalid(Rig& rig, const TouchingPlan& plan);

/// Runs the procedure. Throws std::invalid_argument with WhyPlanInvalid's reason, and lets the
/// backend's UnreachableError through when a goal cannot be reached.
TouchingRecord RunTouchingProcedure(Rig& rig, Operator& touch_operator, const TouchingPlan& plan);

}  // namespace rigidcal::rig
