#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "calib/frames.h"
#include "kinematics/inverse_kinematics.h"
#include "rig/reach.h"
#include "sim/rgbd_noise.h"
#include "sim/stereo_camera.h"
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

// The lever that turns the hysteresis knobs' tip millimetres into a revolute joint's lag: a PSM's
// tip sits about 0.1 m from its RCM over the board (the insertion's mid-range).
constexpr double kHysteresisLever_m = 0.1;

// Each joint's backlash lag for a knob in tip millimetres: revolute joints tip / lever (rad),
// prismatic joints tip (m).
Eigen::VectorXd JointLag(const kinematics::ArmModel& arm, double tip_mm) {
  Eigen::VectorXd lag(arm.dof());
  for (int i = 0; i < arm.dof(); ++i) {
    const bool revolute =
        arm.joints[static_cast<size_t>(i)].type == kinematics::JointType::kRevolute;
    lag[i] = revolute ? tip_mm * 1e-3 / kHysteresisLever_m : tip_mm * 1e-3;
  }
  return lag;
}

// The play (backlash) operator, joint by joint: the follower stays where it is while the driver
// moves within `lag` of it, and trails it by `lag` once the driver has moved farther, so that it
// ends behind the driver by up to `lag` against the direction of the driver's last motion. At
// lag 0 the follower is the driver, exactly.
Eigen::VectorXd Play(const Eigen::VectorXd& follower, const Eigen::VectorXd& driver,
                     const Eigen::VectorXd& lag) {
  Eigen::VectorXd out(driver.size());
  for (Eigen::Index i = 0; i < driver.size(); ++i) {
    out[i] = std::min(std::max(follower[i], driver[i] - lag[i]), driver[i] + lag[i]);
  }
  return out;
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

// --- the arm ------------------------------------------------------------------------------------

class Simulator::SimArm : public rig::Arm {
 public:
  SimArm(Simulator& simulator, std::string name) : sim_(simulator), name_(std::move(name)) {}
  const std::string& name() const override { return name_; }
  int dof() const override { return sim_.nominal_arm(name_).dof(); }

  rig::JointState measured_js() override {
    const kinematics::ArmModel& arm = sim_.nominal_arm(name_);
    Eigen::VectorXd q = sim_.state_.motor_joints(name_);  // the encoders sit on the motors
    const NoiseConfig& noise = sim_.config().noise;
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int i = 0; i < arm.dof(); ++i) {
      const bool revolute =
          arm.joints[static_cast<size_t>(i)].type == kinematics::JointType::kRevolute;
      const double sigma = revolute ? noise.joint_noise_rad : noise.joint_noise_m;
      const double draw =
          gauss(sim_.state_.joint_rng());  // drawn always: the stream does not depend on sigma
      q[i] += sigma * draw;
    }
    return {q, sim_.state_.time_s()};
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
    // The controller servos the motors (the encoders) onto the goal; the cable-driven joints
    // trail them by the servo's backlash, and the tip lands off by the servo's repeatability.
    const kinematics::ArmModel& nominal = sim_.nominal_arm(name_);
    if (const std::string why = kinematics::WhyOutOfLimits(nominal, goal); !why.empty()) {
      throw rig::UnreachableError(name_, "joint goal", 0.0, 0.0, why);
    }
    const NoiseConfig& noise = sim_.config().noise;
    std::normal_distribution<double> gauss(0.0, 1.0);
    Eigen::Vector3d draw;
    for (int i = 0; i < 3; ++i) draw[i] = gauss(sim_.state_.servo_rng());  // drawn always
    if (noise.hysteresis_reach_mm == 0 && noise.servo_repeatability_mm == 0) {
      sim_.SetTrueJoints(name_, goal);
      sim_.state_.AdvanceTime(kMoveDuration_s);
      return;
    }
    const Eigen::VectorXd backlash =
        kinematics::ClampToLimits(nominal, Play(sim_.state_.joints_without_servo_error(name_), goal,
                                                JointLag(nominal, noise.hysteresis_reach_mm)));
    Eigen::VectorXd servo_error = Eigen::VectorXd::Zero(nominal.dof());
    if (noise.servo_repeatability_mm > 0) {
      // The outer joints (yaw, pitch, insertion: what places a tip about an RCM) off by the draw,
      // in the hysteresis knobs' units: sigma / 0.1 m (rad) or sigma (m) each. In joint space,
      // not through the tip's Jacobian, which is singular where the tip nears the RCM (the ECM's
      // calibration pose has its tip 0.7 mm from it).
      servo_error.head<3>() =
          JointLag(nominal, noise.servo_repeatability_mm).head<3>().cwiseProduct(draw);
    }
    const Eigen::VectorXd q_true = kinematics::ClampToLimits(nominal, backlash + servo_error);
    sim_.state_.SetJoints(name_, q_true, goal, q_true - backlash);
    sim_.state_.AdvanceTime(kMoveDuration_s);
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
    sim_.true_ecm_joints_at_captures_.push_back(sim_.true_joints(std::string(kEcm)));
    if (sim_.config().camera.stereo()) return CaptureStereo();
    const NoiseConfig& noise = sim_.config().noise;
    const std::uint64_t depth_key = sim_.state_.depth_rng()(),
                        colour_key = sim_.state_.color_rng()();
    const int width = sim_.config().camera.width, height = sim_.config().camera.height;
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
    // The unit's systematic errors (camera_error.h), each skipped at zero: the true camera's
    // pixels, the matching window's fattening, the ripple and this capture's drift.
    const CameraUnitError& unit = sim_.cell().camera_error();
    const double drift_m = DrawDepthDrift(noise.depth_drift_mm * 1e-3, sim_.state_.drift_rng());
    RemapToTrueCamera(unit, frame);
    FattenDepthEdges(noise.depth_edge_window_px, frame);
    AddDepthErrors(unit, drift_m, frame);
    ApplyDepthNoise(noise, camera, frame, draws_, threads);
    ApplyColorNoise(noise, frame, draws_, threads);
    rig::RgbdFrame out;
    out.camera = camera;
    out.rgb = std::move(frame.rgb);
    out.depth_mm = DepthToMillimetres(frame.depth_m);
    out.depth_m = std::move(frame.depth_m);  // rounded by the quantisation knob alone
    out.timestamp_s = sim_.state_.time_s();
    sim_.state_.AdvanceTime(kCaptureDuration_s);
    return out;
  }

 private:
  // The stereo endoscope (stereo_camera.h): both eyes, each with its colour noise drawn from the
  // colour stream (the left's key, then the right's), no depth.
  rig::RgbdFrame CaptureStereo() {
    const std::uint64_t left_key = sim_.state_.color_rng()(), right_key = sim_.state_.color_rng()();
    StereoFrame pair = RenderStereoPair(sim_.renderer(), sim_.state_.data_for_rendering(),
                                        sim_.cell_, left_key, right_key);
    rig::RgbdFrame out;
    out.camera = sim_.intrinsics();
    out.rgb = std::move(pair.left_rgb);
    out.right_rgb = std::move(pair.right_rgb);
    out.timestamp_s = sim_.state_.time_s();
    sim_.state_.AdvanceTime(kCaptureDuration_s);
    return out;
  }

  Simulator& sim_;
  FrameDraws draws_;  ///< The last capture's, its buffers reused.
};

