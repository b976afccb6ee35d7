#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "calib/test/testing.h"
#include "kinematics/inverse_kinematics.h"
#include "rig/touching.h"
#include "sim/mjcf.h"
#include "sim/test/mujoco_fixture.h"

namespace rigidcal::sim {
namespace {

using rigidcal::testing::CompareTransforms;

SimulationConfig ExactConfig() {
  SimulationConfig config = DefaultSimulationConfig();
  config.noise = NoiseConfig::Zero();
  return config;
}

// The board's marker as OpenCV's ArUco detector finds it in a rendered image (directly, not through
// vision/, so the simulator is checked against the detector itself): each marker's id and its
// sub-pixel corners, and the grey image it searched.
struct DetectedMarkers {
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::Mat gray;
};

DetectedMarkers DetectWithOpenCv(std::vector<uint8_t>& rgb8, const CameraIntrinsics& camera) {
  cv::Mat rgb(camera.height, camera.width, CV_8UC3, rgb8.data());
  DetectedMarkers found;
  cv::cvtColor(rgb, found.gray, cv::COLOR_RGB2GRAY);
  cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  cv::aruco::detectMarkers(found.gray, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50),
                           found.corners, found.ids, parameters);
  return found;
}

// One exact rendering of the calibration pose, shared by the image tests (rendering is the slow
// part).
class CalibrationView : public testing::MujocoTest {
 protected:
  static void SetUpTestSuite() {
    simulator_ = std::make_unique<Simulator>(ExactConfig(), 7, Context());
    frame_ = std::make_unique<RenderedFrame>(simulator_->RenderExact());
  }
  static void TearDownTestSuite() {
    frame_.reset();
    simulator_.reset();
  }
  static std::unique_ptr<Simulator> simulator_;
  static std::unique_ptr<RenderedFrame> frame_;
};
std::unique_ptr<Simulator> CalibrationView::simulator_;
std::unique_ptr<RenderedFrame> CalibrationView::frame_;

TEST_F(CalibrationView, BoardDepthMatchesTheAnalyticDepthFromTheTrueCameraPose) {
  const CameraIntrinsics camera = simulator_->intrinsics();
  const Eigen::Isometry3d X_WC = simulator_->true_X_WC();
  const CellConfig& cell = simulator_->config().cell;
  const Eigen::Matrix3Xd p_WD = cell.board.DotsInBoard();
  double worst_m = 0;
  int board_pixels = 0, marker_pixels = 0;
  for (int v = 0; v < camera.height; v += 2) {
    for (int u = 0; u < camera.width; u += 2) {
      const Eigen::Vector3d ray_W =
          X_WC.linear() * BackProjectPixel(camera, Eigen::Vector2d(u, v), 1.0);
      // Where the ray meets W's plane z = 0: the board's top and the marker's, flush (sim/mjcf.h).
      const double t0 = -X_WC.translation().z() / ray_W.z();
      const Eigen::Vector3d p_W = X_WC.translation() + t0 * ray_W;
      const double half = cell.board_size_m / 2 - 0.002;  // 2 mm in from the edges
      if (std::abs(p_W.x()) > half || std::abs(p_W.y()) > half) continue;
      const double marker_half = cell.board.marker_size_m / 2;
      const bool on_marker = std::abs(p_W.x()) < marker_half && std::abs(p_W.y()) < marker_half;
      bool near_dot = false;  // the dots are printed on top, kPrintThickness_m above
      for (int i = 0; i < p_WD.cols(); ++i) {
        const double r = (p_W.head<2>() - p_WD.col(i).head<2>()).norm();
        near_dot = near_dot || r < cell.dot_diameter_m / 2 + 5e-4;
      }
      if (near_dot) continue;
      // BackProjectPixel at depth 1 gives a ray with C-z = 1, so t0 is the depth along C's z.
      const double rendered = frame_->depth_m[static_cast<size_t>(v) * camera.width + u];
      ASSERT_GT(rendered, 0) << "board pixel (" << u << ", " << v << ") has no depth: occluded?";
      worst_m = std::max(worst_m, std::abs(rendered - t0));
      ++(on_marker ? marker_pixels : board_pixels);
    }
  }
  EXPECT_GT(board_pixels, 20000) << "the whole board is in view";
  EXPECT_GT(marker_pixels, 500);
  // The depth pass is single-sampled (sim/renderer.h), so every pixel's depth is the plane's at
  // the pixel centre's ray, to the 24-bit depth buffer's step, z^2 / near * 2^-24 = 1 um at 0.4 m:
  // 1.2 um measured, bound 5 um (4 steps). The multisampled depth read before was one sample's,
  // (-1/8, -3/8) px off the centre: 12 um worst then.
  EXPECT_LT(worst_m, 5e-6);
  RecordProperty("worst_depth_error_um", std::to_string(worst_m * 1e6));
}

TEST_F(CalibrationView, MarkerCornersAndDotsProjectWhereOpenCvDetectsThem) {
  const CameraIntrinsics camera = simulator_->intrinsics();
  const Eigen::Isometry3d X_CW = simulator_->true_X_WC().inverse();
  const auto [ids, corners, gray] = DetectWithOpenCv(frame_->rgb, camera);
  ASSERT_EQ(ids.size(), 1u)
      << "the marker is seen, once, and decodes (so the texture is not mirrored)";
  EXPECT_EQ(ids[0], 0);
  // OpenCV's corner order: top-left, top-right, bottom-right, bottom-left of the marker image, i.e.
  // (-s/2, s/2), (s/2, s/2), (s/2, -s/2), (-s/2, -s/2) in M, whose axes are W's.
  const double s = simulator_->config().cell.board.marker_size_m / 2;
  const Eigen::Vector3d p_WCorner[4] = {{-s, s, 0}, {s, s, 0}, {s, -s, 0}, {-s, -s, 0}};
  double worst_px = 0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d projected = ProjectToPixel(camera, X_CW * p_WCorner[k]);
    const Eigen::Vector2d detected(corners[0][static_cast<size_t>(k)].x,
                                   corners[0][static_cast<size_t>(k)].y);
    worst_px = std::max(worst_px, (projected - detected).norm());
    EXPECT_LT((projected - detected).norm(), 0.5)
        << "corner " << k << ": projected " << projected.transpose() << ", detected "
        << detected.transpose();
  }
  RecordProperty("worst_corner_error_px", std::to_string(worst_px));
  // The dots: dark blobs' centroids. A 5 mm disc seen at 0.37 m under a few degrees of tilt
  // projects to an ellipse whose centroid is within 0.01 px of the projected centre.
  cv::Mat dark = gray < 100;
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(dark, labels, stats, centroids);
  const Eigen::Matrix3Xd p_WD = simulator_->config().cell.board.DotsInBoard();
  double worst_dot_px = 0;
  for (int i = 0; i < p_WD.cols(); ++i) {
    const Eigen::Vector2d projected = ProjectToPixel(camera, X_CW * Eigen::Vector3d(p_WD.col(i)));
    double nearest = 1e9;
    for (int c = 1; c < count; ++c) {
      if (stats.at<int>(c, cv::CC_STAT_AREA) > 400) continue;  // the marker, the arms
      nearest = std::min(
          nearest,
          (Eigen::Vector2d(centroids.at<double>(c, 0), centroids.at<double>(c, 1)) - projected)
              .norm());
    }
    EXPECT_LT(nearest, 0.5) << "dot " << i + 1;
    worst_dot_px = std::max(worst_dot_px, nearest);
  }
  RecordProperty("worst_dot_error_px", std::to_string(worst_dot_px));
}

