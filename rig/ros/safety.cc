#include "rig/ros/safety.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

namespace rigidcal::rig::ros_backend {
namespace {

bool IsRevolute(const kinematics::ArmModel& model, int i) {
  return model.joints[static_cast<size_t>(i)].type == kinematics::JointType::kRevolute;
}

// A joint vector for messages: degrees for revolute joints, millimetres for prismatic ones.
std::string JointsText(const kinematics::ArmModel& model, const Eigen::VectorXd& q) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "[";
  for (int i = 0; i < q.size(); ++i) {
    if (i) out << ", ";
    if (i < model.dof() && IsRevolute(model, i)) {
      out << q[i] * 180.0 / std::numbers::pi << " deg";
    } else {
      out << q[i] * 1e3 << " mm";
    }
  }
  out << "]";
  return out.str();
}

void CheckSize(const kinematics::ArmModel& model, const Eigen::VectorXd& q, const char* what) {
  if (q.size() != model.dof()) {
    throw std::invalid_argument("PlanJointMotion(" + model.name + "): " + what + " has " +
                                std::to_string(q.size()) + " joints, the arm " +
                                std::to_string(model.dof()));
  }
  if (!q.allFinite()) {
    throw std::invalid_argument("PlanJointMotion(" + model.name + "): " + what + " is not finite");
  }
}

// How far each joint and each tip coordinate is beyond the envelope (0 inside).
struct Excess {
  Eigen::VectorXd joint;
  Eigen::Vector3d tip;
};

Excess ExcessOf(const kinematics::ArmModel& model, const ArmEnvelope& envelope,
                const Eigen::VectorXd& q) {
  // The model's limits always apply: measure against the joint box inside them.
  Eigen::VectorXd lower = envelope.joint_lower, upper = envelope.joint_upper;
  for (int i = 0; i < model.dof(); ++i) {
    lower[i] = std::max(lower[i], model.joints[static_cast<size_t>(i)].lower);
    upper[i] = std::min(upper[i], model.joints[static_cast<size_t>(i)].upper);
  }
  Excess excess;
  excess.joint = (lower - q).cwiseMax(q - upper).cwiseMax(0.0);
  const Eigen::Vector3d p = kinematics::ForwardKinematics(model, q).translation();
  excess.tip = (envelope.p_BTip_min - p).cwiseMax(p - envelope.p_BTip_max).cwiseMax(0.0);
  return excess;
}

// True when no joint and no tip coordinate is further beyond its limit than at the start (within
// 1e-6 rad or m for the joints, which move linearly, and 0.1 mm for the tip, whose path curves).
bool NoFurtherOut(const Excess& start, const Excess& here) {
  return (here.joint.array() <= start.joint.array() + 1e-6).all() &&
         (here.tip.array() <= start.tip.array() + 1e-4).all();
}

}  // namespace

ArmEnvelope DefaultEnvelope(const kinematics::ArmModel& model) {
  ArmEnvelope envelope;
  envelope.joint_lower.resize(model.dof());
  envelope.joint_upper.resize(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    envelope.joint_lower[i] = model.joints[static_cast<size_t>(i)].lower;
    envelope.joint_upper[i] = model.joints[static_cast<size_t>(i)].upper;
  }
  return envelope;
}

