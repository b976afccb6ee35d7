#include "rig/charuco_poses.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace rigidcal::rig {
namespace {

double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = ((a.transpose() * b).trace() - 1.0) / 2.0;
  return std::acos(std::clamp(c, -1.0, 1.0));
}

// The grid from lower to upper in `step`, both ends included (the upper end added when the step
// does not land on it).
std::vector<double> Grid(double lower, double upper, double step) {
  std::vector<double> values;
  const int n = static_cast<int>(std::floor((upper - lower) / step + 1e-9));
  for (int i = 0; i <= n; ++i) values.push_back(lower + i * step);
  if (values.empty() || upper - values.back() > 1e-9) values.push_back(upper);
  return values;
}

}  // namespace

std::string WhyTargetNotInView(const CameraIntrinsics& camera, const CharucoTarget& target,
                               const Eigen::Isometry3d& X_BkT, const Eigen::Isometry3d& X_BkC,
                               double image_margin, double max_viewing_angle_rad) {
  const Eigen::Isometry3d X_CT = X_BkC.inverse() * X_BkT;
  const Eigen::Vector2d size = target.size_m();
  const double grow = target.square_length_m / 2;
  const double u_min = image_margin * camera.width, u_max = camera.width - u_min;
  const double v_min = image_margin * camera.height, v_max = camera.height - v_min;
  for (const Eigen::Vector2d& xy :
       {Eigen::Vector2d(-grow, -grow), Eigen::Vector2d(size.x() + grow, -grow),
        Eigen::Vector2d(size.x() + grow, size.y() + grow),
        Eigen::Vector2d(-grow, size.y() + grow)}) {
    const Eigen::Vector3d p_CQ = X_CT * Eigen::Vector3d(xy.x(), xy.y(), 0);
    if (!(p_CQ.z() > 0)) return "a corner of the target is behind the camera";
    const Eigen::Vector2d uv = ProjectToPixel(camera, p_CQ);
    if (uv.x() < u_min || uv.x() > u_max || uv.y() < v_min || uv.y() > v_max) {
      std::ostringstream why;
      why.precision(4);
      why << "a corner of the target is at pixel (" << uv.x() << ", " << uv.y()
          << "), outside the view less its margin";
      return why.str();
    }
  }
  const Eigen::Vector3d p_CCentre = X_CT * Eigen::Vector3d(size.x() / 2, size.y() / 2, 0);
  // T's z points into the print (calib/charuco_target.h): the angle to its normal either way.
  const double cosine = std::abs(X_CT.linear().col(2).dot(p_CCentre.normalized()));
  if (std::acos(std::clamp(cosine, -1.0, 1.0)) > max_viewing_angle_rad) {
    return "the target is seen too obliquely";
  }
  return "";
}

CharucoPosePlan PlanCharucoPoses(const kinematics::ArmModel& ecm,
                                 const Eigen::VectorXd& q_reference, const Eigen::Isometry3d& X_KC,
                                 const Eigen::Isometry3d& X_BkT, const CharucoTarget& target,
                                 const CameraIntrinsics& camera, const CharucoPoseRule& rule) {
  if (q_reference.size() != 4 || ecm.dof() != 4) {
    throw std::invalid_argument("PlanCharucoPoses: the ECM has 4 joints; q_reference has " +
                                std::to_string(q_reference.size()));
  }
  if (rule.count < 3 || !(rule.yaw_pitch_step_rad > 0) || !(rule.roll_step_rad > 0)) {
    throw std::invalid_argument(
        "PlanCharucoPoses: count must be at least 3 and the steps positive");
  }
  CharucoPosePlan plan;
  const auto usable = [&](const Eigen::VectorXd& q, std::string* why) {
    for (int i = 0; i < 4; ++i) {
      if (q[i] < rule.joint_lower[i] - 1e-12 || q[i] > rule.joint_upper[i] + 1e-12) {
        *why = "joint " + std::to_string(i + 1) + " outside the envelope";
        return false;
      }
    }
    if (const std::string limits = kinematics::WhyOutOfLimits(ecm, q); !limits.empty()) {
      *why = limits;
      return false;
    }
    const Eigen::Isometry3d X_BkK = kinematics::ForwardKinematics(ecm, q);
    const Eigen::Vector3d p = X_BkK.translation();
    if ((p.array() < rule.p_BkK_min.array()).any() || (p.array() > rule.p_BkK_max.array()).any()) {
      *why = "the tip outside the envelope's box";
      return false;
    }
    *why = WhyTargetNotInView(camera, target, X_BkT, X_BkK * X_KC, rule.image_margin,
                              rule.max_viewing_angle_rad);
    return why->empty();
  };

  std::string why_reference;
  if (!usable(q_reference, &why_reference)) {
    plan.reason = "the reference pose cannot start the ChArUco session: " + why_reference;
    return plan;
  }
  std::vector<Eigen::VectorXd> visible;
  std::vector<Eigen::Matrix3d> R_visible;
  for (double yaw : Grid(rule.joint_lower[0], rule.joint_upper[0], rule.yaw_pitch_step_rad)) {
    for (double pitch : Grid(rule.joint_lower[1], rule.joint_upper[1], rule.yaw_pitch_step_rad)) {
      for (double roll : Grid(rule.joint_lower[3], rule.joint_upper[3], rule.roll_step_rad)) {
        Eigen::VectorXd q(4);
        q << yaw, pitch, q_reference[2], roll;
        std::string why;
        const bool ok = usable(q, &why);
        const bool in_envelope = ok || why.find("target") != std::string::npos;
        plan.candidates += in_envelope ? 1 : 0;
        if (!ok) continue;
        visible.push_back(q);
        R_visible.push_back((kinematics::ForwardKinematics(ecm, q) * X_KC).linear());
      }
    }
  }
  plan.visible = static_cast<int>(visible.size());

  plan.q.push_back(q_reference);
  std::vector<Eigen::Matrix3d> R_chosen = {
      (kinematics::ForwardKinematics(ecm, q_reference) * X_KC).linear()};
  std::vector<double> nearest(visible.size(), std::numeric_limits<double>::infinity());
  plan.min_pairwise_angle_rad = std::numeric_limits<double>::infinity();
  while (static_cast<int>(plan.q.size()) < rule.count) {
    int best = -1;
    double best_angle = 0;
    for (size_t k = 0; k < visible.size(); ++k) {
      nearest[k] = std::min(nearest[k], AngleBetween(R_visible[k], R_chosen.back()));
      if (nearest[k] > best_angle + 1e-12) {
        best_angle = nearest[k];
        best = static_cast<int>(k);
      }
    }
    // An angle of 1e-3 rad is the same pose to the solvers (kMinMotionAngle_rad is 1 degree).
    if (best < 0 || best_angle < 1e-3) break;
    plan.q.push_back(visible[static_cast<size_t>(best)]);
    R_chosen.push_back(R_visible[static_cast<size_t>(best)]);
    plan.min_pairwise_angle_rad = std::min(plan.min_pairwise_angle_rad, best_angle);
  }
  if (static_cast<int>(plan.q.size()) < rule.count) {
    plan.reason = "only " + std::to_string(plan.q.size()) +
                  " distinct ECM poses see the target (of " + std::to_string(plan.candidates) +
                  " in the envelope, " + std::to_string(plan.visible) + " see it whole); " +
                  std::to_string(rule.count) + " were asked for";
    plan.q.clear();
  }
  return plan;
}

}  // namespace rigidcal::rig
