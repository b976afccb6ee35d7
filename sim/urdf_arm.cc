#include "sim/urdf_arm.h"

#include <urdf_parser/urdf_parser.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace rigidcal::sim {
namespace {

using kinematics::ArmModel;
using kinematics::DhJoint;
using kinematics::JointType;

std::string Number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string Triple(const Eigen::Vector3d& v) {
  return Number(v.x()) + " " + Number(v.y()) + " " + Number(v.z());
}

// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
std::string Origin(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d ypr = X.linear().eulerAngles(2, 1, 0);
  return "<origin xyz=\"" + Triple(X.translation()) + "\" rpy=\"" +
         Triple(Eigen::Vector3d(ypr.z(), ypr.y(), ypr.x())) + "\"/>";
}

// The fixed part of a DH row (at q = 0): RotX(alpha) TransX(a) RotZ(theta0) TransZ(d0).
Eigen::Isometry3d JointOrigin(const DhJoint& joint) { return kinematics::DhTransform(joint, 0.0); }

// A cylinder from a to b in the link frame.
UrdfVisual Rod(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
               std::array<double, 4> rgba) {
  UrdfVisual visual;
  visual.shape = UrdfVisual::Shape::kCylinder;
  visual.radius_m = radius;
  visual.length_m = (b - a).norm();
  visual.X_LinkVisual.translation() = 0.5 * (a + b);
  visual.X_LinkVisual.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a).normalized())
          .toRotationMatrix();
  visual.rgba = rgba;
  return visual;
}

UrdfVisual Block(const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                 std::array<double, 4> rgba) {
  UrdfVisual visual;
  visual.shape = UrdfVisual::Shape::kBox;
  visual.box_size_m = size;
  visual.X_LinkVisual.translation() = centre;
  visual.rgba = rgba;
  return visual;
}

// Geometry per link, in DH frame i (see the header): simple shapes where the real arm has its
// parts. The PSM and ECM share the layout of their outer links (yaw housing on the yaw axis, the
// parallelogram behind the RCM, the carriage at the back of the instrument); the last links differ.
std::vector<std::vector<UrdfVisual>> ArmGeometry(const ArmModel& arm) {
  const bool psm = arm.dof() == 6;
  const std::array<double, 4> arm_grey = {0.55, 0.58, 0.62, 1}, dark = {0.15, 0.15, 0.17, 1},
                              steel = {0.75, 0.75, 0.78, 1}, blue = {0.25, 0.35, 0.6, 1};
  std::vector<std::vector<UrdfVisual>> links(static_cast<size_t>(arm.dof()) + 1);
  // link 1 (yaw): a housing on the yaw axis (z1), away from the RCM.
  links[1] = {Rod({0, 0, 0.14}, {0, 0, 0.30}, 0.03, arm_grey)};
  // link 2 (pitch): the parallelogram, parallel to the instrument (along +y2, away from the
  // patient) and offset behind it along x2.
  links[2] = {Block({0.07, 0.22, 0}, {0.05, 0.30, 0.05}, arm_grey),
              Rod({0, 0.04, 0}, {0, 0.09, 0}, 0.007, dark)};  // the cannula's top at the RCM
  // link 3 (insertion carriage) at the back end of the instrument.
  links[3] = {Block({0, 0, -0.03}, {0.06, 0.06, 0.06}, blue)};
  if (psm) {
    // link 4 (roll): the instrument shaft, from the carriage to the wrist (frame 4).
    links[4] = {Rod({0, 0, -0.4162}, {0, 0, -0.004}, 0.0042, steel)};
    // link 5 (wrist pitch): the 9.1 mm wrist link along x5.
    links[5] = {Rod({0, 0, -0.003}, {0, 0, 0.003}, 0.003, dark),
                Rod({0, 0, 0}, {0.0091, 0, 0}, 0.0025, dark)};
    // link 6 (wrist yaw): the jaws, ending 1.5 mm short of the tool tip (frame 6 origin; the tip's
    // approach axis is -y6... see X_LastTip) so that a touching tip does not sink into the board.
    const Eigen::Vector3d approach = arm.X_LastTip.linear().col(2);
    links[6] = {Rod(-0.010 * approach, -0.0035 * approach, 0.002, steel)};
  } else {
    // link 4 (roll): the endoscope, from its camera head at the carriage to the tip (frame 4).
    links[4] = {Rod({0, 0, -0.3829}, {0, 0, -0.006}, 0.006, steel),
                Rod({0, 0, -0.44}, {0, 0, -0.39}, 0.02, dark)};
  }
  return links;
}

