#include "scenarios/synthetic_cell.h"

#include <cmath>
#include <numbers>
#include <random>

#include "calib/transform.h"
#include "calib/version.h"
#include "dataset/files.h"
#include "kinematics/dvrk_kinematics.h"

namespace rigidcal::scenarios {
namespace {

Eigen::Matrix3d RotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d RotZ(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// A small rotation exp([theta]x), theta in the given frame's axes.
Eigen::Matrix3d SmallRotation(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  return angle == 0 ? Eigen::Matrix3d::Identity()
                    : Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix();
}

class Noise {
 public:
  explicit Noise(std::uint64_t seed) : rng_(seed) {}
  double operator()(double sigma) { return sigma == 0 ? 0.0 : sigma * normal_(rng_); }
  Eigen::Vector3d Vector(double sx, double sy, double sz) {
    return {(*this)(sx), (*this)(sy), (*this)(sz)};
  }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
};

// The cell's true geometry (a modelling choice, not the MuJoCo cell's, but one a dVRK can have: every
// touch within its arm's reach, kinematics::MaxTipDistance_m, which the plausibility gates check):
// the ECM's RCM 0.23 m above the board centre, its shaft pointing down, the camera 0.15 m behind the
// tip (0.32 m from the board at the calibration pose, beyond the D435's minimum range); the PSMs'
// RCMs 0.12 m to either side, 0.11-0.12 m up (the farthest dot 0.22 m away, inside their 0.2335 m).
struct Cell {
  std::map<std::string, Eigen::Isometry3d> X_WB;
  Eigen::Isometry3d X_KC;
  Eigen::VectorXd q_ecm_calibration;
};

Cell MakeCell() {
  Cell cell;
  cell.X_WB["PSM1"] = MakeTransform(RotZ(0.3) * RotX(0.4), {-0.12, 0.02, 0.11});
  cell.X_WB["PSM2"] = MakeTransform(RotZ(-2.8) * RotX(0.35), {0.12, -0.03, 0.12});
  cell.X_WB["ECM"] = MakeTransform(RotZ(0.1), {0.01, -0.02, 0.23});
  cell.q_ecm_calibration = Eigen::Vector4d(0.0, 0.0, 0.06, 0.0);
  // The camera looks along the endoscope: optical z along the shaft (the ECM base's -z at q = 0),
  // 25 mm off the shaft and 0.15 m behind the tip on its mount, tilted 3 degrees.
  const kinematics::ArmModel ecm = kinematics::NominalEcm();
  const Eigen::Isometry3d X_BkK0 = kinematics::ForwardKinematics(ecm, Eigen::VectorXd::Zero(4));
  const Eigen::Matrix3d R_BkC = RotX(std::numbers::pi) * RotX(3 * std::numbers::pi / 180);
  cell.X_KC = MakeTransform(X_BkK0.linear().transpose() * R_BkC, {0.025, 0.0, -0.15});
  return cell;
}

std::string Text(double value) { return dataset::FormatNumber(value); }

}  // namespace

dataset::Dataset MakeSyntheticDataset(const SyntheticCellConfig& config, std::uint64_t seed) {
  const Cell cell = MakeCell();
  const SyntheticNoise& n = config.noise;
  Noise noise(seed);
  dataset::Dataset out;
  out.arms = {"PSM1", "PSM2", "ECM"};
  out.board = config.board;
  out.X_KA = MakeTransform(Eigen::Matrix3d::Identity(), {0, 0, 0.012});
  out.provenance = {{"generator", "rigidcal synthesize (analytic stand-in, no rendering)"},
                    {"version", Version()},
                    {"source_revision", SourceRevision()},
                    {"seed", std::to_string(seed)},
                    {"noise.touch_sigma_m", Text(n.touch_sigma_m)},
                    {"noise.marker_lateral_sigma_m", Text(n.marker_lateral_sigma_m)},
                    {"noise.marker_depth_sigma_m", Text(n.marker_depth_sigma_m)},
                    {"noise.marker_tilt_sigma_rad", Text(n.marker_tilt_sigma_rad)},
                    {"noise.marker_roll_sigma_rad", Text(n.marker_roll_sigma_rad)},
                    {"noise.ecm_position_sigma_m", Text(n.ecm_position_sigma_m)},
                    {"noise.ecm_rotation_sigma_rad", Text(n.ecm_rotation_sigma_rad)},
                    {"predicted.touch_fle_m", Text(std::sqrt(3.0) * n.touch_sigma_m)},
                    {"ecm_motions", std::to_string(config.ecm_motions)},
                    {"ecm_motion_rad", Text(config.ecm_motion_rad)}};

  // Touches: dots 1..n then a point above, tip pointing down onto the board.
  const Eigen::Matrix3Xd p_WD = config.board.DotsInBoard();
  const Eigen::Vector3d p_WAbove(0.01, 0.015, 0.04);
  const kinematics::ArmModel ecm = kinematics::NominalEcm();
  const Eigen::Isometry3d X_BkK_calibration =
      kinematics::ForwardKinematics(ecm, cell.q_ecm_calibration);
  for (const std::string& arm : out.arms) {
    const Eigen::Isometry3d X_BW = cell.X_WB.at(arm).inverse();
    for (int k = 1; k <= config.board.dot_count() + 1; ++k) {
      const int dot = k % (config.board.dot_count() + 1);
      const Eigen::Vector3d p_WQ = dot == 0 ? p_WAbove : Eigen::Vector3d(p_WD.col(dot - 1));
      const Eigen::Vector3d p_BQ =
          X_BW * p_WQ + noise.Vector(n.touch_sigma_m, n.touch_sigma_m, n.touch_sigma_m);
      Eigen::Isometry3d X_BTip;
      if (arm == "ECM") {
        // The ECM touches with its adapter tip A: record the K pose that puts A on the point.
        X_BTip = X_BkK_calibration;
        X_BTip.translation() = p_BQ - X_BTip.linear() * out.X_KA.translation();
      } else {
        X_BTip = MakeTransform(X_BW.linear() * RotX(std::numbers::pi), p_BQ);
      }
      out.touches.push_back({arm, dot, X_BTip, 0});
    }
  }

  // Captures: the calibration pose, then ECM motions in yaw, pitch and roll about the RCM.
  const Eigen::Isometry3d X_WBk = cell.X_WB.at("ECM");
  const double a = config.ecm_motion_rad;
  const std::vector<Eigen::Vector4d> offsets = {{0, 0, 0, 0},         {a, 0, 0, 0},
                                                {0, a, 0, 0},         {0, 0, 0, a},
                                                {-a, -a, 0, 0.5 * a}, {0.5 * a, -a, 0, -a}};
  for (int j = 0; j <= config.ecm_motions; ++j) {
    const Eigen::VectorXd q =
        cell.q_ecm_calibration + offsets[static_cast<size_t>(j) % offsets.size()] *
                                     (1.0 + 0.1 * static_cast<double>(j / offsets.size()));
    const Eigen::Isometry3d X_BkK = kinematics::ForwardKinematics(ecm, q);
    const Eigen::Isometry3d X_CM = (X_WBk * X_BkK * cell.X_KC).inverse();  // M is W
    dataset::Capture capture;
    capture.id = j;
    capture.X_BkK = MakeTransform(
        SmallRotation(noise.Vector(n.ecm_rotation_sigma_rad, n.ecm_rotation_sigma_rad,
                                   n.ecm_rotation_sigma_rad)) *
            X_BkK.linear(),
        X_BkK.translation() +
            noise.Vector(n.ecm_position_sigma_m, n.ecm_position_sigma_m, n.ecm_position_sigma_m));
    capture.X_CM = MakeTransform(
        SmallRotation(noise.Vector(n.marker_tilt_sigma_rad, n.marker_tilt_sigma_rad,
                                   n.marker_roll_sigma_rad)) *
            X_CM.linear(),
        X_CM.translation() + noise.Vector(n.marker_lateral_sigma_m, n.marker_lateral_sigma_m,
                                          n.marker_depth_sigma_m));
    out.captures.push_back(capture);
    if (j == 0) {
      dataset::Truth truth;
      truth.X_WB = cell.X_WB;
      truth.X_WC = X_WBk * X_BkK * cell.X_KC;
      truth.X_KC = cell.X_KC;
      out.truth = truth;
    }
  }

  CameraIntrinsics camera;
  camera.camera_name = "d435_color";
  camera.width = 1280;
  camera.height = 720;
  camera.fx = camera.fy = 920.0;
  camera.cx = 639.5;
  camera.cy = 359.5;
  out.camera = camera;
  return out;
}

}  // namespace rigidcal::scenarios
