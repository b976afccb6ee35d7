#pragma once
// The dVRK arms as URDF: written by this project from the modified-DH table of kinematics/ (nominal
// kinematics, joint limits, tool-tip offset) with simple but recognisable geometry, and read back
// with urdfdom. models/psm.urdf and models/ecm.urdf are ArmUrdf(NominalPsm()) and
// ArmUrdf(NominalEcm()) (a test keeps them so); the simulator's MJCF is generated from what
// ReadArmUrdf returns.
//
// Link i's frame is modified-DH frame i: joint i's URDF origin is RotX(alpha) TransX(a)
// RotZ(theta0) TransZ(d0) of its DH row at q = 0 (offsets included), and the joint moves about or
// along its z axis. A fixed joint "tool_tip" carries the tip offset X_LastTip.

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "kinematics/dvrk_kinematics.h"

namespace rigidcal::sim {

struct UrdfVisual {
  enum class Shape { kBox, kCylinder, kSphere };
  Shape shape = Shape::kBox;
  Eigen::Isometry3d X_LinkVisual = Eigen::Isometry3d::Identity();  ///< Cylinders along their z.
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();            ///< Full side lengths.
  double radius_m = 0, length_m = 0;
  std::array<double, 4> rgba = {0.8, 0.8, 0.8, 1};
};

struct UrdfJoint {
  std::string name;
  kinematics::JointType type = kinematics::JointType::kRevolute;
  Eigen::Isometry3d X_ParentJoint = Eigen::Isometry3d::Identity();  ///< Origin at q = 0.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0, upper = 0;
};

struct UrdfLink {
  std::string name;
  std::vector<UrdfVisual> visuals;
};

/// A serial arm as read from URDF: links[0] is the base (the RCM frame), joints[i] moves links[i +
/// 1] relative to links[i], and the tip is X_LastTip in the last link.
struct UrdfArm {
  std::string name;
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
  Eigen::Isometry3d X_LastTip = Eigen::Isometry3d::Identity();
};

/// URDF text of `arm` (a PSM when it has 6 joints, else the ECM) with its geometry.
std::string ArmUrdf(const kinematics::ArmModel& arm);

/// Parses URDF text with urdfdom. Throws std::runtime_error when urdfdom refuses it or it is not a
/// serial chain of revolute/prismatic joints ending in a fixed "tool_tip" joint.
UrdfArm ParseArmUrdf(const std::string& urdf_text);

/// Reads a URDF file. Throws std::runtime_error naming the file.
UrdfArm ReadArmUrdf(const std::filesystem::path& file);

/// The tip in the base frame at joint values q, through the URDF chain.
Eigen::Isometry3d UrdfForwardKinematics(const UrdfArm& arm, const Eigen::VectorXd& q);

/// Where the project keeps models/ (the source tree's, found from this file's location at build
/// time; RIGIDCAL_MODELS_DIR overrides).
std::filesystem::path ModelsDirectory();

}  // namespace rigidcal::sim
