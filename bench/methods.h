#pragma once
// The calibration methods that the benchmarks compare, each a complete set of transforms that a
// user of the calibration would load: every arm's X_WB and the camera's X_KC on the ECM tip.
//
// ../shared/method.md: the paper's chain uses the ECM registration of the same touch method that
// registers the PSMs, so "rigidcal" is (arms by rigidcal, hand-eye rigidcal) and
// "rigidcal_procrustes" is (arms by rigidcal_procrustes, hand-eye rigidcal_procrustes). Every AX = XB
// hand-eye (tsai, OpenCV's solvers, tsai_depth) is combined with the default touch registration
// ("the comparison uses the same touch-based arm registration for both methods: only the
// camera-to-ECM transform differs").
//
// A camera point p_C seen with the ECM reporting X_BkK(q') maps (method.md, Step 3) to
//   p_W  = X_WBk * X_BkK(q') * X_KC * p_C            (X_WBk = inverse(X_BkW))
//   p_Bi = X_BiW * p_W                                (X_BiW = inverse(X_WBi))

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "dataset/calibration_file.h"
#include "rig/rig.h"

namespace rigidcal::bench {

struct Method {
  std::string name;             ///< The row's name: the hand-eye method's key.
  std::string arm_method;       ///< Whose X_WB every arm uses.
  std::string hand_eye_method;  ///< Whose X_KC the camera uses.
  /// The data its X_KC came from, for the tables (SetupOf): the paper's chain, the paper's AX = XB
  /// protocol, or the practitioner's ChArUco session.
  std::string setup;
  bool usable = false;
  std::string reason;  ///< Why not usable (the first unusable part); empty when usable.
  std::map<std::string, Eigen::Isometry3d> X_WB;  ///< "PSM1", "PSM2", "ECM"; when usable.
  Eigen::Isometry3d X_KC = Eigen::Isometry3d::Identity();

  /// p_W of a camera point p_C (metres, in C) seen when the ECM reported X_BkK.
  Eigen::Vector3d CameraPointInW(const Eigen::Isometry3d& X_BkK, const Eigen::Vector3d& p_C) const;
  /// The camera's pose in W when the ECM reported X_BkK: X_WBk * X_BkK * X_KC.
  Eigen::Isometry3d CameraPoseInW(const Eigen::Isometry3d& X_BkK) const;
  /// p_Bi of a point p_W: inverse(X_WBi) * p_W. Throws std::out_of_range for an arm it lacks.
  Eigen::Vector3d WorldPointInBase(const std::string& arm, const Eigen::Vector3d& p_W) const;
};

/// The goal that sends arm `arm`'s tip to p_W (metres, in W) as `method` believes W to be: the
/// position in the arm's base frame, inverse(X_WB) p_W, and an approach axis (the tip's z) half-way
/// between the instrument's direction from the RCM and W's -z, so that the wrist bends by half the
/// instrument's tilt, well inside its limits (kPositionAndApproach).
rig::CartesianGoal ReachGoal(const Method& method, const std::string& arm,
                             const Eigen::Vector3d& p_W);

/// Moves `arm`'s tip to p_W through `method`'s X_WB: the ReachGoal first; where its approach axis
/// cannot be met within the joint limits (a far corner of the board for a PSM whose insertion runs
/// out), the position alone (the wrist then reaches out towards the target). Throws
/// rig::UnreachableError (the last attempt's) when neither can be reached.
void MoveTipTo(rig::Arm& arm, const Method& method, const Eigen::Vector3d& p_W);

/// The setup a hand-eye estimate used, in words: its diagnostics' "setup" where it has one (the
/// ChArUco methods: "ChArUco: N captures of the 8 x 6 target"), "chain: touches + capture 0" for the
/// paper's chain (scenarios::IsChainHandEye), else "paper: N captures of
/// the board's marker" (the AX = XB methods on captures.csv, N their captures_used).
std::string SetupOf(const std::string& hand_eye_method, const dataset::Estimate& estimate);

/// The arm method a hand-eye method is paired with (itself for the paper's two, else rigidcal).
std::string ArmMethodFor(const std::string& hand_eye_method);

/// One Method per hand-eye method of the calibration, in the file's order; a method whose arm
/// registration (on any arm of PSM1, PSM2, ECM) or hand-eye is unusable or missing is there with
/// usable = false and the reason.
std::vector<Method> MethodsOf(const dataset::CalibrationFile& calibration);

}  // namespace rigidcal::bench
