#include "sim/true_cell.h"

#include <numbers>
#include <stdexcept>

#include "calib/frames.h"
#include "sim/mjcf.h"
#include "sim/renderer.h"
#include "sim/stereo_camera.h"
#include "sim/urdf_arm.h"

namespace rigidcal::sim {

std::mt19937_64 MakeRandom(std::uint64_t seed, RandomStream stream, std::uint32_t index) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(stream), index};
  return std::mt19937_64(sequence);
}

TrueCell::TrueCell(const SimulationConfig& config, std::uint64_t seed)
    : config_(config), seed_(seed) {
  InstallMujocoHandlers();
  const NoiseConfig& noise = config_.noise;
  std::mt19937_64 base_rng = MakeRandom(seed, RandomStream::kBasePlacement);
  std::normal_distribution<double> gauss(0.0, 1.0);
  CellTruthGeometry geometry;
  std::uint32_t index = 0;
  for (std::string_view arm_view : kArmNames) {
    const std::string arm(arm_view);
    const auto placement = config_.cell.arms.find(arm);
    if (placement == config_.cell.arms.end()) {
      throw ConfigError("the cell places no " + arm + " (cell.arms." + arm + ")");
    }
    nominal_[arm] = arm == kEcm ? kinematics::NominalEcm() : kinematics::NominalPsm(arm);
    // The setup joints put the base off its design: a small rotation about a random axis and a
    // translation, drawn whatever their size so that the stream does not depend on it.
    const Eigen::Vector3d axis(gauss(base_rng), gauss(base_rng), gauss(base_rng));
    const double angle = noise.base_rotation_jitter_deg * std::numbers::pi / 180 * gauss(base_rng);
    const Eigen::Vector3d shift(gauss(base_rng), gauss(base_rng), gauss(base_rng));
    Eigen::Isometry3d X_WB = DesignedBasePose(placement->second);
    X_WB.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix() * X_WB.linear();
    X_WB.translation() += noise.base_position_jitter_mm * 1e-3 * shift;
    X_WB_true_[arm] = X_WB;
    std::mt19937_64 arm_rng = MakeRandom(seed, RandomStream::kKinematicError, index++);
    true_[arm] = DrawTrueArm(nominal_[arm], X_WB, noise.kinematic_error_mean_mm * 1e-3, arm_rng);
    geometry.arms[arm] = ParseArmUrdf(ArmUrdf(true_[arm].model));
    geometry.X_WB[arm] = X_WB;
  }
  std::mt19937_64 adapter_rng = MakeRandom(seed, RandomStream::kAdapter);
  const Eigen::Vector3d adapter_error(gauss(adapter_rng), gauss(adapter_rng), gauss(adapter_rng));
  X_KA_true_ = config_.cell.X_KA;
  X_KA_true_.translation() += noise.adapter_tolerance_mm * 1e-3 * adapter_error;
  geometry.X_KA = X_KA_true_;
  geometry.X_CR = TrueRightEyeInLeft(config_.camera, noise);

  // The print's scale error: the board's dots and marker as printed, about the board's centre
  // (W's origin stays the dots' centroid, and the marker's x axis still points at dot 1).
  if (const std::string why = WhyInvalidPrintScale(noise.board_print_scale); !why.empty()) {
    throw ConfigError("noise.board_print_scale: " + why);
  }
  true_board_ = TrueBoardOf(config_.cell.board, noise.board_print_scale);
  CellConfig printed = config_.cell;
  printed.board = true_board_;
  printed.dot_diameter_m *= 1 + noise.board_print_scale;
  mjcf_ = CellMjcf(printed, config_.camera, geometry);
  model_ =
      LoadModelFromXml(mjcf_, {{kMarkerTextureFile, MarkerTexturePng(config_.cell.board)},
                               {kCharucoTextureFile, CharucoTexturePng(config_.cell.charuco)}});
  for (const auto& [arm, urdf] : geometry.arms) {
    for (const UrdfJoint& joint : urdf.joints) {
      const int id = mj_name2id(model_.get(), mjOBJ_JOINT, MjcfJointName(arm, joint.name).c_str());
      if (id < 0) throw MujocoError("the model lacks joint " + MjcfJointName(arm, joint.name));
      qpos_address_[arm].push_back(model_->jnt_qposadr[id]);
    }
    tip_site_[arm] = mj_name2id(model_.get(), mjOBJ_SITE, (arm + "/tip").c_str());
  }
  camera_id_ = mj_name2id(model_.get(), mjOBJ_CAMERA,
                          config_.camera.stereo() ? kStereoLeftCameraName : kCameraName);
  if (config_.camera.stereo())
    right_camera_id_ = mj_name2id(model_.get(), mjOBJ_CAMERA, kStereoRightCameraName);
  ring_mocap_ = model_->body_mocapid[mj_name2id(model_.get(), mjOBJ_BODY, kRingBody)];
  charuco_mocap_ = model_->body_mocapid[mj_name2id(model_.get(), mjOBJ_BODY, kCharucoBody)];
  std::mt19937_64 camera_rng = MakeRandom(seed, RandomStream::kCameraUnit);
  camera_error_ = DrawCameraUnitError(noise, intrinsics(), camera_rng);
}

std::vector<std::string> TrueCell::arm_names() const {
  return {std::string(kPsm1), std::string(kPsm2), std::string(kEcm)};
}

const kinematics::ArmModel& TrueCell::nominal_arm(const std::string& arm) const {
  const auto found = nominal_.find(arm);
  if (found == nominal_.end()) throw std::invalid_argument("no arm '" + arm + "'");
  return found->second;
}

const TrueArm& TrueCell::true_arm(const std::string& arm) const {
  const auto found = true_.find(arm);
  if (found == true_.end()) throw std::invalid_argument("no arm '" + arm + "'");
  return found->second;
}

Eigen::Isometry3d TrueCell::true_X_WB(const std::string& arm) const {
  const auto found = X_WB_true_.find(arm);
  if (found == X_WB_true_.end()) throw std::invalid_argument("no arm '" + arm + "'");
  return found->second;
}

Eigen::Isometry3d TrueCell::TrueCameraPoseAt(const Eigen::VectorXd& q_ecm) const {
  const std::string ecm(kEcm);
  return true_X_WB(ecm) * kinematics::ForwardKinematics(true_arm(ecm).model, q_ecm) * true_X_KC();
}

CameraIntrinsics TrueCell::intrinsics() const {
  return MujocoCameraIntrinsics(*model_, camera_id_, config_.camera.width, config_.camera.height);
}

const std::vector<int>& TrueCell::qpos_address(const std::string& arm) const {
  const auto found = qpos_address_.find(arm);
  if (found == qpos_address_.end()) throw std::invalid_argument("no arm '" + arm + "'");
  return found->second;
}

int TrueCell::tip_site(const std::string& arm) const {
  const auto found = tip_site_.find(arm);
  if (found == tip_site_.end()) throw std::invalid_argument("no arm '" + arm + "'");
  return found->second;
}

}  // namespace rigidcal::sim
