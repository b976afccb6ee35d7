#include "rig/touching.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace rigidcal::rig {

std::string WhyPlanInvalid(Rig& rig, const TouchingPlan& plan) {
  const std::vector<std::string> names = rig.arm_names();
  auto has = [&](const std::string& arm) {
    return std::find(names.begin(), names.end(), arm) != names.end();
  };
  std::ostringstream why;
  if (plan.dot_count < 3) {
    why << "the plan touches " << plan.dot_count << " dots; the method needs at least 3";
    return why.str();
  }
  for (const std::string& arm : plan.arms) {
    if (!has(arm)) return "the rig has no arm '" + arm + "' to touch with";
  }
  for (const auto& [arm, goal] : plan.park_jp) {
    if (!has(arm)) return "the rig has no arm '" + arm + "' to park";
    if (goal.size() != rig.arm(arm).dof()) {
      why << "the park goal of " << arm << " has " << goal.size() << " joints, the arm "
          << rig.arm(arm).dof();
      return why.str();
    }
  }
  if (!has("ECM")) return "the rig has no ECM to move the camera with";
  const int ecm_dof = rig.arm("ECM").dof();
  if (plan.ecm_calibration_jp.size() != ecm_dof) {
    why << "the ECM calibration goal has " << plan.ecm_calibration_jp.size() << " joints, the ECM "
        << ecm_dof;
    return why.str();
  }
  for (size_t j = 0; j < plan.ecm_further_jp.size(); ++j) {
    if (plan.ecm_further_jp[j].size() != ecm_dof) {
      why << "ECM goal " << j + 1 << " has " << plan.ecm_further_jp[j].size() << " joints, the ECM "
          << ecm_dof;
      return why.str();
    }
  }
  return {};
}

TouchingRecord RunTouchingProcedure(Rig& rig, Operator& touch_operator, const TouchingPlan& plan) {
  if (const std::string why = WhyPlanInvalid(rig, plan); !why.empty()) {
    throw std::invalid_argument("RunTouchingProcedure: " + why);
  }
  TouchingRecord record;
  for (const std::string& name : plan.arms) {
    Arm& arm = rig.arm(name);
    std::vector<TouchTarget> targets;
    for (int dot = 1; dot <= plan.dot_count; ++dot) targets.push_back({dot});
    targets.push_back({0});
    for (const TouchTarget& target : targets) {
      touch_operator.PlaceTip(arm, target);
      record.touches.push_back({name, target, arm.measured_cp(), arm.measured_js()});
    }
    if (auto park = plan.park_jp.find(name); park != plan.park_jp.end()) arm.move_jp(park->second);
  }
  Arm& ecm = rig.arm("ECM");
  std::vector<Eigen::VectorXd> goals = {plan.ecm_calibration_jp};
  goals.insert(goals.end(), plan.ecm_further_jp.begin(), plan.ecm_further_jp.end());
  for (size_t j = 0; j < goals.size(); ++j) {
    ecm.move_jp(goals[j]);
    RecordedCapture capture;
    capture.id = static_cast<int>(j);
    capture.ecm_measured_cp = ecm.measured_cp();
    capture.ecm_measured_js = ecm.measured_js();
    capture.frame = rig.camera().capture_after(capture.ecm_measured_cp.timestamp_s);
    record.captures.push_back(std::move(capture));
  }
  return record;
}

}  // namespace rigidcal::rig