std::string JointTypeName(JointType type) {
  return type == JointType::kRevolute ? "revolute" : "prismatic";
}

Eigen::Isometry3d FromUrdfPose(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

}  // namespace

std::string ArmUrdf(const ArmModel& arm) {
  const auto geometry = ArmGeometry(arm);
  std::ostringstream u;
  u << "<?xml version=\"1.0\"?>\n"
    << "<!-- " << arm.name
    << ": written by rigidcal (sim/urdf_arm.cc, ArmUrdf) from the modified-DH table of\n"
    << "     kinematics/dvrk_kinematics.cc (../shared/facts.md). Do not edit: regenerate with\n"
    << "     rigidcal_write_models. Link i's frame is DH frame i; joint i moves about its z. -->\n"
    << "<robot name=\"" << arm.name << "\">\n";
  auto link = [&](const std::string& name, const std::vector<UrdfVisual>& visuals) {
    u << "  <link name=\"" << name << "\">\n";
    for (const UrdfVisual& v : visuals) {
      u << "    <visual>\n      " << Origin(v.X_LinkVisual) << "\n      <geometry>";
      switch (v.shape) {
        case UrdfVisual::Shape::kBox:
          u << "<box size=\"" << Triple(v.box_size_m) << "\"/>";
          break;
        case UrdfVisual::Shape::kCylinder:
          u << "<cylinder radius=\"" << Number(v.radius_m) << "\" length=\"" << Number(v.length_m)
            << "\"/>";
          break;
        case UrdfVisual::Shape::kSphere:
          u << "<sphere radius=\"" << Number(v.radius_m) << "\"/>";
          break;
      }
      u << "</geometry>\n      <material name=\"\"><color rgba=\"" << v.rgba[0] << " " << v.rgba[1]
        << " " << v.rgba[2] << " " << v.rgba[3] << "\"/></material>\n    </visual>\n";
    }
    u << "  </link>\n";
  };
  link("base", {});
  for (int i = 0; i < arm.dof(); ++i) {
    const DhJoint& joint = arm.joints[static_cast<size_t>(i)];
    const std::string parent = i == 0 ? "base" : arm.joints[static_cast<size_t>(i - 1)].name;
    link(joint.name, geometry[static_cast<size_t>(i) + 1]);
    u << "  <joint name=\"" << joint.name << "_joint\" type=\"" << JointTypeName(joint.type)
      << "\">\n"
      << "    <parent link=\"" << parent << "\"/>\n    <child link=\"" << joint.name << "\"/>\n"
      << "    " << Origin(JointOrigin(joint)) << "\n    <axis xyz=\"0 0 1\"/>\n"
      << "    <limit lower=\"" << Number(joint.lower) << "\" upper=\"" << Number(joint.upper)
      << "\" effort=\"100\" velocity=\"1\"/>\n  </joint>\n";
  }
  link("tool_tip", {});
  u << "  <joint name=\"tool_tip\" type=\"fixed\">\n    <parent link=\"" << arm.joints.back().name
    << "\"/>\n    <child link=\"tool_tip\"/>\n    " << Origin(arm.X_LastTip) << "\n  </joint>\n"
    << "</robot>\n";
  return u.str();
}

