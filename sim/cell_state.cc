#include "sim/cell_state.h"

#include <stdexcept>

#include "calib/frames.h"
#include "rig/rig.h"
#include "sim/mjcf.h"
#include "sim/renderer.h"

namespace rigidcal::sim {

CellState::CellState(const TrueCell& cell)
    : cell_(cell),
      data_(MakeData(cell.model())),
      joint_rng_(MakeRandom(cell.seed(), RandomStream::kJointReading)),
      depth_rng_(MakeRandom(cell.seed(), RandomStream::kDepth)),
      color_rng_(MakeRandom(cell.seed(), RandomStream::kColor)),
      drift_rng_(MakeRandom(cell.seed(), RandomStream::kDepthDrift)),
      servo_rng_(MakeRandom(cell.seed(), RandomStream::kServoRepeatability)) {
  const ProcedureConfig& procedure = cell.config().procedure;
  for (const auto& [arm, q] : procedure.park_jp) SetTrueJoints(arm, q);
  if (procedure.ecm_calibration_jp.size() == 4) {
    SetTrueJoints(std::string(kEcm), procedure.ecm_calibration_jp);
  }
  Forward();
}

Eigen::VectorXd CellState::true_joints(const std::string& arm) const {
  const std::vector<int>& address = cell_.qpos_address(arm);
  Eigen::VectorXd q(static_cast<Eigen::Index>(address.size()));
  for (size_t i = 0; i < address.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = data_->qpos[address[i]];
  return q;
}

Eigen::VectorXd CellState::motor_joints(const std::string& arm) const {
  const auto found = motor_.find(arm);
  return found != motor_.end() ? found->second : true_joints(arm);
}

void CellState::SetTrueJoints(const std::string& arm, const Eigen::VectorXd& q) {
  SetJoints(arm, q, q);
}

Eigen::VectorXd CellState::joints_without_servo_error(const std::string& arm) const {
  const auto found = servo_error_.find(arm);
  return found != servo_error_.end() ? Eigen::VectorXd(true_joints(arm) - found->second)
                                     : true_joints(arm);
}

void CellState::SetJoints(const std::string& arm, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& q_motor, const Eigen::VectorXd& servo_error) {
  const kinematics::ArmModel& model = cell_.nominal_arm(arm);
  if (q.size() != model.dof()) {
    throw std::invalid_argument("SetTrueJoints(" + arm + "): wrong number of joints");
  }
  if (q_motor.size() != model.dof()) {
    throw std::invalid_argument("SetJoints(" + arm + "): wrong number of motor joints");
  }
  if (const std::string why = kinematics::WhyOutOfLimits(model, q); !why.empty()) {
    throw rig::UnreachableError(arm, "joint goal", 0.0, 0.0, why);
  }
  const std::vector<int>& address = cell_.qpos_address(arm);
  for (size_t i = 0; i < address.size(); ++i)
    data_->qpos[address[i]] = q[static_cast<Eigen::Index>(i)];
  if (q_motor == q) {
    motor_.erase(arm);
  } else {
    motor_[arm] = q_motor;
  }
  if (servo_error.size() == 0) {
    servo_error_.erase(arm);
  } else {
    if (servo_error.size() != model.dof()) {
      throw std::invalid_argument("SetJoints(" + arm + "): wrong number of servo errors");
    }
    servo_error_[arm] = servo_error;
  }
  Forward();
}

Eigen::Isometry3d CellState::true_X_WTip(const std::string& arm) const {
  const int site = cell_.tip_site(arm);
  return PoseFromMujocoFrame(data_->site_xpos + 3 * site, data_->site_xmat + 9 * site);
}

Eigen::Isometry3d CellState::true_X_WC() const {
  return CameraPoseInWorld(cell_.model(), *data_, cell_.camera_id());
}

void CellState::PlaceRing(int location) {
  const CellConfig& config = cell_.config().cell;
  const auto& locations = config.ring_locations;
  if (location < 0 || location > static_cast<int>(locations.size())) {
    throw std::invalid_argument("PlaceRing: location " + std::to_string(location) + " is not 0..." +
                                std::to_string(locations.size()));
  }
  mjtNum* pos = data_->mocap_pos + 3 * cell_.ring_mocap();
  if (location == 0) {
    pos[0] = 0, pos[1] = 0, pos[2] = -0.5;
  } else {
    const Eigen::Vector2d& xy = locations[static_cast<size_t>(location - 1)];
    pos[0] = xy.x(), pos[1] = xy.y(), pos[2] = config.ring_tube_diameter_m / 2;
  }
  Forward();
}

void CellState::PlaceCharucoTarget(bool visible) {
  const CellConfig& config = cell_.config().cell;
  mjtNum* pos = data_->mocap_pos + 3 * cell_.charuco_mocap();
  mjtNum* quat = data_->mocap_quat + 4 * cell_.charuco_mocap();
  Eigen::Isometry3d X_WBody = Eigen::Isometry3d::Identity();
  X_WBody.translation() = Eigen::Vector3d(0, 0, -0.6);
  if (visible) X_WBody = CharucoBodyPose(config.charuco, config.X_WT);
  const Eigen::Quaterniond q(X_WBody.linear());
  for (int i = 0; i < 3; ++i) pos[i] = X_WBody.translation()[i];
  quat[0] = q.w(), quat[1] = q.x(), quat[2] = q.y(), quat[3] = q.z();  // MuJoCo: w first
  Forward();
}

void CellState::SeedReadingNoise(std::uint32_t run) {
  joint_rng_ = MakeRandom(cell_.seed(), RandomStream::kJointReading, run);
  depth_rng_ = MakeRandom(cell_.seed(), RandomStream::kDepth, run);
  color_rng_ = MakeRandom(cell_.seed(), RandomStream::kColor, run);
  drift_rng_ = MakeRandom(cell_.seed(), RandomStream::kDepthDrift, run);
  servo_rng_ = MakeRandom(cell_.seed(), RandomStream::kServoRepeatability, run);
}

void CellState::Forward() {
  mj_forward(&cell_.model(), data_.get());
  ThrowOnDataWarnings(*data_);
}

}  // namespace rigidcal::sim
