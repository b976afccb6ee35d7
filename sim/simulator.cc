#include "sim/simulator.h"

#include <cmath>
#include <future>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "calib/frames.h"
#include "kinematics/inverse_kinematics.h"
#include "rig/reach.h"
#include "sim/mjcf.h"
#include "sim/rgbd_noise.h"
#include "sim/urdf_arm.h"

namespace rigidcal::sim {
namespace {

constexpr double kMoveDuration_s = 1.0;     // a move and its settling, in simulated time
constexpr double kCaptureDuration_s = 0.1;  // a capture

std::string Millimetres(const Eigen::Vector3d& p) {
  std::ostringstream text;
  text.precision(4);
  text << "(" << p.x() * 1e3 << ", " << p.y() * 1e3 << ", " << p.z() * 1e3 << ") mm";
  return text.str();
}

kinematics::IkTask TaskOf(rig::GoalConstraint constraint) {
  switch (constraint) {
    case rig::GoalConstraint::kPose:
      return kinematics::IkTask::kPose;
    case rig::GoalConstraint::kPositionAndApproach:
      return kinematics::IkTask::kPositionAndApproach;
    case rig::GoalConstraint::kPosition:
      return kinematics::IkTask::kPosition;
  }
  return kinematics::IkTask::kPose;
}

}  // namespace

std::mt19937_64 MakeRandom(std::uint64_t seed, RandomStream stream, std::uint32_t index) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(stream), index};
  return std::mt19937_64(sequence);
}

// --- the arm ------------------------------------------------------------------------------------

class Simulator::SimArm : public rig::Arm {
 public:
  SimArm(Simulator& simulator, std::string name) : sim_(simulator), name_(std::move(name)) {}
  const std::string& name() const override { return name_; }
  int dof() const override { return sim_.nominal_arm(name_).dof(); }

  rig::JointState measured_js() override {
    const kinematics::ArmModel& arm = sim_.nominal_arm(name_);
    Eigen::VectorXd q = sim_.true_joints(name_);
    const NoiseConfig& noise = sim_.config_.noise;
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int i = 0; i < arm.dof(); ++i) {
      const bool revolute =
          arm.joints[static_cast<size_t>(i)].type == kinematics::JointType::kRevolute;
      const double sigma = revolute ? noise.joint_noise_rad : noise.joint_noise_m;
      const double draw =
          gauss(sim_.joint_rng_);  // drawn always: the stream does not depend on sigma
      q[i] += sigma * draw;
    }
    return {q, sim_.time_s_};
  }

  rig::CartesianState measured_cp() override {
    const rig::JointState js = measured_js();
    return {kinematics::ForwardKinematics(sim_.nominal_arm(name_), js.position), js.timestamp_s};
  }

  void move_jp(const Eigen::VectorXd& goal) override {
    if (goal.size() != dof()) {
      throw std::invalid_argument("move_jp(" + name_ + "): goal has " +
                                  std::to_string(goal.size()) + " joints, the arm " +
                                  std::to_string(dof()));
    }
    sim_.SetTrueJoints(name_, goal);  // the controller servos the encoders onto the goal
    sim_.time_s_ += kMoveDuration_s;
  }

  void move_cp(const rig::CartesianGoal& goal) override {
    const kinematics::ArmModel& arm = sim_.nominal_arm(name_);
    kinematics::IkOptions options;
    options.task = TaskOf(goal.constraint);
    const kinematics::IkResult result =
        kinematics::SolveIk(arm, goal.X_BTip, measured_js().position, options);
    if (!result.converged) {
      throw rig::UnreachableError(
          name_, "Cartesian goal at " + Millimetres(goal.X_BTip.translation()),
          result.position_residual_m, result.orientation_residual_rad, result.why);
    }
    move_jp(result.q);
  }

 private:
  Simulator& sim_;
  std::string name_;
};

// --- the camera ---------------------------------------------------------------------------------

