#pragma once
// dVRK arm kinematics in modified Denavit-Hartenberg form (Craig's convention), with the nominal
// parameters of the public dVRK configuration files (../shared/facts.md, "dVRK arm kinematics").
// Each arm's base frame is at its RCM; ForwardKinematics gives what the dVRK reports as
// `local/measured_cp` (the tip relative to the RCM), and `measured_cp = base_frame * local`.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace rigidcal::kinematics {

enum class JointType { kRevolute, kPrismatic };

/// One modified-DH row: the transform from link i-1 to link i is
/// RotX(alpha) TransX(a) RotZ(theta) TransZ(d), where the joint value q adds to theta (revolute)
/// or to d (prismatic), after `offset`.
struct DhJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  double alpha_rad = 0;
  double a_m = 0;
  double theta_rad = 0;  ///< Fixed theta of a prismatic joint.
  double d_m = 0;        ///< Fixed d of a revolute joint.
  double offset = 0;     ///< Radians (revolute) or metres (prismatic), added to q.
  double lower = 0;      ///< Joint limits, radians or metres.
  double upper = 0;
};

/// The kinematic description of an arm (model, never state: see Pinocchio's Model/Data split).
struct ArmModel {
  std::string name;
  std::vector<DhJoint> joints;
  /// The tool-tip frame in the last DH frame (facts.md: PSM tool tip offset, ECM tip offset).
  Eigen::Isometry3d X_LastTip = Eigen::Isometry3d::Identity();

  int dof() const { return static_cast<int>(joints.size()); }
};

/// The transform of one modified-DH row at joint value q.
Eigen::Isometry3d DhTransform(const DhJoint& joint, double q);

/// The tip in the arm's base (RCM) frame at joint values q: X_BTip = prod_i DhTransform_i *
/// X_LastTip. Throws std::invalid_argument when q's size is not the arm's dof or q is not finite.
Eigen::Isometry3d ForwardKinematics(const ArmModel& arm, const Eigen::VectorXd& q);

/// The frame of every link (after joint i, before the tip offset), for models and plots.
std::vector<Eigen::Isometry3d> LinkFrames(const ArmModel& arm, const Eigen::VectorXd& q);

/// Empty when q is within the arm's joint limits, else which joint is out and by how much.
std::string WhyOutOfLimits(const ArmModel& arm, const Eigen::VectorXd& q);

/// The largest distance of the tip from the base origin (the RCM) that the arm can reach within its
/// joint limits, in metres: an upper bound from the DH table by the triangle inequality. Each row
/// contributes |a|; consecutive rows that keep the same z axis (alpha = 0 and a = 0 from the second
/// on) translate along one line, so their d values add first and the run contributes
/// max |sum of d| over the joint limits; the tip offset adds its length. For the dVRK arms it is
/// reached: a PSM with the Large Needle Driver 0.240 - 0.4318 + 0.4162 + 0.0091 = 0.2335 m (full
/// insertion, wrist straight), the ECM with the straight endoscope 0.255 - 0.3822 + 0.3829 =
/// 0.2557 m (facts.md's DH table). A reading farther from the base than this is not a reading of
/// this arm relative to its RCM.
double MaxTipDistance_m(const ArmModel& arm);

/// The 6 kinematic joints of a PSM with the Large Needle Driver (PSM.json,
/// LARGE_NEEDLE_DRIVER_400006).
ArmModel NominalPsm(const std::string& name = "PSM1");

/// The endoscope on the ECM: its type sets the ECM's tip frame K (sawIntuitiveResearchKit
/// mtsIntuitiveResearchKitECM.cpp, set_endoscope_type; ../shared/facts.md, "Stereo endoscopes").
enum class EndoscopeType {
  kStraight,  ///< "straight": K is the straight scope's tip frame K0
  kUp30,      ///< "30_up": K = K0 turned -30 degrees about its x axis
  kDown30,    ///< "30_down": K = K0 turned +30 degrees about its x axis
};

/// The names the project's files use: "straight", "30_up", "30_down".
std::string EndoscopeTypeName(EndoscopeType type);

/// The type of a name (EndoscopeTypeName's, or the dVRK's SCOPE_..._STRAIGHT / _UP / _DOWN), or
/// nullopt.
std::optional<EndoscopeType> EndoscopeTypeFromName(const std::string& name);

/// The ECM tip frame K of an endoscope type in the straight scope's tip frame K0 (both at the
/// scope's end, z along the shaft for K0): a rotation about x, no translation.
Eigen::Isometry3d X_K0K(EndoscopeType type);

/// The 4 joints of the ECM with the given endoscope (ECM.json, ecm-straight.json; the tip offset
/// composed with X_K0K for the 30 degree scopes, as the dVRK does).
ArmModel NominalEcm(EndoscopeType endoscope = EndoscopeType::kStraight);

}  // namespace rigidcal::kinematics