class SimulatorTest : public testing::MujocoTest {};

TEST_F(SimulatorTest, MujocoAndNominalKinematicsAgreeWithoutPerturbation) {
  Simulator simulator(ExactConfig(), 3);
  std::mt19937 rng(9);
  for (const std::string arm : {"PSM1", "PSM2", "ECM"}) {
    const kinematics::ArmModel& nominal = simulator.nominal_arm(arm);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q(nominal.dof());
      for (int i = 0; i < nominal.dof(); ++i) {
        const auto& joint = nominal.joints[static_cast<size_t>(i)];
        q[i] = std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng);
      }
      simulator.SetTrueJoints(arm, q);
      // 17-digit MJCF and MuJoCo's double arithmetic: round-off, far below the 1e-9.
      EXPECT_TRUE(CompareTransforms(simulator.true_X_WB(arm).inverse() * simulator.true_X_WTip(arm),
                                    kinematics::ForwardKinematics(nominal, q), 1e-9, 1e-9))
          << arm;
      EXPECT_TRUE(CompareTransforms(simulator.arm(arm).measured_cp().X_BTip,
                                    kinematics::ForwardKinematics(nominal, q), 1e-12, 1e-12))
          << "exact readings report the nominal kinematics";
      if (arm == "ECM") {
        EXPECT_TRUE(
            CompareTransforms(simulator.true_X_WC(), simulator.TrueCameraPoseAt(q), 1e-9, 1e-9));
      }
    }
  }
}