std::string WhyEnvelopeInvalid(const kinematics::ArmModel& model, const ArmEnvelope& envelope) {
  std::ostringstream why;
  if (envelope.joint_lower.size() != model.dof() || envelope.joint_upper.size() != model.dof()) {
    why << model.name << ": the envelope's joint limits have " << envelope.joint_lower.size()
        << " and " << envelope.joint_upper.size() << " values, the arm " << model.dof()
        << " joints";
    return why.str();
  }
  for (int i = 0; i < model.dof(); ++i) {
    if (!(envelope.joint_lower[i] <= envelope.joint_upper[i])) {
      why << model.name << ": the envelope's joint " << i + 1 << " has lower "
          << envelope.joint_lower[i] << " above upper " << envelope.joint_upper[i];
      return why.str();
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (!(envelope.p_BTip_min[k] < envelope.p_BTip_max[k])) {
      why << model.name << ": the envelope's tip box is empty along axis "
          << "xyz"[k];
      return why.str();
    }
  }
  if (!(envelope.max_revolute_speed_rad_s > 0) || !(envelope.max_prismatic_speed_m_s > 0) ||
      !(envelope.max_tip_speed_m_s > 0)) {
    return model.name + ": the envelope's speed limits must be positive";
  }
  return {};
}

std::string WhyOutside(const kinematics::ArmModel& model, const ArmEnvelope& envelope,
                       const Eigen::VectorXd& q) {
  if (std::string why = kinematics::WhyOutOfLimits(model, q); !why.empty()) return why;
  std::ostringstream why;
  why << std::fixed << std::setprecision(1);
  for (int i = 0; i < model.dof(); ++i) {
    const double scale = IsRevolute(model, i) ? 180.0 / std::numbers::pi : 1e3;
    const char* unit = IsRevolute(model, i) ? " deg" : " mm";
    if (q[i] < envelope.joint_lower[i] || q[i] > envelope.joint_upper[i]) {
      why << model.name << " joint " << i + 1 << " (" << model.joints[static_cast<size_t>(i)].name
          << ") at " << q[i] * scale << unit << " is outside the envelope's ["
          << envelope.joint_lower[i] * scale << ", " << envelope.joint_upper[i] * scale << "]"
          << unit;
      return why.str();
    }
  }
  const Eigen::Vector3d p_BTip = kinematics::ForwardKinematics(model, q).translation();
  for (int k = 0; k < 3; ++k) {
    if (p_BTip[k] < envelope.p_BTip_min[k] || p_BTip[k] > envelope.p_BTip_max[k]) {
      why << model.name << " tip at (" << p_BTip.x() * 1e3 << ", " << p_BTip.y() * 1e3 << ", "
          << p_BTip.z() * 1e3 << ") mm in its base frame is outside the envelope's box along "
          << "xyz"[k] << ": [" << envelope.p_BTip_min[k] * 1e3 << ", "
          << envelope.p_BTip_max[k] * 1e3 << "] mm";
      return why.str();
    }
  }
  return {};
}

JointMotionPlan PlanJointMotion(const kinematics::ArmModel& model, const ArmEnvelope& envelope,
                                const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                                double step_period_s) {
  CheckSize(model, q_start, "the start");
  CheckSize(model, q_goal, "the goal");
  if (!(step_period_s > 0)) {
    throw std::invalid_argument("PlanJointMotion(" + model.name +
                                "): the step period must be positive");
  }
  if (const std::string why = WhyEnvelopeInvalid(model, envelope); !why.empty()) {
    throw std::invalid_argument("PlanJointMotion: " + why);
  }
  const std::string goal_text = JointsText(model, q_goal);
  if (const std::string why = WhyOutside(model, envelope, q_goal); !why.empty()) {
    throw MotionRefused("refused: " + model.name + " move_jp to " + goal_text + ": " + why);
  }
  // Check the straight path densely: every 1 mm of tip travel and every 0.1 degree (or 0.1 mm) of
  // joint travel, whichever is finer, so no excursion between steps escapes the box.
  const Eigen::VectorXd delta = q_goal - q_start;
  const Eigen::Vector3d p_start = kinematics::ForwardKinematics(model, q_start).translation();
  const double tip_chord_m =
      (kinematics::ForwardKinematics(model, q_goal).translation() - p_start).norm();
  double joint_steps_needed = 0, checks_needed = tip_chord_m / 1e-3;
  for (int i = 0; i < model.dof(); ++i) {
    const bool revolute = IsRevolute(model, i);
    const double speed =
        revolute ? envelope.max_revolute_speed_rad_s : envelope.max_prismatic_speed_m_s;
    joint_steps_needed = std::max(joint_steps_needed, std::abs(delta[i]) / (speed * step_period_s));
    checks_needed = std::max(checks_needed,
                             std::abs(delta[i]) / (revolute ? 0.1 * std::numbers::pi / 180 : 1e-4));
  }
  const int checks = std::max(1, static_cast<int>(std::ceil(checks_needed)));
  double path_length_m = 0;
  Eigen::Vector3d p_previous = p_start;
  const Excess start_excess = ExcessOf(model, envelope, q_start);
  for (int c = 1; c <= checks; ++c) {
    const Eigen::VectorXd q = q_start + delta * (static_cast<double>(c) / checks);
    // An arm found outside the envelope (where a person left it) may be brought back in, never
    // taken further out: a point of the path may be outside only by no more than the start was.
    // (A joint read a hair beyond its limit, as an encoder at the end stop reads, counts alike.)
    if (const std::string why = WhyOutside(model, envelope, q);
        !why.empty() && !NoFurtherOut(start_excess, ExcessOf(model, envelope, q))) {
      throw MotionRefused("refused: " + model.name + " move_jp to " + goal_text + ": on the way, " +
                          why);
    }
    const Eigen::Vector3d p = kinematics::ForwardKinematics(model, q).translation();
    path_length_m += (p - p_previous).norm();
    p_previous = p;
  }
  // The tip's speed is at most its path length over the duration when the steps are even in
  // joint space; the tip moves at a varying rate along the path, so keep a margin of 1.5 for the
  // fastest part (the path above is sampled finely enough to bound it).
  const double tip_steps_needed =
      1.5 * path_length_m / (envelope.max_tip_speed_m_s * step_period_s);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(std::max(joint_steps_needed, tip_steps_needed))));
  JointMotionPlan plan;
  plan.arm = model.name;
  plan.q_start = q_start;
  plan.q_goal = q_goal;
  plan.step_period_s = step_period_s;
  for (int s = 1; s <= steps; ++s)
    plan.steps.push_back(q_start + delta * (static_cast<double>(s) / steps));
  plan.steps.back() = q_goal;
  // Check the tip speed of every step against the limit (the margin above should make this hold;
  // if the path is very uneven, refuse rather than move fast).
  Eigen::Vector3d p_step = p_start;
  for (const Eigen::VectorXd& q : plan.steps) {
    const Eigen::Vector3d p = kinematics::ForwardKinematics(model, q).translation();
    if ((p - p_step).norm() / step_period_s > envelope.max_tip_speed_m_s * (1 + 1e-9)) {
      throw MotionRefused("refused: " + model.name + " move_jp to " + goal_text +
                          ": the tip would exceed the envelope's speed limit");
    }
    p_step = p;
  }
  return plan;
}