// --- the simulator ------------------------------------------------------------------------------

Simulator::Simulator(const SimulationConfig& config, std::uint64_t seed,
                     std::shared_ptr<EglContext> context)
    : cell_(config, seed), state_(cell_), context_(std::move(context)) {
  for (const std::string& arm : cell_.arm_names())
    arms_[arm] = std::make_unique<SimArm>(*this, arm);
  camera_ = std::make_unique<SimCamera>(*this);
}

Simulator::~Simulator() = default;

void Simulator::MoveByHand(const std::string& arm, const Eigen::VectorXd& q) {
  const double lag_mm = config().noise.hysteresis_touch_mm;
  if (lag_mm == 0) {
    state_.SetTrueJoints(arm, q);
    return;
  }
  // The hand drives the joints; the motors (and the encoders on them) are dragged behind.
  const kinematics::ArmModel& nominal = nominal_arm(arm);
  state_.SetJoints(arm, q, Play(state_.motor_joints(arm), q, JointLag(nominal, lag_mm)));
}

rig::Arm& Simulator::arm(std::string_view name) {
  const auto found = arms_.find(std::string(name));
  if (found == arms_.end()) {
    throw std::invalid_argument("the simulated rig has no arm '" + std::string(name) + "'");
  }
  return *found->second;
}

rig::Camera& Simulator::camera() { return *camera_; }

std::shared_ptr<EglContext> Simulator::gl_context() {
  if (!context_) context_ = EglContext::Create();
  return context_;
}

Renderer& Simulator::renderer() {
  if (!renderer_) {
    renderer_ = std::make_unique<Renderer>(cell_.model(), gl_context(), config().camera.width,
                                           config().camera.height);
    renderer_->SetDepthViewOffset(cell_.camera_error().X_CD);
  }
  return *renderer_;
}

RenderedFrame Simulator::RenderExact() {
  return renderer().Render(state_.data_for_rendering(), cell_.camera_id());
}

// --- the operator -------------------------------------------------------------------------------

SimulatedOperator::SimulatedOperator(Simulator& simulator)
    : simulator_(simulator), rng_(MakeRandom(simulator.seed(), RandomStream::kTouchPlacement)) {}

void SimulatedOperator::PlaceTip(rig::Arm& arm, const rig::TouchTarget& target) {
  const std::string name = arm.name();
  const NoiseConfig& noise = simulator_.config().noise;
  const Board& board = simulator_.cell().true_board();  // the dots as printed
  Eigen::Vector3d p_WTarget = target.is_above()
                                  ? board.AboveInBoard()
                                  : Eigen::Vector3d(board.DotsInBoard().col(target.dot - 1));
  // Where the touching tip is before this touch (the ECM's is its adapter's tip).
  Eigen::Isometry3d X_WFrom = simulator_.true_X_WTip(name);
  if (name == kEcm) X_WFrom = X_WFrom * simulator_.true_X_KA();
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double dx = gauss(rng_), dy = gauss(rng_);  // drawn always: the stream keeps its pace
  if (!target.is_above()) {
    const double sigma_m = noise.touch_placement_mm * 1e-3;
    // The person's bias: past the dot along the direction the tip moves in to reach it, in the
    // board's plane (the board stops the tip along its normal).
    Eigen::Vector3d approach_W = p_WTarget - X_WFrom.translation();
    approach_W.z() = 0;
    p_WTarget += Eigen::Vector3d(sigma_m * dx, sigma_m * dy, 0.0);
    if (noise.touch_bias_mm > 0 && approach_W.norm() > 1e-6) {
      p_WTarget += noise.touch_bias_mm * 1e-3 * approach_W.normalized();
    }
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
  simulator_.MoveByHand(name, result.q);
}

}  // namespace rigidcal::sim