TEST_F(SimulatorTest, ThePerturbedArmReportsNominalKinematicsWhileMujocoFollowsTheTruth) {
  Simulator simulator(DefaultSimulationConfig(), 3);
  Eigen::VectorXd q(6);
  q << 0.1, 0.2, 0.15, 0.3, -0.2, 0.1;
  simulator.SetTrueJoints("PSM1", q);
  const TrueArm& truth = simulator.true_arm("PSM1");
  EXPECT_TRUE(
      CompareTransforms(simulator.true_X_WB("PSM1").inverse() * simulator.true_X_WTip("PSM1"),
                        kinematics::ForwardKinematics(truth.model, q), 1e-9, 1e-9));
  const double error_m = (kinematics::ForwardKinematics(truth.model, q).translation() -
                          simulator.arm("PSM1").measured_cp().X_BTip.translation())
                             .norm();
  EXPECT_GT(error_m, 1e-5) << "the true arm differs from the nominal";
  EXPECT_LT(error_m, 1e-2);
}

TEST_F(SimulatorTest, UnreachableTargetsAreRefusedWithArmTargetAndResidual) {
  Simulator simulator(ExactConfig(), 3);
  rig::CartesianGoal goal;
  goal.X_BTip.translation() = Eigen::Vector3d(0, 0, -0.6);  // beyond the 0.2335 m insertion
  goal.constraint = rig::GoalConstraint::kPosition;
  try {
    simulator.arm("PSM2").move_cp(goal);
    FAIL() << "an unreachable goal was accepted";
  } catch (const rig::UnreachableError& e) {
    EXPECT_EQ(e.arm(), "PSM2");
    EXPECT_GT(e.position_residual_m(), 0.3);
    EXPECT_NE(std::string(e.what()).find("-600"), std::string::npos) << e.what();
  }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  q[1] = 2.0;  // pitch limit 1.134
  EXPECT_THROW(simulator.arm("ECM").move_jp(q), rig::UnreachableError);
  EXPECT_THROW(simulator.arm("PSM3"), std::invalid_argument);
  // A cell whose PSM1 stands 1 m away cannot touch: the operator says which arm and which dot.
  SimulationConfig far = ExactConfig();
  far.cell.arms["PSM1"].p_WB = Eigen::Vector3d(0, -1.0, 0.1);
  Simulator far_simulator(far, 3);
  SimulatedOperator touch_operator(far_simulator);
  try {
    touch_operator.PlaceTip(far_simulator.arm("PSM1"), rig::TouchTarget{1});
    FAIL();
  } catch (const rig::UnreachableError& e) {
    EXPECT_NE(std::string(e.what()).find("PSM1 cannot reach dot 1"), std::string::npos) << e.what();
  }
}

TEST_F(SimulatorTest, TheOperatorPutsTheTrueTipOnTheTrueDot) {
  Simulator simulator(DefaultSimulationConfig(), 5);
  SimulatedOperator touch_operator(simulator);
  const Board& board = simulator.config().cell.board;
  for (const std::string arm : {"PSM1", "PSM2", "ECM"}) {
    for (int dot = 1; dot <= board.dot_count(); ++dot) {
      touch_operator.PlaceTip(simulator.arm(arm), rig::TouchTarget{dot});
      Eigen::Vector3d p_WTip = simulator.true_X_WTip(arm).translation();
      if (arm == "ECM") p_WTip = simulator.true_X_WTip(arm) * simulator.true_X_KA().translation();
      // Off by the placement error only: 0.25 mm per in-plane axis, so 2 mm is 5.6 sigma (radial).
      EXPECT_LT((p_WTip - Eigen::Vector3d(board.DotsInBoard().col(dot - 1))).norm(), 2e-3)
          << arm << " dot " << dot;
      EXPECT_NEAR(p_WTip.z(), 0.0, 1e-9) << "on the board";
    }
  }
}

// --- the arm-side error sources (sim/simulator.h) ---------------------------------------------

// A config with every knob at zero but the one named.
SimulationConfig OnlyKnob(const char* knob, double value) {
  SimulationConfig config = ExactConfig();
  config.noise.*FindNoiseKnob(knob)->member = value;
  return config;
}

