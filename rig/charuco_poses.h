#pragma once
// The rule that chooses the ECM poses of the ChArUco session (the practitioner's AX = XB
// baseline). It is the same on the simulator and on a real dVRK (rigidcal record), computed from
// what a lab knows before the session: the ECM's nominal kinematics, the camera mount as designed,
// roughly where the target lies, the intrinsics and the motion-safety envelope.
//
// The rule:
//   1. Candidates: a grid over the envelope's joint box (yaw and pitch every 0.05 rad, roll every
//      0.1 rad; the insertion stays at the reference pose's, since it turns nothing), inside the
//      ECM's joint limits and the envelope's tip box (nominal forward kinematics).
//   2. Visible: with the planning camera pose X_BkK(q) * X_KC, the target's outer corners (the
//      chessboard grown by half a square all round, where the markers end) project in front of the
//      camera and at least `image_margin` of the image's width and height inside its borders, and
//      the angle between the target's normal and the ray to its centre is at most
//      `max_viewing_angle_rad`. The margin absorbs a planning error of a few centimetres in the
//      mount or the target's placement; a capture that still does not see the target is refused by
//      the calibration, not used.
//   3. Spread: the reference pose first (it must be visible), then greedily the visible candidate
//      whose camera orientation is farthest (the largest smallest rotation angle) from every pose
//      already chosen, until `count` poses: farthest-point sampling on SO(3), which spreads the
//      rotation axes and makes the motions as large as the envelope and the view allow (Tsai-Lenz's
//      rotation error falls as 1 / angle; facts.md). Ties go to the first candidate in grid order,
//      so the rule is deterministic.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "calib/camera_model.h"
#include "calib/charuco_target.h"
#include "kinematics/dvrk_kinematics.h"

namespace rigidcal::rig {

struct CharucoPoseRule {
  int count = 15;
  /// The envelope's joint box (yaw, pitch, insertion, roll; rad, rad, m, rad) and tip box (in Bk,
  /// metres). Defaults: rig/ros/record.yaml's ECM envelope.
  Eigen::Vector4d joint_lower{-0.35, -0.35, 0.0, -0.5};
  Eigen::Vector4d joint_upper{0.35, 0.35, 0.05, 0.5};
  Eigen::Vector3d p_BkK_min{-0.05, -0.05, -0.06};
  Eigen::Vector3d p_BkK_max{0.05, 0.05, 0.06};
  double yaw_pitch_step_rad = 0.05;
  double roll_step_rad = 0.1;
  double image_margin = 0.05;  ///< Fraction of the image's width (height) kept free each side.
  /// 45 degrees: ChArUco corners stay well localised (the chessboard squares foreshortened to
  /// 70 %); OpenCV's detector is reliable to about 60.
  double max_viewing_angle_rad = 0.7853981633974483;
};

struct CharucoPosePlan {
  std::vector<Eigen::VectorXd> q;  ///< The chosen poses, the reference first; empty on failure.
  std::string reason;              ///< Why fewer than `count` poses could be chosen; else empty.
  int candidates = 0;              ///< Grid points inside the limits and the envelope.
  int visible = 0;                 ///< Of those, with the target whole in view.
  /// Smallest rotation angle between any two chosen camera orientations (radians).
  double min_pairwise_angle_rad = 0;
};

/// Why the target's outer corners are not all well inside the view from camera pose X_BkC (the
/// rule's step 2), or empty when they are.
std::string WhyTargetNotInView(const CameraIntrinsics& camera, const CharucoTarget& target,
                               const Eigen::Isometry3d& X_BkT, const Eigen::Isometry3d& X_BkC,
                               double image_margin, double max_viewing_angle_rad);

/// The rule above. `ecm` is the nominal ECM model, `q_reference` the session's first pose,
/// `X_KC` the camera mount as designed and `X_BkT` the target roughly where it lies, both for
/// planning only. Throws std::invalid_argument for a q_reference of the wrong size or a rule with
/// count < 3 or steps not positive.
CharucoPosePlan PlanCharucoPoses(const kinematics::ArmModel& ecm,
                                 const Eigen::VectorXd& q_reference, const Eigen::Isometry3d& X_KC,
                                 const Eigen::Isometry3d& X_BkT, const CharucoTarget& target,
                                 const CameraIntrinsics& camera, const CharucoPoseRule& rule = {});

}  // namespace rigidcal::rig