class Simulator::SimCamera : public rig::Camera {
 public:
  explicit SimCamera(Simulator& simulator) : sim_(simulator) {}
  CameraIntrinsics intrinsics() const override { return sim_.intrinsics(); }
  rig::RgbdFrame capture() override {
    // One key per capture from each stream (rgbd_noise.h): the noise of capture n of a run is the
    // same whatever the threads that draw it. The draws depend on the keys alone, so a second
    // thread makes them while this one renders (llvmpipe leaves a core idle for part of a frame).
    const NoiseConfig& noise = sim_.config_.noise;
    const std::uint64_t depth_key = sim_.depth_rng_(), colour_key = sim_.color_rng_();
    const int width = sim_.config_.camera.width, height = sim_.config_.camera.height;
    std::future<void> drawn = std::async(std::launch::async, [&] {
      DrawFrameNoise(noise, width, height, depth_key, colour_key, draws_);
    });
    RenderedFrame frame;
    try {
      frame = sim_.RenderExact();
    } catch (...) {
      drawn.wait();
      throw;
    }
    drawn.get();
    const CameraIntrinsics camera = sim_.intrinsics();
    const int threads = PixelPassThreads();
    ApplyDepthNoise(noise, camera, frame, draws_, threads);
    ApplyColorNoise(noise, frame, draws_, threads);
    rig::RgbdFrame out;
    out.camera = camera;
    out.rgb = std::move(frame.rgb);
    out.depth_mm = DepthToMillimetres(frame.depth_m);
    out.depth_m = std::move(frame.depth_m);  // rounded by the quantisation knob alone
    out.timestamp_s = sim_.time_s_;
    sim_.time_s_ += kCaptureDuration_s;
    return out;
  }

 private:
  Simulator& sim_;
  FrameDraws draws_;  ///< The last capture's, its buffers reused.
};

// --- the simulator ------------------------------------------------------------------------------

Simulator::Simulator(const SimulationConfig& config, std::uint64_t seed,
                     std::shared_ptr<EglContext> context)
    : config_(config),
      seed_(seed),
      context_(std::move(context)),
      joint_rng_(MakeRandom(seed, RandomStream::kJointReading)),
      depth_rng_(MakeRandom(seed, RandomStream::kDepth)),
      color_rng_(MakeRandom(seed, RandomStream::kColor)) {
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

  mjcf_ = CellMjcf(config_.cell, config_.camera, geometry);
  model_ = LoadModelFromXml(mjcf_, {{kMarkerTextureFile, MarkerTexturePng(config_.cell.board)},
                                    {kCharucoTextureFile, CharucoTexturePng(config_.cell.charuco)}});
  data_ = MakeData(*model_);
  for (const auto& [arm, urdf] : geometry.arms) {
    for (const UrdfJoint& joint : urdf.joints) {
      const int id = mj_name2id(model_.get(), mjOBJ_JOINT, MjcfJointName(arm, joint.name).c_str());
      if (id < 0) throw MujocoError("the model lacks joint " + MjcfJointName(arm, joint.name));
      qpos_address_[arm].push_back(model_->jnt_qposadr[id]);
    }
    tip_site_[arm] = mj_name2id(model_.get(), mjOBJ_SITE, (arm + "/tip").c_str());
    arms_[arm] = std::make_unique<SimArm>(*this, arm);
  }
  camera_id_ = mj_name2id(model_.get(), mjOBJ_CAMERA, kCameraName);
  const int ring_body = mj_name2id(model_.get(), mjOBJ_BODY, kRingBody);
  ring_mocap_ = model_->body_mocapid[ring_body];
  charuco_mocap_ = model_->body_mocapid[mj_name2id(model_.get(), mjOBJ_BODY, kCharucoBody)];
  camera_ = std::make_unique<SimCamera>(*this);
  // Start with the PSMs parked and the ECM at the calibration pose, when the plan says so.
  for (const auto& [arm, q] : config_.procedure.park_jp) SetTrueJoints(arm, q);
  if (config_.procedure.ecm_calibration_jp.size() == 4) {
    SetTrueJoints(std::string(kEcm), config_.procedure.ecm_calibration_jp);
  }
  Forward();
}