Eigen::VectorXd PsmJoints(double yaw, double pitch, double insertion) {
  Eigen::VectorXd q(6);
  q << yaw, pitch, insertion, 0.3, -0.2, 0.1;
  return q;
}

TEST_F(SimulatorTest, AServoedMoveLeavesEachJointShortOfItsGoalAgainstTheMotion) {
  // 0.5 mm at the 0.1 m lever: revolute joints lag 5 mrad, the insertion 0.5 mm.
  Simulator simulator(OnlyKnob("hysteresis_reach_mm", 0.5), 3);
  rig::Arm& psm = simulator.arm("PSM1");
  const Eigen::VectorXd q_low = PsmJoints(0.0, 0.1, 0.12), q_high = PsmJoints(0.1, 0.2, 0.15);
  Eigen::VectorXd lag(6);
  lag << 5e-3, 5e-3, 0.5e-3, 5e-3, 5e-3, 5e-3;
  psm.move_jp(q_low);
  psm.move_jp(q_high);  // every joint moves up (the wrist joints by 0, so they keep their place)
  Eigen::VectorXd up = q_high;
  up.head(3) -= lag.head(3);
  // The play operator's arithmetic: min(max(q, goal - lag), goal + lag), exact to round-off.
  // (The wrist joints' goals do not change, so they keep whatever side the first move left.)
  EXPECT_EQ(simulator.true_joints("PSM1").head(3), up.head(3))
      << simulator.true_joints("PSM1").transpose();
  EXPECT_EQ(psm.measured_js().position, q_high) << "the encoders sit on the goal";
  const Eigen::Vector3d p_W_from_below = simulator.true_X_WTip("PSM1").translation();
  // The same goal from above: the joints stop on the other side of it.
  psm.move_jp(PsmJoints(0.2, 0.3, 0.2));
  psm.move_jp(q_high);
  Eigen::VectorXd down = q_high;
  down.head(3) += lag.head(3);
  EXPECT_EQ(simulator.true_joints("PSM1").head(3), down.head(3));
  EXPECT_EQ(psm.measured_js().position, q_high);
  // The tip differs between the two approaches by about 2 lag at the tip's ~0.13 m from the RCM
  // in yaw and pitch and 1 mm in insertion: between 1 and 3 mm.
  const double apart_m = (simulator.true_X_WTip("PSM1").translation() - p_W_from_below).norm();
  EXPECT_GT(apart_m, 1e-3);
  EXPECT_LT(apart_m, 3e-3);
  // A move within the band does not move the joint.
  const Eigen::VectorXd before = simulator.true_joints("PSM1");
  Eigen::VectorXd nudge = q_high;
  nudge[0] += 0.5 * lag[0];
  psm.move_jp(nudge);
  EXPECT_EQ(simulator.true_joints("PSM1"), before);
}

TEST_F(SimulatorTest, AClutchedMoveDragsTheEncodersBehindTheHand) {
  Simulator simulator(OnlyKnob("hysteresis_touch_mm", 0.3), 3);
  const Eigen::VectorXd q_low = PsmJoints(0.0, 0.1, 0.12), q_high = PsmJoints(0.1, 0.2, 0.15);
  Eigen::VectorXd lag(6);
  lag << 3e-3, 3e-3, 0.3e-3, 3e-3, 3e-3, 3e-3;
  simulator.MoveByHand("PSM1", q_low);
  simulator.MoveByHand("PSM1", q_high);
  EXPECT_EQ(simulator.true_joints("PSM1"), q_high) << "the hand puts the joints where it wants";
  Eigen::VectorXd up = q_high;
  up.head(3) -= lag.head(3);
  EXPECT_EQ(simulator.arm("PSM1").measured_js().position.head(3), up.head(3))
      << "the encoders lag the joints against the motion (joint noise is off)";
  simulator.MoveByHand("PSM1", PsmJoints(0.2, 0.3, 0.2));
  simulator.MoveByHand("PSM1", q_high);
  Eigen::VectorXd down = q_high;
  down.head(3) += lag.head(3);
  EXPECT_EQ(simulator.arm("PSM1").measured_js().position.head(3), down.head(3));
  // A servoed move puts the motors back on the goal: the servo knob is 0, so the joints too.
  simulator.arm("PSM1").move_jp(q_low);
  EXPECT_EQ(simulator.true_joints("PSM1"), q_low);
  EXPECT_EQ(simulator.arm("PSM1").measured_js().position, q_low);
}