UrdfArm ParseArmUrdf(const std::string& urdf_text) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_text);
  if (!model) throw std::runtime_error("urdfdom cannot parse the arm's URDF");
  UrdfArm arm;
  arm.name = model->getName();
  urdf::LinkConstSharedPtr link = model->getRoot();
  auto add_link = [&](const urdf::LinkConstSharedPtr& l) {
    UrdfLink out;
    out.name = l->name;
    for (const auto& visual : l->visual_array) {
      UrdfVisual v;
      v.X_LinkVisual = FromUrdfPose(visual->origin);
      if (visual->material) {
        v.rgba = {visual->material->color.r, visual->material->color.g, visual->material->color.b,
                  visual->material->color.a};
      }
      switch (visual->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = dynamic_cast<const urdf::Box&>(*visual->geometry);
          v.shape = UrdfVisual::Shape::kBox;
          v.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = dynamic_cast<const urdf::Cylinder&>(*visual->geometry);
          v.shape = UrdfVisual::Shape::kCylinder;
          v.radius_m = cylinder.radius;
          v.length_m = cylinder.length;
          break;
        }
        case urdf::Geometry::SPHERE:
          v.shape = UrdfVisual::Shape::kSphere;
          v.radius_m = dynamic_cast<const urdf::Sphere&>(*visual->geometry).radius;
          break;
        default:
          throw std::runtime_error(arm.name + ": link " + l->name + " has a mesh; not supported");
      }
      out.visuals.push_back(v);
    }
    arm.links.push_back(out);
  };
  add_link(link);
  while (true) {
    if (link->child_joints.size() != 1) {
      throw std::runtime_error(arm.name + ": link '" + link->name +
                               "' does not have exactly one child joint: not a serial arm");
    }
    const urdf::JointSharedPtr& joint = link->child_joints.front();
    link = link->child_links.front();
    if (joint->type == urdf::Joint::FIXED) {
      if (joint->name != "tool_tip" || !link->child_joints.empty()) {
        throw std::runtime_error(arm.name + ": the only fixed joint must be the last, 'tool_tip'");
      }
      arm.X_LastTip = FromUrdfPose(joint->parent_to_joint_origin_transform);
      break;
    }
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::PRISMATIC) {
      throw std::runtime_error(arm.name + ": joint '" + joint->name +
                               "' is neither revolute, prismatic nor fixed");
    }
    UrdfJoint j;
    j.name = joint->name;
    j.type = joint->type == urdf::Joint::REVOLUTE ? JointType::kRevolute : JointType::kPrismatic;
    j.X_ParentJoint = FromUrdfPose(joint->parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
    if (!joint->limits)
      throw std::runtime_error(arm.name + ": joint '" + j.name + "' has no limits");
    j.lower = joint->limits->lower;
    j.upper = joint->limits->upper;
    arm.joints.push_back(j);
    add_link(link);
  }
  return arm;
}

UrdfArm ReadArmUrdf(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return ParseArmUrdf(text.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

Eigen::Isometry3d UrdfForwardKinematics(const UrdfArm& arm, const Eigen::VectorXd& q) {
  if (q.size() != static_cast<Eigen::Index>(arm.joints.size())) {
    throw std::invalid_argument("UrdfForwardKinematics(" + arm.name + "): wrong number of joints");
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < arm.joints.size(); ++i) {
    const UrdfJoint& joint = arm.joints[i];
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    const double qi = q[static_cast<Eigen::Index>(i)];
    if (joint.type == JointType::kRevolute) {
      motion.linear() = Eigen::AngleAxisd(qi, joint.axis).toRotationMatrix();
    } else {
      motion.translation() = qi * joint.axis;
    }
    X = X * joint.X_ParentJoint * motion;
  }
  return X * arm.X_LastTip;
}

std::filesystem::path ModelsDirectory() {
  if (const char* dir = std::getenv("RIGIDCAL_MODELS_DIR")) return dir;
  return RIGIDCAL_SOURCE_MODELS_DIR;
}

}  // namespace rigidcal::sim
