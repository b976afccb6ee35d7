#include "bench/methods.h"

#include <stdexcept>
#include <variant>

#include "calib/frames.h"
#include "rig/reach.h"
#include "scenarios/calibrate.h"

namespace rigidcal::bench {

Eigen::Isometry3d Method::CameraPoseInW(const Eigen::Isometry3d& X_BkK) const {
  return X_WB.at(std::string(kEcm)) * X_BkK * X_KC;
}

Eigen::Vector3d Method::CameraPointInW(const Eigen::Isometry3d& X_BkK,
                                       const Eigen::Vector3d& p_C) const {
  return CameraPoseInW(X_BkK) * p_C;
}

Eigen::Vector3d Method::WorldPointInBase(const std::string& arm, const Eigen::Vector3d& p_W) const {
  const auto found = X_WB.find(arm);
  if (found == X_WB.end()) throw std::out_of_range("method " + name + " has no X_WB of " + arm);
  return found->second.inverse() * p_W;
}

rig::CartesianGoal ReachGoal(const Method& method, const std::string& arm,
                             const Eigen::Vector3d& p_W) {
  rig::CartesianGoal goal;
  goal.X_BTip = rig::ReachPoseInBase(method.X_WB.at(arm), p_W);
  goal.constraint = rig::GoalConstraint::kPositionAndApproach;
  return goal;
}

void MoveTipTo(rig::Arm& arm, const Method& method, const Eigen::Vector3d& p_W) {
  rig::CartesianGoal goal = ReachGoal(method, arm.name(), p_W);
  try {
    arm.move_cp(goal);
  } catch (const rig::UnreachableError&) {
    goal.constraint = rig::GoalConstraint::kPosition;
    arm.move_cp(goal);
  }
}

std::string ArmMethodFor(const std::string& hand_eye_method) {
  if (hand_eye_method == "rigidcal" || hand_eye_method == "rigidcal_procrustes") {
    return hand_eye_method;
  }
  return "rigidcal";
}

std::string SetupOf(const std::string& hand_eye_method, const dataset::Estimate& estimate) {
  int captures = 0;
  for (const auto& [key, value] : estimate.diagnostics) {
    if (key == "setup" && std::holds_alternative<std::string>(value))
      return std::get<std::string>(value);
    if (key == "captures_used" && std::holds_alternative<int>(value))
      captures = std::get<int>(value);
  }
  if (scenarios::IsChainHandEye(hand_eye_method)) return "chain: touches + capture 0";
  return "paper: " + (captures > 0 ? std::to_string(captures) : std::string("the")) +
         " captures of the board's marker";
}

std::vector<Method> MethodsOf(const dataset::CalibrationFile& calibration) {
  std::vector<Method> methods;
  for (const auto& [hand_eye_name, hand_eye] : calibration.hand_eye) {
    Method method;
    method.name = hand_eye_name;
    method.hand_eye_method = hand_eye_name;
    method.arm_method = ArmMethodFor(hand_eye_name);
    method.setup = SetupOf(hand_eye_name, hand_eye);
    method.usable = true;
    for (std::string_view arm_view : kArmNames) {
      const std::string arm(arm_view);
      const dataset::EstimatesByMethod* arm_calibration = dataset::Find(calibration.arms, arm);
      const dataset::Estimate* estimate =
          arm_calibration ? dataset::Find(arm_calibration->by_method, method.arm_method) : nullptr;
      if (!estimate || !estimate->usable || !estimate->X) {
        method.usable = false;
        method.reason = arm + " registration (" + method.arm_method + ") " +
                        (estimate ? "unusable: " + estimate->reason : "missing");
        break;
      }
      method.X_WB[arm] = *estimate->X;
    }
    if (method.usable) {
      if (!hand_eye.usable || !hand_eye.X) {
        method.usable = false;
        method.reason = "hand-eye unusable: " + hand_eye.reason;
      } else {
        method.X_KC = *hand_eye.X;
      }
    }
    if (!method.usable) method.X_WB.clear();
    methods.push_back(std::move(method));
  }
  return methods;
}

}  // namespace rigidcal::bench