// The touch records where the arm reports the dot; a reach to that report (from a ready pose
// `side` radians / 0.4 side metres off the touched joints in yaw, pitch and insertion) lands on
// the dot only when the two motions' backlash cancels (or there is none). Returns the miss in W
// and, through `joint_miss`, the true joints' miss (yaw, pitch, insertion).
double TouchThenReachMiss_m(const SimulationConfig& config, double side,
                            Eigen::Vector3d* joint_miss = nullptr) {
  Simulator simulator(config, 4);
  SimulatedOperator touch_operator(simulator);
  rig::Arm& psm = simulator.arm("PSM2");
  touch_operator.PlaceTip(psm, rig::TouchTarget{2});  // from the park pose, all joints 0
  const Eigen::Vector3d p_WTouched = simulator.true_X_WTip("PSM2").translation();
  const Eigen::VectorXd q_touched = simulator.true_joints("PSM2");
  const rig::CartesianState reported = psm.measured_cp();
  Eigen::VectorXd q_ready = q_touched;
  q_ready.head(3) += Eigen::Vector3d(side, side, 0.4 * side);
  psm.move_jp(q_ready);
  rig::CartesianGoal goal;
  goal.X_BTip = reported.X_BTip;
  goal.constraint = rig::GoalConstraint::kPose;
  psm.move_cp(goal);
  if (joint_miss) *joint_miss = (simulator.true_joints("PSM2") - q_touched).head(3);
  return (simulator.true_X_WTip("PSM2").translation() - p_WTouched).norm();
}

TEST_F(SimulatorTest, HysteresisMakesTheTouchAndTheReachOfTheSameTargetDiffer) {
  // Without backlash the reach lands where the touch was, to the solvers' tolerance.
  EXPECT_LT(TouchThenReachMiss_m(ExactConfig(), 0.05), 1e-6);
  SimulationConfig config = ExactConfig();
  config.noise.hysteresis_touch_mm = 0.3;  // 3 mrad, 0.3 mm
  config.noise.hysteresis_reach_mm = 0.5;  // 5 mrad, 0.5 mm
  const Eigen::Vector3d lag_touch(3e-3, 3e-3, 0.3e-3), lag_reach(5e-3, 5e-3, 0.5e-3);
  // The touch's joints moved from the park pose (all 0) to q_touched: the encoders read them short
  // by lag_touch against that motion; the reach servos onto that reading and the joints stop
  // short of it by lag_reach against the reach's own motion, from the ready pose's side.
  Simulator probe(ExactConfig(), 4);
  SimulatedOperator probe_operator(probe);
  probe_operator.PlaceTip(probe.arm("PSM2"), rig::TouchTarget{2});
  const Eigen::Vector3d touch_direction =
      probe.true_joints("PSM2").head(3).unaryExpr([](double q) { return q > 0 ? 1.0 : -1.0; });
  // (Dot 2, at 45 degrees, is off the base's plane of symmetry: every joint moves to touch it.)
  ASSERT_GT(probe.true_joints("PSM2").head(3).cwiseAbs().minCoeff(), 0.01);
  for (const double side : {0.05, -0.05}) {
    Eigen::Vector3d joint_miss;
    const double miss_m = TouchThenReachMiss_m(config, side, &joint_miss);
    const Eigen::Vector3d reach_direction = Eigen::Vector3d::Constant(side > 0 ? -1.0 : 1.0);
    const Eigen::Vector3d expected =
        -lag_touch.cwiseProduct(touch_direction) - lag_reach.cwiseProduct(reach_direction);
    // The solvers' tolerance (1e-9 m at the tip) in joint space, well under the 0.2 mrad and
    // 0.2 mm that separate the cases.
    EXPECT_LT((joint_miss - expected).cwiseAbs().maxCoeff(), 1e-6)
        << "side " << side << ": " << joint_miss.transpose() << " against " << expected.transpose();
    RecordProperty(side > 0 ? "miss_from_above_mm" : "miss_from_below_mm",
                   std::to_string(miss_m * 1e3));
    // At least one joint's 0.2 or 0.8 mm-equivalent at the tip's 0.1-0.2 m from the RCM, at most
    // all three joints' 0.8 mm-equivalent at 0.2 m: 0.2 to 3 mm.
    EXPECT_GT(miss_m, 0.2e-3) << side;
    EXPECT_LT(miss_m, 3e-3) << side;
  }
}

