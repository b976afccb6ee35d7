#include "sim/arm_error.h"

#include <cmath>
#include <stdexcept>

#include "kinematics/inverse_kinematics.h"
#include "rig/reach.h"

namespace rigidcal::sim {

using kinematics::ArmModel;
using kinematics::JointType;

ArmModel PerturbedArm(const ArmModel& nominal, const DhDeltas& deltas) {
  if (static_cast<int>(deltas.size()) != nominal.dof()) {
    throw std::invalid_argument("PerturbedArm(" + nominal.name + "): one delta per joint needed");
  }
  ArmModel arm = nominal;
  for (int i = 0; i < arm.dof(); ++i) {
    kinematics::DhJoint& joint = arm.joints[static_cast<size_t>(i)];
    const Eigen::Vector4d& delta = deltas[static_cast<size_t>(i)];
    joint.alpha_rad += delta[0];
    joint.a_m += delta[1];
    if (joint.type == JointType::kRevolute) {
      joint.offset += delta[2];
      joint.d_m += delta[3];
    } else {
      joint.theta_rad += delta[2];
      joint.offset += delta[3];
    }
  }
  return arm;
}

std::vector<Eigen::VectorXd> WorkspaceSamples(const ArmModel& nominal,
                                              const Eigen::Isometry3d& X_WB, int count,
                                              std::mt19937_64& rng) {
  std::vector<Eigen::VectorXd> samples;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (nominal.dof() == 6) {
    kinematics::IkOptions options;
    options.task = kinematics::IkTask::kPositionAndApproach;
    Eigen::VectorXd seed = Eigen::VectorXd::Zero(6);
    seed[2] = 0.15;
    int attempts = 0;
    while (static_cast<int>(samples.size()) < count) {
      if (++attempts > 4 * count) {
        throw std::runtime_error(nominal.name +
                                 " cannot reach most of the board's workspace from its base: "
                                 "move its RCM (cell.arms." +
                                 nominal.name + ".rcm_m) nearer");
      }
      const Eigen::Vector3d p_W(0.18 * unit(rng) - 0.09, 0.18 * unit(rng) - 0.09, 0.06 * unit(rng));
      const kinematics::IkResult result =
          kinematics::SolveIk(nominal, rig::ReachPoseInBase(X_WB, p_W), seed, options);
      if (result.converged) samples.push_back(result.q);
    }
  } else {
    while (static_cast<int>(samples.size()) < count) {
      Eigen::VectorXd q(nominal.dof());
      q << 0.4 * unit(rng) - 0.2, 0.4 * unit(rng) - 0.2, 0.2 * unit(rng), unit(rng) - 0.5;
      samples.push_back(q);
    }
  }
  return samples;
}

double MeanTipError(const ArmModel& nominal, const ArmModel& truth,
                    const std::vector<Eigen::VectorXd>& samples) {
  double sum = 0;
  for (const Eigen::VectorXd& q : samples) {
    sum += (kinematics::ForwardKinematics(truth, q).translation() -
            kinematics::ForwardKinematics(nominal, q).translation())
               .norm();
  }
  return samples.empty() ? 0.0 : sum / static_cast<double>(samples.size());
}

TrueArm DrawTrueArm(const ArmModel& nominal, const Eigen::Isometry3d& X_WB, double mean_tip_error_m,
                    std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  constexpr double kReach_m = 0.2;
  DhDeltas direction(static_cast<size_t>(nominal.dof()));
  for (Eigen::Vector4d& delta : direction) {
    delta << gauss(rng), kReach_m * gauss(rng), gauss(rng), kReach_m * gauss(rng);
  }
  TrueArm truth{nominal, DhDeltas(direction.size(), Eigen::Vector4d::Zero()), 0.0};
  if (mean_tip_error_m <= 0) return truth;  // nothing else draws from this arm's stream
  const std::vector<Eigen::VectorXd> samples = WorkspaceSamples(nominal, X_WB, 64, rng);
  auto scaled = [&](double scale) {
    DhDeltas deltas = direction;
    for (Eigen::Vector4d& delta : deltas) delta *= scale;
    return deltas;
  };
  // The mean error is nearly linear in the scale for millimetre errors: a few secant-like updates.
  double scale = 1e-3;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const double mean = MeanTipError(nominal, PerturbedArm(nominal, scaled(scale)), samples);
    if (std::abs(mean - mean_tip_error_m) < 1e-3 * mean_tip_error_m) break;
    scale *= mean_tip_error_m / mean;
  }
  truth.deltas = scaled(scale);
  truth.model = PerturbedArm(nominal, truth.deltas);
  truth.mean_tip_error_m = MeanTipError(nominal, truth.model, samples);
  return truth;
}

}  // namespace rigidcal::sim
