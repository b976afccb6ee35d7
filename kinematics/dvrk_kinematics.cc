#include "kinematics/dvrk_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace rigidcal::kinematics {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

DhJoint Revolute(std::string name, double alpha, double a, double d, double offset, double lower,
                 double upper) {
  return {std::move(name), JointType::kRevolute, alpha, a, 0.0, d, offset, lower, upper};
}

DhJoint Prismatic(std::string name, double alpha, double a, double theta, double offset,
                  double lower, double upper) {
  return {std::move(name), JointType::kPrismatic, alpha, a, theta, 0.0, offset, lower, upper};
}

void CheckJoints(const ArmModel& arm, const Eigen::VectorXd& q) {
  if (q.size() != arm.dof()) {
    std::ostringstream message;
    message << arm.name << ": " << q.size() << " joint values for " << arm.dof() << " joints";
    throw std::invalid_argument(message.str());
  }
  if (!q.allFinite()) throw std::invalid_argument(arm.name + ": a joint value is not finite");
}

}  // namespace

Eigen::Isometry3d DhTransform(const DhJoint& joint, double q) {
  const bool revolute = joint.type == JointType::kRevolute;
  const double theta = revolute ? q + joint.offset : joint.theta_rad;
  const double d = revolute ? joint.d_m : q + joint.offset;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(joint.alpha_rad, Eigen::Vector3d::UnitX()));
  X.translate(Eigen::Vector3d(joint.a_m, 0, 0));
  X.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(0, 0, d));
  return X;
}

std::vector<Eigen::Isometry3d> LinkFrames(const ArmModel& arm, const Eigen::VectorXd& q) {
  CheckJoints(arm, q);
  std::vector<Eigen::Isometry3d> frames;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < arm.dof(); ++i) {
    X = X * DhTransform(arm.joints[static_cast<size_t>(i)], q[i]);
    frames.push_back(X);
  }
  return frames;
}

Eigen::Isometry3d ForwardKinematics(const ArmModel& arm, const Eigen::VectorXd& q) {
  return LinkFrames(arm, q).back() * arm.X_LastTip;
}

std::string WhyOutOfLimits(const ArmModel& arm, const Eigen::VectorXd& q) {
  CheckJoints(arm, q);
  for (int i = 0; i < arm.dof(); ++i) {
    const DhJoint& joint = arm.joints[static_cast<size_t>(i)];
    if (q[i] < joint.lower || q[i] > joint.upper) {
      std::ostringstream why;
      why << arm.name << " joint " << i + 1 << " (" << joint.name << ") at " << q[i]
          << " is outside its limits [" << joint.lower << ", " << joint.upper << "]";
      return why.str();
    }
  }
  return {};
}

double MaxTipDistance_m(const ArmModel& arm) {
  double bound_m = arm.X_LastTip.translation().norm();
  // The run of rows translating along one z axis: the range of the sum of their d values.
  double run_lower_m = 0, run_upper_m = 0;
  auto close_run = [&] { bound_m += std::max(std::abs(run_lower_m), std::abs(run_upper_m)); };
  for (size_t i = 0; i < arm.joints.size(); ++i) {
    const DhJoint& joint = arm.joints[i];
    if (i > 0 && (joint.alpha_rad != 0 || joint.a_m != 0)) {
      close_run();
      run_lower_m = run_upper_m = 0;
    }
    bound_m += std::abs(joint.a_m);
    if (joint.type == JointType::kPrismatic) {
      run_lower_m += joint.lower + joint.offset;
      run_upper_m += joint.upper + joint.offset;
    } else {
      run_lower_m += joint.d_m;
      run_upper_m += joint.d_m;
    }
  }
  close_run();
  return bound_m;
}

ArmModel NominalPsm(const std::string& name) {
  ArmModel arm;
  arm.name = name;
  arm.joints = {
      Revolute("outer_yaw", kHalfPi, 0, 0, kHalfPi, -1.588, 1.588),
      Revolute("outer_pitch", -kHalfPi, 0, 0, -kHalfPi, -0.925, 0.925),
      Prismatic("outer_insertion", kHalfPi, 0, 0, -0.4318, 0.0, 0.240),
      Revolute("outer_roll", 0, 0, 0.4162, 0, -4.538, 4.538),
      Revolute("outer_wrist_pitch", -kHalfPi, 0, 0, -kHalfPi, -1.396, 1.396),
      Revolute("outer_wrist_yaw", -kHalfPi, 0.0091, 0, -kHalfPi, -1.396, 1.396),
  };
  Eigen::Matrix3d R;
  R << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  arm.X_LastTip.linear() = R;
  return arm;
}

std::string EndoscopeTypeName(EndoscopeType type) {
  switch (type) {
    case EndoscopeType::kUp30:
      return "30_up";
    case EndoscopeType::kDown30:
      return "30_down";
    case EndoscopeType::kStraight:
      break;
  }
  return "straight";
}

std::optional<EndoscopeType> EndoscopeTypeFromName(const std::string& name) {
  auto ends_with = [&name](const std::string& tail) {
    return name.size() > tail.size() &&
           name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  const bool dvrk = name.rfind("SCOPE_", 0) == 0;
  if (name == "straight" || (dvrk && ends_with("_STRAIGHT"))) return EndoscopeType::kStraight;
  if (name == "30_up" || (dvrk && ends_with("_UP"))) return EndoscopeType::kUp30;
  if (name == "30_down" || (dvrk && ends_with("_DOWN"))) return EndoscopeType::kDown30;
  return std::nullopt;
}

Eigen::Isometry3d X_K0K(EndoscopeType type) {
  // set_endoscope_type: UP composes the tip offset with a -30 degree rotation about X, DOWN +30.
  const double angle_rad = type == EndoscopeType::kUp30     ? -kHalfPi / 3
                           : type == EndoscopeType::kDown30 ? kHalfPi / 3
                                                            : 0.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return X;
}

ArmModel NominalEcm(EndoscopeType endoscope) {
  ArmModel arm;
  arm.name = "ECM";
  arm.joints = {
      Revolute("yaw", kHalfPi, 0, 0, kHalfPi, -1.5708, 1.5708),
      Revolute("pitch", -kHalfPi, 0, 0, -kHalfPi, -0.768, 1.134),
      Prismatic("insertion", kHalfPi, 0, 0, -0.3822, 0.0, 0.255),
      Revolute("roll", 0, 0, 0.3829, 0, -1.552, 1.552),
  };
  Eigen::Matrix3d R;
  R << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  arm.X_LastTip.linear() = R;
  arm.X_LastTip = arm.X_LastTip * X_K0K(endoscope);
  return arm;
}

}  // namespace rigidcal::kinematics