TEST_F(SimulatorTest, ServoRepeatabilityScattersRepeatedReachesByItsSigma) {
  Simulator simulator(OnlyKnob("servo_repeatability_mm", 0.1), 3);
  rig::Arm& psm = simulator.arm("PSM1");
  const Eigen::VectorXd q_goal = PsmJoints(0.05, 0.15, 0.13), q_away = PsmJoints(0.2, 0.3, 0.1);
  simulator.SetTrueJoints("PSM1", q_goal);
  const Eigen::Vector3d p_WExact = simulator.true_X_WTip("PSM1").translation();
  const Eigen::Matrix3d R_BW = simulator.true_X_WB("PSM1").linear().transpose();
  // The outer joints' draws (1 mrad, 1 mrad, 0.1 mm; 1 sigma) through the true arm's position
  // Jacobian at the goal: the tip's predicted covariance in B, about 0.1 mm per axis with the tip
  // 0.13 m from the RCM.
  const Eigen::Matrix3d J =
      kinematics::TipJacobian(simulator.true_arm("PSM1").model, q_goal).topLeftCorner<3, 3>();
  const Eigen::Vector3d sigma_q(1e-3, 1e-3, 0.1e-3);
  const Eigen::Matrix3d predicted = J * sigma_q.cwiseAbs2().asDiagonal() * J.transpose();
  constexpr int kReaches = 400;
  Eigen::Matrix3Xd offsets_B(3, kReaches);
  for (int k = 0; k < kReaches; ++k) {
    psm.move_jp(q_away);
    psm.move_jp(q_goal);
    offsets_B.col(k) = R_BW * (simulator.true_X_WTip("PSM1").translation() - p_WExact);
    ASSERT_EQ(psm.measured_js().position, q_goal) << "the readings show none of it";
  }
  const Eigen::Vector3d mean = offsets_B.rowwise().mean();
  const Eigen::Matrix3Xd centred = offsets_B.colwise() - mean;
  const Eigen::Matrix3d measured = centred * centred.transpose() / (kReaches - 1);
  RecordProperty("repeatability_rms_mm", std::to_string(std::sqrt(measured.trace() / 3) * 1e3));
  RecordProperty("predicted_rms_mm", std::to_string(std::sqrt(predicted.trace() / 3) * 1e3));
  EXPECT_GT(std::sqrt(predicted.trace() / 3), 0.08e-3);
  EXPECT_LT(std::sqrt(predicted.trace() / 3), 0.15e-3);
  // 400 reaches: a variance's relative sd is sqrt(2 / 400) = 7 % per axis, so an sd's is 3.5 %;
  // +-15 % per axis is over 4 sigma, and the mean's sd is sigma / 20, so 4 sigma_i / 20.
  for (int i = 0; i < 3; ++i) {
    const double sd_predicted = std::sqrt(predicted(i, i));
    EXPECT_NEAR(std::sqrt(measured(i, i)), sd_predicted, 0.15 * sd_predicted) << "axis " << i;
    EXPECT_LT(std::abs(mean[i]), 4 * sd_predicted / std::sqrt(kReaches)) << "axis " << i;
  }
}

TEST_F(SimulatorTest, ServoRepeatabilityStaysSmallWhereTheTipNearsTheRcm) {
  // The ECM at its calibration pose has its tip 0.7 mm from the RCM: the camera 0.37 m above the
  // board must still turn by only about 1 mrad per joint (sigma 0.1 mm / 0.1 m).
  Simulator simulator(OnlyKnob("servo_repeatability_mm", 0.1), 3);
  const Eigen::VectorXd q = simulator.config().procedure.ecm_calibration_jp;
  double worst_rad = 0;
  for (int k = 0; k < 50; ++k) {
    simulator.arm("ECM").move_jp(q);
    worst_rad =
        std::max(worst_rad, (simulator.true_joints("ECM") - q).head(2).cwiseAbs().maxCoeff());
  }
  // 100 draws of 1 mrad: the largest is about 2.5 mrad, below 5 mrad (5 sigma) always here.
  EXPECT_LT(worst_rad, 5e-3);
  EXPECT_GT(worst_rad, 1e-3);
}