Simulator::~Simulator() = default;

std::vector<std::string> Simulator::arm_names() const {
  return {std::string(kPsm1), std::string(kPsm2), std::string(kEcm)};
}

rig::Arm& Simulator::arm(std::string_view name) {
  const auto found = arms_.find(std::string(name));
  if (found == arms_.end()) {
    throw std::invalid_argument("the simulated rig has no arm '" + std::string(name) + "'");
  }
  return *found->second;
}

rig::Camera& Simulator::camera() { return *camera_; }

const kinematics::ArmModel& Simulator::nominal_arm(const std::string& arm) const {
  const auto found = nominal_.find(arm);
  if (found == nominal_.end()) throw std::invalid_argument("no arm '" + arm + "'");
  return found->second;
}

const TrueArm& Simulator::true_arm(const std::string& arm) const {
  const auto found = true_.find(arm);
  if (found == true_.end()) throw std::invalid_argument("no arm '" + arm + "'");
  return found->second;
}

Eigen::Isometry3d Simulator::true_X_WB(const std::string& arm) const {
  const auto found = X_WB_true_.find(arm);
  if (found == X_WB_true_.end()) throw std::invalid_argument("no arm '" + arm + "'");
  return found->second;
}

Eigen::VectorXd Simulator::true_joints(const std::string& arm) const {
  const std::vector<int>& address = qpos_address_.at(arm);
  Eigen::VectorXd q(static_cast<Eigen::Index>(address.size()));
  for (size_t i = 0; i < address.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = data_->qpos[address[i]];
  return q;
}

void Simulator::SetTrueJoints(const std::string& arm, const Eigen::VectorXd& q) {
  const kinematics::ArmModel& model = nominal_arm(arm);
  if (q.size() != model.dof()) {
    throw std::invalid_argument("SetTrueJoints(" + arm + "): wrong number of joints");
  }
  if (const std::string why = kinematics::WhyOutOfLimits(model, q); !why.empty()) {
    throw rig::UnreachableError(arm, "joint goal", 0.0, 0.0, why);
  }
  const std::vector<int>& address = qpos_address_.at(arm);
  for (size_t i = 0; i < address.size(); ++i)
    data_->qpos[address[i]] = q[static_cast<Eigen::Index>(i)];
  Forward();
}

Eigen::Isometry3d Simulator::true_X_WTip(const std::string& arm) const {
  const int site = tip_site_.at(arm);
  return PoseFromMujocoFrame(data_->site_xpos + 3 * site, data_->site_xmat + 9 * site);
}

Eigen::Isometry3d Simulator::true_X_WC() const {
  return CameraPoseInWorld(*model_, *data_, camera_id_);
}

Eigen::Isometry3d Simulator::TrueCameraPoseAt(const Eigen::VectorXd& q_ecm) const {
  const std::string ecm(kEcm);
  return true_X_WB(ecm) * kinematics::ForwardKinematics(true_arm(ecm).model, q_ecm) * true_X_KC();
}

void Simulator::SeedReadingNoise(std::uint32_t run) {
  joint_rng_ = MakeRandom(seed_, RandomStream::kJointReading, run);
  depth_rng_ = MakeRandom(seed_, RandomStream::kDepth, run);
  color_rng_ = MakeRandom(seed_, RandomStream::kColor, run);
}

void Simulator::PlaceRing(int location) {
  const auto& locations = config_.cell.ring_locations;
  if (location < 0 || location > static_cast<int>(locations.size())) {
    throw std::invalid_argument("PlaceRing: location " + std::to_string(location) + " is not 0..." +
                                std::to_string(locations.size()));
  }
  mjtNum* pos = data_->mocap_pos + 3 * ring_mocap_;
  if (location == 0) {
    pos[0] = 0, pos[1] = 0, pos[2] = -0.5;
  } else {
    const Eigen::Vector2d& xy = locations[static_cast<size_t>(location - 1)];
    pos[0] = xy.x(), pos[1] = xy.y(), pos[2] = config_.cell.ring_tube_diameter_m / 2;
  }
  Forward();
}

void Simulator::PlaceCharucoTarget(bool visible) {
  mjtNum* pos = data_->mocap_pos + 3 * charuco_mocap_;
  mjtNum* quat = data_->mocap_quat + 4 * charuco_mocap_;
  Eigen::Isometry3d X_WBody = Eigen::Isometry3d::Identity();
  X_WBody.translation() = Eigen::Vector3d(0, 0, -0.6);
  if (visible) X_WBody = CharucoBodyPose(config_.cell.charuco, config_.cell.X_WT);
  const Eigen::Quaterniond q(X_WBody.linear());
  for (int i = 0; i < 3; ++i) pos[i] = X_WBody.translation()[i];
  quat[0] = q.w(), quat[1] = q.x(), quat[2] = q.y(), quat[3] = q.z();  // MuJoCo: w first
  Forward();
}

void Simulator::Forward() {
  mj_forward(model_.get(), data_.get());
  ThrowOnDataWarnings(*data_);
}

std::shared_ptr<EglContext> Simulator::gl_context() {
  if (!context_) context_ = EglContext::Create();
  return context_;
}

Renderer& Simulator::renderer() {
  if (!renderer_) {
    renderer_ = std::make_unique<Renderer>(*model_, gl_context(), config_.camera.width,
                                           config_.camera.height);
  }
  return *renderer_;
}

RenderedFrame Simulator::RenderExact() { return renderer().Render(*data_, camera_id_); }

CameraIntrinsics Simulator::intrinsics() const {
  return MujocoCameraIntrinsics(*model_, camera_id_, config_.camera.width, config_.camera.height);
}

// --- the operator -------------------------------------------------------------------------------

SimulatedOperator::SimulatedOperator(Simulator& simulator)
    : simulator_(simulator), rng_(MakeRandom(simulator.seed(), RandomStream::kTouchPlacement)) {}

void SimulatedOperator::PlaceTip(rig::Arm& arm, const rig::TouchTarget& target) {
  const std::string name = arm.name();
  const Board& board = simulator_.config().cell.board;
  Eigen::Vector3d p_WTarget = target.is_above()
                                  ? board.AboveInBoard()
                                  : Eigen::Vector3d(board.DotsInBoard().col(target.dot - 1));
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double dx = gauss(rng_), dy = gauss(rng_);  // drawn always: the stream keeps its pace
  if (!target.is_above()) {
    const double sigma_m = simulator_.config().noise.touch_placement_mm * 1e-3;
    p_WTarget += Eigen::Vector3d(sigma_m * dx, sigma_m * dy, 0.0);
  }
  const Eigen::Isometry3d X_WB = simulator_.true_X_WB(name);
  kinematics::ArmModel true_model = simulator_.true_arm(name).model;
  kinematics::IkOptions options;
  if (name == kEcm) {
    // The ECM touches with its adapter's tip A.
    true_model.X_LastTip = true_model.X_LastTip * simulator_.true_X_KA();
    options.task = kinematics::IkTask::kPosition;
  } else {
    options.task = kinematics::IkTask::kPositionAndApproach;
  }
  Eigen::VectorXd seed = simulator_.true_joints(name);
  // From a retracted arm, start inserted half-way, so the solver does not begin at the RCM.
  if (seed[2] < 0.05) seed[2] = 0.1;
  const kinematics::IkResult result =
      kinematics::SolveIk(true_model, rig::ReachPoseInBase(X_WB, p_WTarget), seed, options);
  if (!result.converged) {
    throw rig::UnreachableError(name, target.label() + " at " + Millimetres(p_WTarget) + " in W",
                                result.position_residual_m, result.orientation_residual_rad,
                                result.why);
  }
  simulator_.SetTrueJoints(name, result.q);
}

}  // namespace rigidcal::sim
