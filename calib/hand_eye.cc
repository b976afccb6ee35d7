#include "calib/hand_eye.h"

#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "calib/metrics.h"
#include "calib/transform.h"

namespace rigidcal {
namespace {

struct Motion {
  int i, j;
  Eigen::Isometry3d A, B;
};

std::vector<Motion> AllPairs(const HandEyeMotions& motions) {
  std::vector<Motion> pairs;
  const int m = static_cast<int>(motions.X_BkK.size());
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      const auto ui = static_cast<size_t>(i), uj = static_cast<size_t>(j);
      pairs.push_back({i, j, motions.X_BkK[ui].inverse() * motions.X_BkK[uj],
                       motions.X_CM[ui] * motions.X_CM[uj].inverse()});
    }
  }
  return pairs;
}

// Modified Rodrigues vector 2 sin(theta / 2) axis of a rotation (Tsai-Lenz eq. 9).
Eigen::Vector3d ModifiedRodrigues(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return 2.0 * std::sin(aa.angle() / 2.0) * aa.axis();
}

void CheckFinite(const HandEyeMotions& motions) {
  if (motions.X_BkK.size() != motions.X_CM.size()) {
    throw std::invalid_argument("hand-eye: " + std::to_string(motions.X_BkK.size()) +
                                " ECM poses but " + std::to_string(motions.X_CM.size()) +
                                " marker poses");
  }
  for (size_t j = 0; j < motions.X_BkK.size(); ++j) {
    if (!motions.X_BkK[j].matrix().allFinite() || !motions.X_CM[j].matrix().allFinite()) {
      throw std::invalid_argument("hand-eye: capture " + std::to_string(j) +
                                  " has a pose that is not finite");
    }
  }
}

}  // namespace

std::string WhyMotionsDegenerate(const HandEyeMotions& motions) {
  CheckFinite(motions);
  std::ostringstream why;
  const size_t m = motions.X_BkK.size();
  if (m < 3) {
    why << "AX = XB needs at least 3 captures (2 ECM motions); there are " << m;
    return why.str();
  }
  const std::vector<Motion> pairs = AllPairs(motions);
  std::vector<const Motion*> informative;
  for (const Motion& pair : pairs) {
    if (Eigen::AngleAxisd(pair.A.linear()).angle() >= kMinMotionAngle_rad) {
      informative.push_back(&pair);
    }
  }
  if (informative.size() < 2) {
    why << "the ECM hardly rotates between the captures: fewer than 2 of the " << pairs.size()
        << " capture pairs turn by " << kMinMotionAngle_rad * 180 / std::numbers::pi
        << " degrees or more, and AX = XB needs rotations about two non-parallel axes";
    return why.str();
  }
  double widest_rad = 0;
  for (size_t a = 0; a < informative.size(); ++a) {
    for (size_t b = a + 1; b < informative.size(); ++b) {
      const Eigen::Vector3d axis_a = Eigen::AngleAxisd(informative[a]->A.linear()).axis();
      const Eigen::Vector3d axis_b = Eigen::AngleAxisd(informative[b]->A.linear()).axis();
      // Axes are lines: a and -a are the same axis.
      const double separation = std::acos(std::min(1.0, std::abs(axis_a.dot(axis_b))));
      widest_rad = std::max(widest_rad, separation);
    }
  }
  if (widest_rad < kMinAxisSeparation_rad) {
    why << "all ECM rotations between the captures are about parallel axes (at most "
        << widest_rad * 180 / std::numbers::pi << " degrees apart, "
        << kMinAxisSeparation_rad * 180 / std::numbers::pi
        << " needed): AX = XB cannot fix the camera's rotation about that axis";
  }
  return why.str();
}

void ComputeHandEyeResiduals(const HandEyeMotions& motions, const Eigen::Isometry3d& X_KC,
                             HandEyeSummary* summary) {
  const std::vector<Motion> pairs = AllPairs(motions);
  double sum_rot = 0, sum_trans = 0;
  for (const Motion& pair : pairs) {
    const Eigen::Isometry3d AX = pair.A * X_KC, XB = X_KC * pair.B;
    const double rot = RotationAngleBetween(AX.linear(), XB.linear());
    const double trans = (AX.translation() - XB.translation()).norm();
    sum_rot += rot * rot;
    sum_trans += trans * trans;
  }
  summary->captures_used = static_cast<int>(motions.X_BkK.size());
  summary->pairs_used = static_cast<int>(pairs.size());
  const double n = std::max<double>(1.0, static_cast<double>(pairs.size()));
  summary->rotation_residual_rad = std::sqrt(sum_rot / n);
  summary->translation_residual_m = std::sqrt(sum_trans / n);
}

HandEyeEstimate SolveHandEyeTsaiLenz(const HandEyeMotions& motions) {
  HandEyeEstimate estimate;
  estimate.summary.reason = WhyMotionsDegenerate(motions);
  if (!estimate.summary.reason.empty()) return estimate;

  const std::vector<Motion> pairs = AllPairs(motions);
  const auto rows = static_cast<Eigen::Index>(3 * pairs.size());
  // Rotation (eq. 12): skew(P_A + P_B) P' = P_B - P_A.
  Eigen::MatrixXd M(rows, 3);
  Eigen::VectorXd v(rows);
  for (size_t k = 0; k < pairs.size(); ++k) {
    const Eigen::Vector3d P_A = ModifiedRodrigues(pairs[k].A.linear());
    const Eigen::Vector3d P_B = ModifiedRodrigues(pairs[k].B.linear());
    M.middleRows<3>(static_cast<Eigen::Index>(3 * k)) = Skew(P_A + P_B);
    v.segment<3>(static_cast<Eigen::Index>(3 * k)) = P_B - P_A;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd_rot(M, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::Vector3d s = svd_rot.singularValues();
  estimate.summary.rotation_condition = s[2] > 0 ? s[0] / s[2] : HandEyeSummary::kNaN;
  const Eigen::Vector3d P_prime = svd_rot.solve(v);
  const Eigen::Vector3d P_X = 2.0 * P_prime / std::sqrt(1.0 + P_prime.squaredNorm());
  // eq. 10: R = (1 - |P|^2 / 2) I + (P P^T + sqrt(4 - |P|^2) skew(P)) / 2.
  const double p2 = P_X.squaredNorm();
  const Eigen::Matrix3d R_KC = NearestRotation(
      (1.0 - p2 / 2.0) * Eigen::Matrix3d::Identity() +
      0.5 * (P_X * P_X.transpose() + std::sqrt(std::max(0.0, 4.0 - p2)) * Skew(P_X)));

  // Translation (eq. 15): (R_A - I) p_X = R_X p_B - p_A.
  Eigen::MatrixXd N(rows, 3);
  Eigen::VectorXd w(rows);
  for (size_t k = 0; k < pairs.size(); ++k) {
    N.middleRows<3>(static_cast<Eigen::Index>(3 * k)) =
        pairs[k].A.linear() - Eigen::Matrix3d::Identity();
    w.segment<3>(static_cast<Eigen::Index>(3 * k)) =
        R_KC * pairs[k].B.translation() - pairs[k].A.translation();
  }
  const Eigen::Vector3d p_KC = N.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(w);
  estimate.X_KC = MakeTransform(R_KC, p_KC);
  ComputeHandEyeResiduals(motions, estimate.X_KC, &estimate.summary);
  estimate.summary.usable = true;
  return estimate;
}

}  // namespace rigidcal