TEST_F(SimulatorTest, TheTouchBiasMovesTheTouchPastTheDotAlongTheApproach) {
  Simulator simulator(OnlyKnob("touch_bias_mm", 0.4), 5);
  SimulatedOperator touch_operator(simulator);
  const Board& board = simulator.config().cell.board;
  for (const std::string arm : {"PSM1", "ECM"}) {
    for (int dot = 1; dot <= board.dot_count(); ++dot) {
      auto tip_in_W = [&] {
        Eigen::Isometry3d X_WTip = simulator.true_X_WTip(arm);
        if (arm == "ECM") X_WTip = X_WTip * simulator.true_X_KA();
        return Eigen::Vector3d(X_WTip.translation());
      };
      const Eigen::Vector3d p_WDot = board.DotsInBoard().col(dot - 1), p_WFrom = tip_in_W();
      touch_operator.PlaceTip(simulator.arm(arm), rig::TouchTarget{dot});
      Eigen::Vector3d approach = p_WDot - p_WFrom;
      approach.z() = 0;
      const Eigen::Vector3d expected = p_WDot + 0.4e-3 * approach.normalized();
      // The operator's solver puts the tip on its target to well under a micrometre.
      EXPECT_LT((tip_in_W() - expected).norm(), 1e-6) << arm << " dot " << dot;
    }
    // The point above carries no bias (the board does not stop the tip there).
    touch_operator.PlaceTip(simulator.arm(arm), rig::TouchTarget{0});
  }
}

TEST_F(SimulatorTest, ThePrintScaleMovesTheTrueDotsAndNothingOfTheArms) {
  Simulator exact(ExactConfig(), 6), scaled(OnlyKnob("board_print_scale", -0.01), 6);
  const Board& nominal = exact.config().cell.board;
  EXPECT_DOUBLE_EQ(scaled.cell().true_board().dot_radius_m, 0.99 * nominal.dot_radius_m);
  EXPECT_DOUBLE_EQ(scaled.cell().true_board().marker_size_m, 0.99 * nominal.marker_size_m);
  EXPECT_EQ(scaled.config().cell.board.dot_radius_m, nominal.dot_radius_m)
      << "the configured board, the calibration's, stays nominal";
  SimulatedOperator exact_operator(exact), scaled_operator(scaled);
  for (const std::string arm : {"PSM1", "PSM2", "ECM"}) {
    EXPECT_EQ(scaled.true_X_WB(arm).matrix(), exact.true_X_WB(arm).matrix()) << arm;
    exact_operator.PlaceTip(exact.arm(arm), rig::TouchTarget{2});
    scaled_operator.PlaceTip(scaled.arm(arm), rig::TouchTarget{2});
    Eigen::Vector3d p_W[2] = {exact.true_X_WTip(arm).translation(),
                              scaled.true_X_WTip(arm).translation()};
    if (arm == "ECM") {
      p_W[0] = exact.true_X_WTip(arm) * exact.true_X_KA().translation();
      p_W[1] = scaled.true_X_WTip(arm) * scaled.true_X_KA().translation();
    }
    // Dot 2 at 45 degrees on the 50 mm circle: 0.5 mm nearer the centre, to the solver's
    // tolerance.
    EXPECT_LT((p_W[1] - 0.99 * p_W[0]).norm(), 1e-6) << arm;
  }
  TrueArm scaled_arm = scaled.true_arm("PSM1"), exact_arm = exact.true_arm("PSM1");
  EXPECT_EQ(kinematics::ForwardKinematics(scaled_arm.model, PsmJoints(0.1, 0.1, 0.1)).matrix(),
            kinematics::ForwardKinematics(exact_arm.model, PsmJoints(0.1, 0.1, 0.1)).matrix());
}

TEST_F(SimulatorTest, ThePrintScaleDrawsTheMarkerAtItsTrueSize) {
  // 5 %: the marker's corners 0.75 mm farther out at 0.37 m, about 1.9 px, beyond the detector's
  // 0.5 px agreement with the projected corners (CalibrationView above).
  Simulator simulator(OnlyKnob("board_print_scale", 0.05), 7, Context());
  RenderedFrame frame = simulator.RenderExact();
  const CameraIntrinsics camera = simulator.intrinsics();
  const Eigen::Isometry3d X_CW = simulator.true_X_WC().inverse();
  const auto [ids, corners, gray] = DetectWithOpenCv(frame.rgb, camera);
  ASSERT_EQ(ids.size(), 1u);
  for (const double size_m :
       {simulator.cell().true_board().marker_size_m, simulator.config().cell.board.marker_size_m}) {
    const double s = size_m / 2;
    const Eigen::Vector3d p_WCorner[4] = {{-s, s, 0}, {s, s, 0}, {s, -s, 0}, {-s, -s, 0}};
    double worst_px = 0;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d detected(corners[0][static_cast<size_t>(k)].x,
                                     corners[0][static_cast<size_t>(k)].y);
      worst_px =
          std::max(worst_px, (ProjectToPixel(camera, X_CW * p_WCorner[k]) - detected).norm());
    }
    if (size_m == simulator.cell().true_board().marker_size_m) {
      EXPECT_LT(worst_px, 0.5) << "the printed (scaled) marker is what the camera sees";
    } else {
      EXPECT_GT(worst_px, 1.0) << "and not the nominal one";
    }
  }
}