std::string JointMotionPlan::Describe() const {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << arm << " move_jp from [";
  for (int i = 0; i < q_start.size(); ++i) out << (i ? ", " : "") << q_start[i];
  out << "] to [";
  for (int i = 0; i < q_goal.size(); ++i) out << (i ? ", " : "") << q_goal[i];
  out << "] (rad, m) in " << steps.size() << " steps over " << duration_s() << " s";
  return out.str();
}

StillWindow SummariseStillWindow(const std::vector<Eigen::Isometry3d>& X_BTip_readings) {
  if (X_BTip_readings.empty()) {
    throw std::invalid_argument("SummariseStillWindow: no readings");
  }
  Eigen::Vector3d p_mean = Eigen::Vector3d::Zero();
  Eigen::Vector4d q_sum = Eigen::Vector4d::Zero();
  const Eigen::Quaterniond q_first(X_BTip_readings.front().rotation());
  for (const Eigen::Isometry3d& X : X_BTip_readings) {
    p_mean += X.translation();
    Eigen::Quaterniond q(X.rotation());
    if (q.dot(q_first) < 0) q.coeffs() = -q.coeffs();
    q_sum += q.coeffs();
  }
  p_mean /= static_cast<double>(X_BTip_readings.size());
  const Eigen::Quaterniond q_mean(Eigen::Vector4d(q_sum.normalized()));
  StillWindow window;
  window.samples = static_cast<int>(X_BTip_readings.size());
  window.X_BTip_mean.linear() = q_mean.toRotationMatrix();
  window.X_BTip_mean.translation() = p_mean;
  for (const Eigen::Isometry3d& X : X_BTip_readings) {
    window.max_position_spread_m =
        std::max(window.max_position_spread_m, (X.translation() - p_mean).norm());
    window.max_rotation_spread_rad = std::max(
        window.max_rotation_spread_rad, Eigen::Quaterniond(X.rotation()).angularDistance(q_mean));
  }
  return window;
}

bool AtJointGoal(const kinematics::ArmModel& model, const Eigen::VectorXd& q,
                 const Eigen::VectorXd& goal, double revolute_tolerance_rad,
                 double prismatic_tolerance_m) {
  if (q.size() != goal.size() || q.size() != model.dof()) return false;
  for (int i = 0; i < goal.size(); ++i) {
    const bool revolute =
        model.joints[static_cast<size_t>(i)].type == kinematics::JointType::kRevolute;
    if (std::abs(q[i] - goal[i]) > (revolute ? revolute_tolerance_rad : prismatic_tolerance_m))
      return false;
  }
  return true;
}

}  // namespace rigidcal::rig::ros_backend
