#pragma once
// The arms' kinematic error (../shared/facts.md, "dVRK accuracy", modelling choice): the true arm
// that MuJoCo simulates is the nominal modified-DH model with every DH parameter perturbed (alpha,
// a, theta, d of each row; theta of a revolute joint and d of a prismatic one are its joint
// offset), by a seeded random direction scaled so that the mean tip error over the arm's workspace
// is the configured figure. The tip error at q is |p_tip_true(q) - p_tip_nominal(q)|, both in the
// arm's base frame: what the arm reports against where its tip is, with exact joint readings.

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "kinematics/dvrk_kinematics.h"

namespace rigidcal::sim {

/// Per DH row: (delta alpha rad, delta a m, delta theta rad, delta d m).
using DhDeltas = std::vector<Eigen::Vector4d>;

/// `nominal` with its DH rows changed by `deltas` (one per joint).
kinematics::ArmModel PerturbedArm(const kinematics::ArmModel& nominal, const DhDeltas& deltas);

/// Joint values spread over an arm's workspace at the board: for a PSM, the nominal IK solutions
/// that reach `count` points uniform in the box |x|, |y| <= 0.09 m, 0 <= z <= 0.06 m of W; for the
/// ECM, joints uniform in yaw, pitch within +-0.2 rad, insertion 0..0.2 m, roll within +-0.5 rad.
std::vector<Eigen::VectorXd> WorkspaceSamples(const kinematics::ArmModel& nominal,
                                              const Eigen::Isometry3d& X_WB, int count,
                                              std::mt19937_64& rng);

/// Mean over `samples` of the tip error between `truth` and `nominal`, metres.
double MeanTipError(const kinematics::ArmModel& nominal, const kinematics::ArmModel& truth,
                    const std::vector<Eigen::VectorXd>& samples);

struct TrueArm {
  kinematics::ArmModel model;
  DhDeltas deltas;
  double mean_tip_error_m = 0;  ///< Over the samples it was scaled on.
};

/// Draws a random DH perturbation (angles and lengths in the ratio 1 rad : 0.2 m, the arm's reach)
/// and scales it so that the mean tip error over 64 workspace samples is `mean_tip_error_m` to 0.1
/// %. Zero gives the nominal arm exactly.
TrueArm DrawTrueArm(const kinematics::ArmModel& nominal, const Eigen::Isometry3d& X_WB,
                    double mean_tip_error_m, std::mt19937_64& rng);

}  // namespace rigidcal::sim