TEST_F(SimulatorTest, TheArmKnobsAtZeroLeaveTheReadingsAndTheTruthAsWithout) {
  // Each knob at 0 takes the path the simulator took before the knob existed: the servo puts the
  // joints on the goal, the hand leaves the motors on the joints, the printed board is the
  // configured one, bit for bit.
  SimulationConfig config = DefaultSimulationConfig();
  for (const char* knob : {"hysteresis_touch_mm", "hysteresis_reach_mm", "servo_repeatability_mm",
                           "touch_bias_mm", "board_print_scale"}) {
    config.noise.*FindNoiseKnob(knob)->member = 0;
  }
  Simulator simulator(config, 8);
  SimulatedOperator touch_operator(simulator);
  const Eigen::VectorXd q = PsmJoints(0.05, 0.15, 0.13);
  simulator.arm("PSM1").move_jp(q);
  EXPECT_EQ(simulator.true_joints("PSM1"), q);
  touch_operator.PlaceTip(simulator.arm("PSM1"), rig::TouchTarget{1});
  EXPECT_EQ(simulator.state().motor_joints("PSM1"), simulator.true_joints("PSM1"));
  const Board& printed = simulator.cell().true_board();
  EXPECT_EQ(printed.DotsInBoard(), config.cell.board.DotsInBoard());
  EXPECT_EQ(printed.marker_size_m, config.cell.board.marker_size_m);
}

// The sweeps run trials in several threads at once, each with its own simulator: model loading is
// serialised (mujoco_support.cc), and each simulator creates its own OpenGL context in its own
// thread at its first capture (Mesa's llvmpipe through EGL here). Two simulators capturing in two
// threads must give the frames that each gives alone.
TEST(SimulatorThreadsTest, TwoSimulatorsCaptureInTwoThreadsAsEachDoesAlone) {
  InstallMujocoHandlers();
  SimulationConfig config = DefaultSimulationConfig();
  config.camera.width = 320;  // small frames: the threads are what is tested
  config.camera.height = 180;
  auto capture_two = [&](std::uint64_t seed) {
    Simulator simulator(config, seed);
    std::vector<rig::RgbdFrame> frames;
    frames.push_back(simulator.camera().capture());
    simulator.arm("ECM").move_jp(config.procedure.ecm_further_jp.at(0));
    frames.push_back(simulator.camera().capture());
    return frames;
  };
  std::vector<rig::RgbdFrame> alone[2], threaded[2];
  std::string errors[2];
  {
    std::vector<std::thread> threads;
    for (int k = 0; k < 2; ++k) {
      threads.emplace_back([&, k] {
        try {
          threaded[k] = capture_two(21 + static_cast<std::uint64_t>(k));
        } catch (const std::exception& e) {
          errors[k] = e.what();
        }
      });
    }
    for (std::thread& thread : threads) thread.join();
  }
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(errors[k].empty()) << "thread " << k << ": " << errors[k];
    alone[k] = capture_two(21 + static_cast<std::uint64_t>(k));
    ASSERT_EQ(threaded[k].size(), 2u);
    for (size_t j = 0; j < 2; ++j) {
      EXPECT_EQ(threaded[k][j].rgb, alone[k][j].rgb) << "seed " << 21 + k << " capture " << j;
      EXPECT_EQ(threaded[k][j].depth_mm, alone[k][j].depth_mm)
          << "seed " << 21 + k << " capture " << j;
    }
  }
  // And the two seeds' cells differ (the test would pass trivially on blank frames otherwise).
  EXPECT_NE(alone[0][0].depth_mm, alone[1][0].depth_mm);
}

}  // namespace
}  // namespace rigidcal::sim
